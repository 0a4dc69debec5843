/* Host-placed packages and scene simulators through the C API. */
#include "capi_test.h"

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A box basin 2 km wide, floor at -100 m, landward wall at x = 0; paper-like material. */
static sedem_sim *basin(void) {
    sedem_options o;
    sedem_options_init(&o);
    o.domain_min[0] = -100; o.domain_min[1] = -300;
    o.domain_max[0] = 2100; o.domain_max[1] = 300;
    sedem_sim *sim = NULL;
    assert_int_equal(sedem_create(&o, &sim), SEDEM_OK);
    sedem_material m;
    sedem_material_init(&m);
    int32_t id, b;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b));
    const double xy[] = {0, 200, 0, -100, 2000, -100, 2000, 200};
    ASSERT_OK(sim, sedem_add_polyline(sim, b, xy, 4, 0, NULL));
    return sim;
}

static void test_package_init_defaults(void **state) {
    (void)state;
    sedem_package p;
    memset(&p, 0xab, sizeof p);
    sedem_package_init(&p);
    assert_int_equal(p.struct_size, sizeof p);
    ASSERT_DBL_EQ(p.radius_min, 6.25);
    ASSERT_DBL_EQ(p.radius_max, 15.625);
    ASSERT_DBL_EQ(p.radius_mean, 7.71);
    assert_int_equal(p.placement, SEDEM_PLACEMENT_SHORELINE);
    assert_int_equal(p.direction, 1);
    sedem_package_init(NULL); /* harmless */
}

static void test_shoreline_package_fills_below_sea_level(void **state) {
    (void)state;
    sedem_sim *sim = basin();
    sedem_package p;
    sedem_package_init(&p);
    p.area = 20000.0;
    size_t placed = 0;
    double area = 0;
    int complete = -1;
    ASSERT_OK(sim, sedem_add_package(sim, &p, &placed, &area, &complete));
    assert_int_equal(complete, 1);
    assert_true(placed > 50);
    assert_true(area >= 20000.0 && area < 20000.0 + M_PI * 15.625 * 15.625);
    size_t n, need;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    assert_int_equal(n, placed);
    double *xy = malloc(2 * n * sizeof *xy), *r = malloc(n * sizeof *r);
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_POSITION, xy, 2 * n, &need));
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_RADIUS, r, n, &need));
    double sum = 0;
    for (size_t k = 0; k < n; ++k) {
        assert_true(xy[2 * k + 1] + r[k] <= 1e-9);      /* wholly below sea level (0 m) */
        assert_true(xy[2 * k] - r[k] >= -1e-9);         /* landward of nothing: inside the basin */
        assert_true(r[k] >= 6.25 && r[k] <= 15.625);
        sum += M_PI * r[k] * r[k];
    }
    ASSERT_NEAR(sum, area, 1e-12, 1e-6);
    /* A second package lands next to the first: the ids follow on. */
    uint64_t *ids = malloc((n + 200) * sizeof *ids);
    p.seed = 2;
    ASSERT_OK(sim, sedem_add_package(sim, &p, &placed, NULL, NULL));
    ASSERT_OK(sim, sedem_get_ids(sim, ids, n + 200, &need));
    assert_int_equal(need, n + placed);
    assert_int_equal(ids[need - 1], need - 1);
    free(xy); free(r); free(ids);
    sedem_destroy(sim);
}

static void test_wave_base_package(void **state) {
    (void)state;
    sedem_sim *sim = basin();
    sedem_package p;
    sedem_package_init(&p);
    p.area = 5000.0;
    p.placement = SEDEM_PLACEMENT_WAVE_BASE;
    p.wave_base = 40.0;
    p.x_range[0] = 800; p.x_range[1] = 1600;
    p.radius_mean = 0.0; /* uniform */
    int complete = 0;
    size_t placed = 0;
    ASSERT_OK(sim, sedem_add_package(sim, &p, &placed, NULL, &complete));
    assert_int_equal(complete, 1);
    double xy[2 * 200], r[200];
    size_t need;
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_POSITION, xy, 400, &need));
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_RADIUS, r, 200, &need));
    for (size_t k = 0; k < placed; ++k) {
        assert_true(xy[2 * k + 1] + r[k] <= -40.0 + 1e-9);
        assert_true(xy[2 * k] >= 800 && xy[2 * k] <= 1600);
    }
    sedem_destroy(sim);
}

static void test_package_without_room_is_a_result(void **state) {
    (void)state;
    sedem_sim *sim = basin();
    sedem_package p;
    sedem_package_init(&p);
    p.area = 1e6; /* five times what the basin holds */
    int complete = 1;
    double area = 0;
    ASSERT_OK(sim, sedem_add_package(sim, &p, NULL, &area, &complete));
    assert_int_equal(complete, 0);
    assert_true(area > 5e4 && area < 2e5);
    sedem_destroy(sim);
}

static void test_package_bad_input(void **state) {
    (void)state;
    sedem_sim *sim = basin();
    sedem_package p;
    sedem_package_init(&p);
    p.area = 1000.0;
    ASSERT_NULL_HANDLE(sedem_add_package(NULL, &p, NULL, NULL, NULL), "sedem_add_package");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, NULL, NULL, NULL, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_package");
    sedem_package q = p;
    q.struct_size = 8;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    q = p; q.area = 0.0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "area");
    q = p; q.area = NAN;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "area");
    q = p; q.radius_min = -1.0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "radi");
    q = p; q.radius_max = 5.0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "radi");
    q = p; q.radius_mean = 12.0; /* above the midpoint: no truncated exponential has it */
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "radius_mean");
    q = p; q.placement = 7;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "placement");
    q = p; q.material = 3;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_UNKNOWN_ID, "material");
    q = p; q.direction = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "direction");
    q = p; q.placement = SEDEM_PLACEMENT_WAVE_BASE; q.x_range[0] = 500; q.x_range[1] = 400;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_package(sim, &q, NULL, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT, "x_range");
    sedem_destroy(sim);
}

static const char *kScene =
    "materials:\n"
    "  - {name: gravel, normal_stiffness: 1.0e9, shear_stiffness: 2.0e8, friction: 0.3}\n"
    "bodies:\n"
    "  - name: basin\n"
    "    polylines:\n"
    "      - [[-500, 300], [-500, 0], [0, -80], [1500, -80], [1500, 300]]\n"
    "domain: {min: [-600, -400], max: [1600, 400]}\n"
    "viscous_damping: 1.0e5\n"
    "effects: [viscous_damping]\n"
    "sea_level: {initial_m: 0, rate_m_per_ka: 0.5}\n"
    "supply:\n"
    "  area_m2_per_ka: 1000\n"
    "  package_interval_ka: 10\n"
    "  radius: {distribution: uniform, min_m: 20, max_m: 30}\n"
    "time: {duration_ka: 40, model_seconds_per_ka: 1, settle_model_seconds: 2, output_ka: [20, 40]}\n";

static void test_scene_from_text_runs(void **state) {
    (void)state;
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create_from_scene_text(kScene, "inline.yaml", &sim));
    assert_non_null(sim);
    double t = -1, sl = -1;
    ASSERT_OK(sim, sedem_scene_get_time(sim, &t));
    ASSERT_DBL_EQ(t, 0.0);
    ASSERT_OK(sim, sedem_scene_run_until(sim, 25.0));
    ASSERT_OK(sim, sedem_scene_get_time(sim, &t));
    ASSERT_DBL_EQ(t, 25.0);
    ASSERT_OK(sim, sedem_scene_get_sea_level(sim, &sl));
    ASSERT_NEAR(sl, 12.5, 1e-12, 0.0);
    double duration = 0, interval = 0, spacing = 0;
    ASSERT_OK(sim, sedem_scene_get_duration(sim, &duration));
    ASSERT_OK(sim, sedem_scene_get_package_interval(sim, &interval));
    ASSERT_OK(sim, sedem_scene_get_profile_spacing(sim, &spacing));
    ASSERT_DBL_EQ(duration, 40.0);
    ASSERT_DBL_EQ(interval, 10.0);
    ASSERT_DBL_EQ(spacing, 20.0); /* the smallest radius of the uniform 20-30 m supply */
    ASSERT_FAIL(sim, sedem_scene_get_duration(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_scene_get_duration");
    /* kScene has neither a fault nor a tilt: no basement motion to set or read. */
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_slip_rate(sim, 2.0), SEDEM_ERR_WRONG_ORDER, "no fault");
    ASSERT_FAIL(sim, sedem_scene_get_slip_rate(sim, &duration), SEDEM_ERR_WRONG_ORDER, "no fault");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_tilt_rate(sim, 0.01), SEDEM_ERR_WRONG_ORDER, "no tilt");
    size_t n, need;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    assert_true(n > 0);
    double *dep = malloc(n * sizeof *dep);
    ASSERT_FAIL(sim, sedem_scene_get_deposition_times(sim, dep, 0, &need), SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    assert_int_equal(need, n);
    ASSERT_OK(sim, sedem_scene_get_deposition_times(sim, dep, n, &need));
    for (size_t k = 0; k < n; ++k) assert_true(dep[k] == 0.0 || dep[k] == 10.0 || dep[k] == 20.0);
    /* Every ordinary call works on a scene simulator. */
    double dt;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    assert_true(dt > 0);
    /* Not backwards, not beyond the duration. */
    ASSERT_FAIL(sim, sedem_scene_run_until(sim, 10.0), SEDEM_ERR_INVALID_ARGUMENT, "current time");
    ASSERT_FAIL(sim, sedem_scene_run_until(sim, 41.0), SEDEM_ERR_INVALID_ARGUMENT, "duration");
    free(dep);
    sedem_destroy(sim);
}

/* A host drives sea level and supply: held sea level, packages below it, no packages at rate 0. */
static void test_host_sets_sea_level_and_supply(void **state) {
    (void)state;
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create_from_scene_text(kScene, "inline.yaml", &sim));
    double rate = -1, sl = -1;
    ASSERT_OK(sim, sedem_scene_get_supply_rate(sim, &rate));
    ASSERT_DBL_EQ(rate, 1000.0);
    ASSERT_OK(sim, sedem_scene_set_sea_level(sim, 20.0));
    ASSERT_OK(sim, sedem_scene_set_supply_rate(sim, 3000.0));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 15.0)); /* packages at 0 and 10 ka */
    ASSERT_OK(sim, sedem_scene_get_sea_level(sim, &sl));
    ASSERT_DBL_EQ(sl, 20.0); /* held: the scene's 0.5 m/ka would give 7.5 m */
    size_t n, need;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    double *xy = malloc(2 * n * sizeof *xy), *r = malloc(n * sizeof *r);
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_POSITION, xy, 2 * n, &need));
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_RADIUS, r, n, &need));
    double area = 0;
    for (size_t k = 0; k < n; ++k) {
        area += CAPI_PI * r[k] * r[k];
        assert_true(xy[2 * k + 1] + r[k] < 20.0 + 1e-6); /* placed below the held sea level (and settled) */
    }
    /* Two packages of 3000 x 10 m^2, to within one disc each. */
    assert_true(fabs(area - 60000.0) < 2 * CAPI_PI * 30 * 30);
    ASSERT_OK(sim, sedem_scene_set_supply_rate(sim, 0.0));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 35.0)); /* packages at 20 and 30 ka carry nothing */
    size_t n2;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n2));
    assert_int_equal(n2, n);
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_sea_level(sim, NAN), SEDEM_ERR_INVALID_ARGUMENT, "sea level");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_supply_rate(sim, -1.0), SEDEM_ERR_INVALID_ARGUMENT, "supply rate");
    ASSERT_FAIL(sim, sedem_scene_get_supply_rate(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_scene_get_supply_rate");
    ASSERT_OK(sim, sedem_scene_get_sea_level(sim, &sl));
    ASSERT_DBL_EQ(sl, 20.0);
    free(xy);
    free(r);
    sedem_destroy(sim);
}

/* A host that overfills the basin: every square metre supplied is reported, placed (the discs in
 * the simulator add up to it), unplaced for want of accommodation, or carried to the next package:
 * supplied = placed + unplaced + carried. */
static void test_area_balance_of_an_overfilled_basin(void **state) {
    (void)state;
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create_from_scene_text(kScene, "inline.yaml", &sim));
    sedem_area_balance b;
    sedem_area_balance_init(&b);
    assert_int_equal(b.struct_size, sizeof b);
    ASSERT_OK(sim, sedem_scene_get_area_balance(sim, &b));
    assert_int_equal(b.packages, 0);
    ASSERT_DBL_EQ(b.supplied_m2, 0.0);
    /* Sea level held at 0: 140,000 m^2 of basin below it; 200,000 m^2 supplied per package. */
    ASSERT_OK(sim, sedem_scene_set_sea_level(sim, 0.0));
    ASSERT_OK(sim, sedem_scene_set_supply_rate(sim, 20000.0));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 35.0)); /* packages at 0, 10, 20, 30 ka */
    ASSERT_OK(sim, sedem_scene_get_area_balance(sim, &b));
    assert_int_equal(b.packages, 4);
    ASSERT_NEAR(b.supplied_m2, 800000.0, 1e-12, 0.0);
    assert_true(b.unplaced_m2 > 0.5 * b.supplied_m2);
    assert_true(b.placed_m2 > 0.0 && b.placed_m2 < 140000.0);
    ASSERT_NEAR(b.placed_m2 + b.unplaced_m2 + b.carried_m2, b.supplied_m2, 1e-12, 1e-6);
    /* The discs in the simulator are the placed area (none lost). */
    size_t n, need;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    double *r = malloc(n * sizeof *r);
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_RADIUS, r, n, &need));
    double area = 0;
    for (size_t k = 0; k < n; ++k) area += CAPI_PI * r[k] * r[k];
    ASSERT_NEAR(area, b.placed_m2, 1e-9, 1e-6);
    free(r);
    /* The basin was full before the last package: it placed nothing and lost all it was due. */
    ASSERT_DBL_EQ(b.last_supplied_m2, 200000.0);
    ASSERT_DBL_EQ(b.last_placed_m2, 0.0);
    assert_true(b.last_unplaced_m2 >= 200000.0 - 2 * CAPI_PI * 30 * 30);
    sedem_area_balance bad = b;
    bad.struct_size = sizeof(size_t);
    ASSERT_FAIL(sim, sedem_scene_get_area_balance(sim, &bad), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    ASSERT_FAIL(sim, sedem_scene_get_area_balance(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_scene_get_area_balance");
    sedem_destroy(sim);
    sedem_sim *plain = capi_create(0, 0.0, -9.81);
    ASSERT_FAIL(plain, sedem_scene_get_area_balance(plain, &b), SEDEM_ERR_WRONG_ORDER, "scene");
    sedem_destroy(plain);
}

/* The per-disc records: deposition time as sedem_scene_get_deposition_times gives it, package and
 * packet from it (10 ka packages, 20 ka packets: the scene's defaults are 40; kScene sets none),
 * depth below sea level at deposition positive, cumulative strain only with its effect. */
static void test_disc_records(void **state) {
    (void)state;
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create_from_scene_text(kScene, "inline.yaml", &sim));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 25.0));
    size_t n, need;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
    ASSERT_OK(sim, sedem_scene_get_deposition_times(sim, a, n, &need));
    ASSERT_OK(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_DEPOSITION_TIME, b, n, &need));
    assert_int_equal(need, n);
    for (size_t k = 0; k < n; ++k) ASSERT_DBL_EQ(a[k], b[k]);
    ASSERT_OK(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_PACKAGE, b, n, &need));
    for (size_t k = 0; k < n; ++k) ASSERT_DBL_EQ(b[k], a[k] / 10.0);
    ASSERT_OK(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_DEPOSITION_DEPTH, b, n, &need));
    for (size_t k = 0; k < n; ++k) assert_true(b[k] > 0.0);
    ASSERT_OK(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_SHORELINE_DISTANCE, b, n, &need));
    for (size_t k = 0; k < n; ++k) assert_true(isfinite(b[k]));
    ASSERT_FAIL(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_CUMULATIVE_MAX_SHEAR, b, n, &need),
                SEDEM_ERR_EFFECT_OFF, "cumulative_strain");
    ASSERT_FAIL(sim, sedem_scene_get_disc_records(sim, (sedem_disc_record)SEDEM_RECORD_COUNT, b, n, &need),
                SEDEM_ERR_INVALID_ARGUMENT, "unknown record");
    ASSERT_FAIL(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_PACKET, b, n - 1, &need),
                SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    sedem_destroy(sim);

    /* With the effect: finite strain for the discs of the settled packages, none negative. */
    char scene[2048];
    snprintf(scene, sizeof scene, "%s", kScene);
    char *e = strstr(scene, "effects: [viscous_damping]");
    assert_non_null(e);
    const char *tail = strchr(e, '\n');
    char rest[1024];
    snprintf(rest, sizeof rest, "%s", tail);
    snprintf(e, sizeof scene - (size_t)(e - scene), "effects: [viscous_damping, cumulative_strain]%s", rest);
    ASSERT_OK(NULL, sedem_create_from_scene_text(scene, "inline.yaml", &sim));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 25.0));
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    a = realloc(a, n * sizeof *a);
    b = realloc(b, n * sizeof *b);
    ASSERT_OK(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_CUMULATIVE_MAX_SHEAR, a, n, &need));
    ASSERT_OK(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_CUMULATIVE_ROTATION, b, n, &need));
    size_t finite = 0;
    for (size_t k = 0; k < n; ++k)
        if (isfinite(a[k])) {
            ++finite;
            assert_true(a[k] >= 0.0 && isfinite(b[k]));
        }
    assert_true(finite > n / 2);
    free(a);
    free(b);
    sedem_destroy(sim);
}

static void test_bad_scene_names_line_and_key(void **state) {
    (void)state;
    sedem_sim *sim = (sedem_sim *)0x1;
    const char *bad = "materials:\n  - {name: g, density: -3}\nbodies: []\n";
    assert_int_equal(sedem_create_from_scene_text(bad, "bad.yaml", &sim), SEDEM_ERR_INVALID_ARGUMENT);
    assert_null(sim);
    const char *msg = sedem_last_error(NULL);
    assert_non_null(strstr(msg, "bad.yaml:2"));
    assert_non_null(strstr(msg, "density"));
    assert_int_equal(sedem_create_from_scene_file("/nonexistent/scene.yaml", &sim), SEDEM_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(sedem_last_error(NULL), "/nonexistent/scene.yaml"));
    assert_int_equal(sedem_create_from_scene_file(NULL, &sim), SEDEM_ERR_NULL_ARGUMENT);
}

static void test_scene_calls_need_a_scene(void **state) {
    (void)state;
    sedem_sim *sim = basin();
    double t;
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_run_until(sim, 1.0), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_time(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_sea_level(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_sea_level(sim, 1.0), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_supply_rate(sim, 1.0), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_supply_rate(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_set_slip_rate(sim, 1.0), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_tilt_rate(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_duration(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_package_interval(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_profile_spacing(sim, &t), SEDEM_ERR_WRONG_ORDER, "scene");
    ASSERT_FAIL_UNCHANGED(sim, sedem_scene_get_disc_records(sim, SEDEM_RECORD_PACKAGE, &t, 1, NULL), SEDEM_ERR_WRONG_ORDER,
                          "scene");
    ASSERT_NULL_HANDLE(sedem_scene_run_until(NULL, 1.0), "sedem_scene_run_until");
    ASSERT_NULL_HANDLE(sedem_scene_get_disc_records(NULL, SEDEM_RECORD_PACKAGE, &t, 1, NULL), "sedem_scene_get_disc_records");
    sedem_destroy(sim);
}

int capi_run_scene(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_package_init_defaults),
        cmocka_unit_test(test_shoreline_package_fills_below_sea_level),
        cmocka_unit_test(test_wave_base_package),
        cmocka_unit_test(test_package_without_room_is_a_result),
        cmocka_unit_test(test_package_bad_input),
        cmocka_unit_test(test_scene_from_text_runs),
        cmocka_unit_test(test_host_sets_sea_level_and_supply),
        cmocka_unit_test(test_area_balance_of_an_overfilled_basin),
        cmocka_unit_test(test_disc_records),
        cmocka_unit_test(test_bad_scene_names_line_and_key),
        cmocka_unit_test(test_scene_calls_need_a_scene),
    };
    return cmocka_run_group_tests_name("capi_scene", tests, NULL, NULL);
}
