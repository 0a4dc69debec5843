/* The C BMI face (include/sedem/bmi_sedem.h) from a host's side: every function pointer set, the
 * time rules (years; update lands on package times, update_until exactly), inputs reaching the run,
 * outputs equal to what the C API gives, buffer sizes from get_var_nbytes, failures with messages. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "sedem/bmi_sedem.h"

static const char *kScene =
    "materials:\n"
    "  - {name: gravel, normal_stiffness: 1.0e9, shear_stiffness: 2.0e8, friction: 0.3}\n"
    "bodies:\n"
    "  - name: basin\n"
    "    polylines:\n"
    "      - [[-500, 300], [-500, 0], [0, -80], [1500, -80], [1500, 300]]\n"
    "domain: {min: [-600, -400], max: [1600, 400]}\n"
    "viscous_damping: 1.0e5\n"
    "effects: [viscous_damping, cumulative_strain]\n"
    "sea_level: {initial_m: 0, rate_m_per_ka: 0.5}\n"
    "supply:\n"
    "  area_m2_per_ka: 1000\n"
    "  package_interval_ka: 10\n"
    "  radius: {distribution: uniform, min_m: 20, max_m: 30}\n"
    "time: {duration_ka: 40, model_seconds_per_ka: 1, settle_model_seconds: 2, output_ka: [20, 40]}\n";

static char scene_path[256];

static int write_scene(void **state) {
    (void)state;
    snprintf(scene_path, sizeof scene_path, "/tmp/sedem_bmi_test_%ld.yaml", (long)getpid());
    FILE *f = fopen(scene_path, "w");
    if (!f) return -1;
    fputs(kScene, f);
    fclose(f);
    return 0;
}

static int remove_scene(void **state) {
    (void)state;
    remove(scene_path);
    return 0;
}

#define OK(call) assert_int_equal((call), BMI_SUCCESS)
#define FAILS(call, text)                                                   \
    do {                                                                    \
        assert_int_equal((call), BMI_FAILURE);                             \
        if (!strstr(sedem_bmi_last_error(&m), (text))) {                   \
            print_error("message '%s' lacks '%s'\n", sedem_bmi_last_error(&m), (text)); \
            fail();                                                         \
        }                                                                   \
    } while (0)

static void test_every_function_is_set(void **state) {
    (void)state;
    Bmi m;
    memset(&m, 0, sizeof m);
    assert_ptr_equal(register_bmi_sedem(&m), &m);
    assert_null(m.data);
    const void *const *fp = (const void *const *)((const char *)&m + offsetof(Bmi, initialize));
    const size_t n = (sizeof m - offsetof(Bmi, initialize)) / sizeof(void *);
    assert_int_equal(n, 41); /* the BMI 2.0 functions */
    for (size_t k = 0; k < n; ++k) assert_non_null(fp[k]);
    assert_null(register_bmi_sedem(NULL));
    /* Before initialize: failures with a message, nothing allocated. */
    double t;
    FAILS(m.get_current_time(&m, &t), "not initialized");
    FAILS(m.initialize(&m, "/nonexistent/scene.yaml"), "/nonexistent/scene.yaml");
    OK(m.finalize(&m));
    assert_null(m.data);
}

static void test_time_and_updates(void **state) {
    (void)state;
    Bmi m;
    register_bmi_sedem(&m);
    OK(m.initialize(&m, scene_path));
    char s[BMI_MAX_UNITS_NAME];
    OK(m.get_component_name(&m, s));
    assert_string_equal(s, "sedem");
    OK(m.get_time_units(&m, s));
    assert_string_equal(s, "yr");
    double t0, t1, dt, now;
    OK(m.get_start_time(&m, &t0));
    OK(m.get_end_time(&m, &t1));
    OK(m.get_time_step(&m, &dt));
    assert_true(t0 == 0.0 && t1 == 40000.0 && dt == 10000.0);
    OK(m.update(&m));
    OK(m.get_current_time(&m, &now));
    assert_true(now == 10000.0);
    OK(m.update_until(&m, 12345.0));
    OK(m.get_current_time(&m, &now));
    assert_true(now == 12345.0);
    double ka = 0;
    assert_int_equal(sedem_scene_get_time(sedem_bmi_simulator(&m), &ka), SEDEM_OK);
    assert_true(fabs(ka - 12.345) < 1e-12);
    OK(m.update(&m)); /* to the next package time, not now + dt */
    OK(m.get_current_time(&m, &now));
    assert_true(now == 20000.0);
    FAILS(m.update_until(&m, 1000.0), "before the current time");
    FAILS(m.update_until(&m, 50000.0), "after the end time");
    FAILS(m.update_until(&m, NAN), "finite");
    OK(m.update_until(&m, 40000.0));
    FAILS(m.update(&m), "end time");
    OK(m.finalize(&m));
    assert_null(m.data);
    assert_null(sedem_bmi_simulator(&m));
}

static int find_name(char **names, int n, const char *name) {
    for (int k = 0; k < n; ++k)
        if (strcmp(names[k], name) == 0) return 1;
    return 0;
}

static void test_variables_inputs_and_outputs(void **state) {
    (void)state;
    Bmi m;
    register_bmi_sedem(&m);
    OK(m.initialize(&m, scene_path));
    sedem_sim *sim = sedem_bmi_simulator(&m);
    assert_non_null(sim);
    int nin, nout;
    OK(m.get_input_item_count(&m, &nin));
    OK(m.get_output_item_count(&m, &nout));
    assert_int_equal(nin, 2);
    assert_int_equal(nout, 18); /* with the cumulative_strain effect */
    char **names = malloc((size_t)nout * sizeof *names);
    for (int k = 0; k < nout; ++k) names[k] = malloc(BMI_MAX_VAR_NAME);
    OK(m.get_output_var_names(&m, names));
    assert_true(find_name(names, nout, "sea_bottom_surface__elevation"));
    assert_true(find_name(names, nout, "sediment_particle__cumulative_max_shear_strain"));
    assert_true(find_name(names, nout, "delta_sediment~unplaced__area"));
    OK(m.get_input_var_names(&m, names));
    assert_true(find_name(names, nin, "sea_water_surface__elevation"));

    /* Inputs reach the run: a held sea level, a supply in m2/yr (x 1000 per ka). */
    const char *sea = "sea_water_surface__elevation";
    const char *supply = "channel_exit_water_sediment~bedload__volume-per-width_rate";
    double v = 20.0, back = 0;
    OK(m.set_value(&m, sea, &v));
    OK(m.get_value(&m, sea, &back));
    assert_true(back == 20.0);
    v = 3.0;
    OK(m.set_value(&m, supply, &v));
    double rate_ka = 0;
    assert_int_equal(sedem_scene_get_supply_rate(sim, &rate_ka), SEDEM_OK);
    assert_true(fabs(rate_ka - 3000.0) < 1e-9);
    int idx = 0;
    v = 2.0;
    OK(m.set_value_at_indices(&m, supply, &idx, 1, &v));
    OK(m.get_value_at_indices(&m, supply, &back, &idx, 1));
    assert_true(fabs(back - 2.0) < 1e-12);
    idx = 1;
    FAILS(m.set_value_at_indices(&m, supply, &idx, 1, &v), "index 1");
    FAILS(m.set_value(&m, "sea_bottom_surface__elevation", &v), "output variable");
    FAILS(m.get_value(&m, "porosity", &v), "unknown variable 'porosity'");
    OK(m.update(&m));
    double sl = 0;
    assert_int_equal(sedem_scene_get_sea_level(sim, &sl), SEDEM_OK);
    assert_true(sl == 20.0);

    /* The profile: grid 0, values equal to sedem_surface_profile at the grid's x. */
    const char *surface = "sea_bottom_surface__elevation";
    int grid, rank, size, shape, nbytes, itemsize;
    char type[BMI_MAX_TYPE_NAME], units[BMI_MAX_UNITS_NAME], loc[BMI_MAX_LOCATION_NAME];
    OK(m.get_var_grid(&m, surface, &grid));
    OK(m.get_grid_type(&m, grid, type));
    OK(m.get_grid_rank(&m, grid, &rank));
    OK(m.get_grid_size(&m, grid, &size));
    OK(m.get_grid_shape(&m, grid, &shape));
    OK(m.get_var_nbytes(&m, surface, &nbytes));
    OK(m.get_var_itemsize(&m, surface, &itemsize));
    OK(m.get_var_type(&m, surface, type + 100));
    OK(m.get_var_units(&m, surface, units));
    OK(m.get_var_location(&m, surface, loc));
    assert_int_equal(grid, 0);
    assert_string_equal(type, "uniform_rectilinear");
    assert_string_equal(type + 100, "double");
    assert_string_equal(units, "m");
    assert_string_equal(loc, "node");
    assert_int_equal(rank, 1);
    assert_int_equal(shape, size);
    assert_int_equal(nbytes, size * itemsize);
    double spacing, origin;
    OK(m.get_grid_spacing(&m, grid, &spacing));
    OK(m.get_grid_origin(&m, grid, &origin));
    assert_true(spacing == 20.0 && origin == -500.0);
    assert_int_equal(size, 101); /* -500 .. 1500 m every 20 m */
    double *x = malloc((size_t)size * sizeof *x), *z = malloc((size_t)nbytes), *zc = malloc((size_t)nbytes);
    OK(m.get_grid_x(&m, grid, x));
    for (int k = 0; k < size; ++k) assert_true(x[k] == origin + spacing * k);
    OK(m.get_value(&m, surface, z));
    assert_int_equal(sedem_surface_profile(sim, (size_t)size, x, zc), SEDEM_OK);
    for (int k = 0; k < size; ++k) assert_true(z[k] == zc[k] || (isnan(z[k]) && isnan(zc[k])));
    FAILS(m.get_grid_y(&m, grid, x), "no y");

    /* Column outputs on the profile: porosity of a thick deposit is that of a disc packing on
     * average (one cell, 20 m wide, is narrower than a disc: single cells scatter), the mean age
     * lies between the ages of the packages (0 and 10 ka old). */
    double *phi = malloc((size_t)nbytes), *age_col = malloc((size_t)nbytes), *thick = malloc((size_t)nbytes);
    OK(m.get_value(&m, "sea_bottom_sediment__porosity", phi));
    OK(m.get_value(&m, "sea_bottom_sediment__mean_of_deposition_age", age_col));
    OK(m.get_value(&m, "sea_bottom_sediment__thickness", thick));
    int thick_nodes = 0;
    double phi_sum = 0;
    for (int k = 0; k < size; ++k) {
        if (isfinite(age_col[k])) assert_true(age_col[k] >= -1e-9 && age_col[k] <= 10000.0 * (1 + 1e-12));
        if (thick[k] > 40.0) { /* about two disc diameters of sediment */
            ++thick_nodes;
            assert_true(isfinite(phi[k]) && phi[k] > 0.0 && phi[k] < 0.6);
            phi_sum += phi[k];
        }
    }
    assert_true(thick_nodes > 5);
    assert_true(phi_sum / thick_nodes > 0.1 && phi_sum / thick_nodes < 0.3); /* a random disc packing */
    free(phi); free(age_col); free(thick);

    /* The discs: grid 1, nodes at the disc centres, as many as there are discs. */
    OK(m.get_var_grid(&m, "sediment_particle_deposition__age", &grid));
    assert_int_equal(grid, 1);
    size_t n = 0;
    assert_int_equal(sedem_get_disc_count(sim, &n), SEDEM_OK);
    OK(m.get_grid_size(&m, grid, &size));
    assert_int_equal((size_t)size, n);
    OK(m.get_var_nbytes(&m, "sediment_particle_deposition__age", &nbytes));
    assert_int_equal(nbytes, 8 * size);
    double *age = malloc((size_t)nbytes), *gx = malloc((size_t)nbytes), *xy = malloc(2 * n * sizeof *xy);
    int64_t *ids = malloc(n * sizeof *ids);
    OK(m.get_value(&m, "sediment_particle_deposition__age", age));
    for (size_t k = 0; k < n; ++k) assert_true(age[k] == 10000.0 || age[k] == 0.0); /* packages at 0, 10 ka */
    OK(m.get_value(&m, "sediment_particle__identification_number", ids));
    OK(m.get_var_type(&m, "sediment_particle__identification_number", type));
    assert_string_equal(type, "int64_t");
    for (size_t k = 1; k < n; ++k) assert_true(ids[k] > ids[k - 1]);
    OK(m.get_grid_y(&m, grid, gx));
    size_t needed;
    assert_int_equal(sedem_get_field(sim, SEDEM_FIELD_POSITION, xy, 2 * n, &needed), SEDEM_OK);
    for (size_t k = 0; k < n; ++k) assert_true(gx[k] == xy[2 * k + 1]);
    OK(m.get_grid_type(&m, grid, type));
    assert_string_equal(type, "unstructured");
    int count;
    OK(m.get_grid_face_count(&m, grid, &count));
    assert_int_equal(count, 0);
    /* The rest of the unstructured-grid functions: no edges or faces between discs, no z. */
    OK(m.get_grid_node_count(&m, grid, &count));
    assert_int_equal(count, size);
    OK(m.get_grid_edge_count(&m, grid, &count));
    assert_int_equal(count, 0);
    int none[1] = {-7};
    OK(m.get_grid_edge_nodes(&m, grid, none));
    OK(m.get_grid_face_edges(&m, grid, none));
    OK(m.get_grid_face_nodes(&m, grid, none));
    OK(m.get_grid_nodes_per_face(&m, grid, none));
    assert_int_equal(none[0], -7); /* nothing written */
    FAILS(m.get_grid_z(&m, grid, gx), "no z");
    /* The profile's edges: the n - 1 segments between its nodes. */
    OK(m.get_grid_edge_count(&m, 0, &count));
    int nprof = 0;
    OK(m.get_grid_size(&m, 0, &nprof));
    assert_int_equal(count, nprof - 1);
    int *edges = malloc(2 * (size_t)count * sizeof *edges);
    OK(m.get_grid_edge_nodes(&m, 0, edges));
    assert_true(edges[0] == 0 && edges[1] == 1 && edges[2 * count - 1] == nprof - 1);
    free(edges);
    void *ptr = NULL;
    FAILS(m.get_value_ptr(&m, surface, &ptr), "get_value");
    assert_null(ptr);
    FAILS(m.get_grid_shape(&m, 1, &shape), "only grid 0");
    FAILS(m.get_grid_size(&m, 7, &size), "unknown grid 7");

    free(x); free(z); free(zc); free(age); free(gx); free(xy); free(ids);
    for (int k = 0; k < nout; ++k) free(names[k]);
    free(names);
    OK(m.finalize(&m));
}

/* A scene with a fault (the demo) offers its slip rate as an input, in m/yr; setting it drives
 * the fault from then on. */
static void test_basement_motion(void **state) {
    (void)state;
    Bmi m;
    register_bmi_sedem(&m);
    OK(m.initialize(&m, SEDEM_DEMO_SCENE));
    int nin;
    OK(m.get_input_item_count(&m, &nin));
    assert_int_equal(nin, 3); /* sea level, supply, slip rate */
    const char *slip = "bedrock_fault~normal__slip_rate";
    char units[BMI_MAX_UNITS_NAME];
    OK(m.get_var_units(&m, slip, units));
    assert_string_equal(units, "m yr-1");
    double v = 0;
    OK(m.get_value(&m, slip, &v));
    assert_true(fabs(v - 0.002) < 1e-15); /* the demo's 2 m/ka */
    v = 0.005;
    OK(m.set_value(&m, slip, &v));
    double ka = 0;
    assert_int_equal(sedem_scene_get_slip_rate(sedem_bmi_simulator(&m), &ka), SEDEM_OK);
    assert_true(fabs(ka - 5.0) < 1e-12);
    OK(m.update(&m));
    v = -1.0;
    FAILS(m.set_value(&m, slip, &v), "slip rate");
    FAILS(m.get_value(&m, "bedrock_block~tilting__rotation_rate", &v), "unknown variable");
    OK(m.finalize(&m));
}

/* A component saved through its simulator (sedem_save) starts again from the checkpoint: the
 * current time is the checkpoint's, and the run goes on as the saved one does. */
static void test_initialize_from_checkpoint(void **state) {
    (void)state;
    char path[256];
    snprintf(path, sizeof path, "/tmp/sedem_bmi_checkpoint_%ld.h5", (long)getpid());
    Bmi m, r;
    register_bmi_sedem(&m);
    register_bmi_sedem(&r);
    OK(m.initialize(&m, scene_path));
    OK(m.update_until(&m, 15000.0));
    assert_int_equal(sedem_save(sedem_bmi_simulator(&m), path), SEDEM_OK);
    OK(m.update_until(&m, 40000.0));
    OK(r.initialize(&r, path));
    double now = 0, t1 = 0;
    OK(r.get_current_time(&r, &now));
    OK(r.get_end_time(&r, &t1));
    assert_true(now == 15000.0 && t1 == 40000.0);
    OK(r.update_until(&r, 40000.0));
    int nbytes = 0, nbytes_r = 0;
    OK(m.get_var_nbytes(&m, "delta_sediment~placed__area", &nbytes));
    OK(r.get_var_nbytes(&r, "delta_sediment~placed__area", &nbytes_r));
    assert_int_equal(nbytes, nbytes_r);
    double a = 0, b = 1;
    OK(m.get_value(&m, "delta_sediment~placed__area", &a));
    OK(r.get_value(&r, "delta_sediment~placed__area", &b));
    assert_true(a == b);
    size_t na = 0, nb = 0;
    assert_int_equal(sedem_get_disc_count(sedem_bmi_simulator(&m), &na), SEDEM_OK);
    assert_int_equal(sedem_get_disc_count(sedem_bmi_simulator(&r), &nb), SEDEM_OK);
    assert_int_equal(na, nb);
    double *xa = malloc(2 * na * sizeof *xa), *xb = malloc(2 * nb * sizeof *xb);
    assert_int_equal(sedem_get_field(sedem_bmi_simulator(&m), SEDEM_FIELD_POSITION, xa, 2 * na, NULL), SEDEM_OK);
    assert_int_equal(sedem_get_field(sedem_bmi_simulator(&r), SEDEM_FIELD_POSITION, xb, 2 * nb, NULL), SEDEM_OK);
    assert_memory_equal(xa, xb, 2 * na * sizeof *xa);
    free(xa);
    free(xb);
    OK(m.finalize(&m));
    OK(r.finalize(&r));
    /* A damaged checkpoint is refused with the library's message. */
    FILE *f = fopen(path, "r+b");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    const long size = ftell(f);
    fclose(f);
    assert_int_equal(truncate(path, size / 2), 0);
    FAILS(m.initialize(&m, path), path);
    remove(path);
}

/* A failed initialize leaves a running model running and an unbound one unbound (nothing
 * allocated); a successful one replaces the running model. */
static void test_failed_initialize_keeps_the_model(void **state) {
    (void)state;
    Bmi m;
    register_bmi_sedem(&m);
    FAILS(m.initialize(&m, "/nonexistent/scene.yaml"), "/nonexistent/scene.yaml");
    assert_null(m.data);
    OK(m.initialize(&m, scene_path));
    OK(m.update(&m));
    FAILS(m.initialize(&m, "/nonexistent/scene.yaml"), "/nonexistent/scene.yaml");
    double now = 0;
    OK(m.get_current_time(&m, &now));
    assert_true(now == 10000.0);
    OK(m.update(&m));
    OK(m.initialize(&m, scene_path)); /* replaces it: back at the start */
    OK(m.get_current_time(&m, &now));
    assert_true(now == 0.0);
    OK(m.finalize(&m));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_function_is_set),
        cmocka_unit_test(test_time_and_updates),
        cmocka_unit_test(test_variables_inputs_and_outputs),
        cmocka_unit_test(test_basement_motion),
        cmocka_unit_test(test_initialize_from_checkpoint),
        cmocka_unit_test(test_failed_initialize_keeps_the_model),
    };
    return cmocka_run_group_tests_name("bmi_c", tests, write_scene, remove_scene);
}
