/* Calibration (sedem_calibrate_repose, sedem_calibrate_biaxial) on small, soft samples: the
 * *_init defaults, results that follow the material (friction steepens a heap and strengthens a
 * sample), the per-pressure tests, and each kind of bad input with nothing written. */
#include "capi_test.h"

#include <math.h>
#include <string.h>

/* Soft springs and metre-sized discs: a long time step, so the heaps pour in about a second. */
static sedem_material soft(double mu) {
    sedem_material m;
    sedem_material_init(&m);
    m.density = 2000;
    m.normal_stiffness = 2e7;
    m.shear_stiffness = 2.0 / 7.0 * 2e7;
    m.friction = mu;
    return m;
}

static sedem_repose_options small_heap(void) {
    sedem_repose_options o;
    sedem_repose_options_init(&o);
    o.radius_min = 0.5;
    o.radius_max = 1.0;
    o.radius_mean = 0.0;
    o.discs = 250;
    o.viscous_damping = 1e3;
    return o;
}

static void test_calibration_defaults(void **state) {
    (void)state;
    sedem_repose_options r;
    memset(&r, 0xEF, sizeof r);
    sedem_repose_options_init(&r);
    assert_int_equal(r.struct_size, sizeof r);
    ASSERT_DBL_EQ(r.radius_mean, 15.42);
    ASSERT_DBL_EQ(r.time_step_safety, 0.3);
    ASSERT_DBL_EQ(r.viscous_damping, 1e5);
    ASSERT_DBL_EQ(r.gravity, 9.81);
    assert_int_equal(r.rotation, 0);
    assert_int_equal(r.discs, 1600);
    assert_int_equal(r.threads, 1);
    sedem_biaxial_options b;
    memset(&b, 0xEF, sizeof b);
    sedem_biaxial_options_init(&b);
    assert_int_equal(b.struct_size, sizeof b);
    ASSERT_DBL_EQ(b.compaction_friction, 0.1);
    ASSERT_DBL_EQ(b.max_axial_strain, 0.15);
    ASSERT_DBL_EQ(b.critical_from, 0.10);
    assert_int_equal(b.discs, 1000);
}

static void test_repose_follows_friction(void **state) {
    (void)state;
    const sedem_repose_options o = small_heap();
    double angle[2];
    const double mu[2] = {0.1, 0.8};
    for (int k = 0; k < 2; ++k) {
        const sedem_material m = soft(mu[k]);
        sedem_repose_result r;
        sedem_repose_result_init(&r);
        ASSERT_OK(NULL, sedem_calibrate_repose(&m, &o, &r));
        assert_int_equal(r.settled, 1);
        assert_int_equal(r.lost, 0);
        assert_true(r.angle_deg > 5.0 && r.angle_deg < 80.0);
        assert_true(r.runout_m > 0 && r.height_m > 0 && r.steps > 0 && r.model_time_s > 0);
        angle[k] = r.angle_deg;
    }
    assert_true(angle[1] > angle[0] + 5.0);
}

static void test_repose_bad_input(void **state) {
    (void)state;
    sedem_material m = soft(0.3);
    sedem_repose_options o = small_heap();
    sedem_repose_result r;
    sedem_repose_result_init(&r);
    r.angle_deg = CAPI_SENTINEL;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(NULL, &o, &r), SEDEM_ERR_NULL_ARGUMENT, "material");
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, NULL, &r), SEDEM_ERR_NULL_ARGUMENT, "options");
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, NULL), SEDEM_ERR_NULL_ARGUMENT, "result");
    o.radius_min = -1;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "sedem_calibrate_repose: radii");
    o = small_heap();
    o.radius_mean = 0.9;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "radius_mean");
    o = small_heap();
    o.rotation = 2;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "rotation");
    o = small_heap();
    o.time_step_safety = 2.0;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "time_step_safety");
    o = small_heap();
    o.gravity = 0;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "gravity");
    o = small_heap();
    o.struct_size = 8;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    o = small_heap();
    m.struct_size = 8;
    ASSERT_FAIL(NULL, sedem_calibrate_repose(&m, &o, &r), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    ASSERT_DBL_EQ(r.angle_deg, CAPI_SENTINEL);
}

static sedem_biaxial_options small_sample(void) {
    sedem_biaxial_options o;
    sedem_biaxial_options_init(&o);
    o.radius_min = 0.5;
    o.radius_max = 1.0;
    o.radius_mean = 0.0;
    o.discs = 150;
    o.viscous_damping = 1e3;
    o.compaction_friction = 0.0;
    o.max_axial_strain = 0.04;
    o.critical_from = 0.025;
    return o;
}

static void test_biaxial_follows_friction(void **state) {
    (void)state;
    const sedem_biaxial_options o = small_sample();
    const double p[2] = {2e4, 1e5}; /* soft springs: pressures that overlap the discs by < 1 % */
    double peak[2];
    const double mu[2] = {0.0, 0.5};
    for (int k = 0; k < 2; ++k) {
        const sedem_material m = soft(mu[k]);
        sedem_biaxial_test t[2];
        size_t needed = 0;
        sedem_biaxial_result r;
        sedem_biaxial_result_init(&r);
        ASSERT_OK(NULL, sedem_calibrate_biaxial(&m, &o, 2, p, t, 2, &needed, &r));
        assert_int_equal(needed, 2);
        assert_int_equal(r.compacted, 1);
        for (int j = 0; j < 2; ++j) {
            ASSERT_DBL_EQ(t[j].confining_pa, p[j]);
            assert_true(t[j].porosity > 0.08 && t[j].porosity < 0.3);
            assert_true(t[j].peak_angle_deg >= t[j].critical_angle_deg - 1e-9);
            assert_int_equal(t[j].compacted, 1);
        }
        ASSERT_NEAR(r.bulk_friction, tan(r.peak_friction_angle_deg * 3.14159265358979323846 / 180.0), 1e-12, 0.0);
        peak[k] = r.peak_friction_angle_deg;
    }
    assert_true(peak[0] < 20.0);
    assert_true(peak[1] > peak[0] + 10.0);
}

static void test_biaxial_bad_input(void **state) {
    (void)state;
    const sedem_material m = soft(0.3);
    sedem_biaxial_options o = small_sample();
    const double p[2] = {2e4, 1e5}, bad_p[1] = {-1.0};
    sedem_biaxial_test t[2];
    t[0].porosity = CAPI_SENTINEL;
    size_t needed = 0;
    sedem_biaxial_result r;
    sedem_biaxial_result_init(&r);
    r.bulk_friction = CAPI_SENTINEL;
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 2, p, t, 1, &needed, &r), SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    assert_int_equal(needed, 2);
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 0, p, t, 2, &needed, &r), SEDEM_ERR_INVALID_ARGUMENT, "n_pressures");
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 2, NULL, t, 2, &needed, &r), SEDEM_ERR_NULL_ARGUMENT, "confining_pa");
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 1, bad_p, t, 2, &needed, &r), SEDEM_ERR_INVALID_ARGUMENT,
                "sedem_calibrate_biaxial");
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(NULL, &o, 2, p, t, 2, &needed, &r), SEDEM_ERR_NULL_ARGUMENT, "material");
    o.compaction_friction = -0.1;
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 2, p, t, 2, &needed, &r), SEDEM_ERR_INVALID_ARGUMENT,
                "compaction_friction");
    o = small_sample();
    o.critical_from = 0.05;
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 2, p, t, 2, &needed, &r), SEDEM_ERR_INVALID_ARGUMENT,
                "critical_from");
    o = small_sample();
    o.threads = -1;
    ASSERT_FAIL(NULL, sedem_calibrate_biaxial(&m, &o, 2, p, t, 2, &needed, &r), SEDEM_ERR_INVALID_ARGUMENT, "threads");
    ASSERT_DBL_EQ(r.bulk_friction, CAPI_SENTINEL);
    ASSERT_DBL_EQ(t[0].porosity, CAPI_SENTINEL);
}

int capi_run_calibration(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_calibration_defaults),
        cmocka_unit_test(test_repose_follows_friction),
        cmocka_unit_test(test_repose_bad_input),
        cmocka_unit_test(test_biaxial_follows_friction),
        cmocka_unit_test(test_biaxial_bad_input),
    };
    return cmocka_run_group_tests_name("capi_calibration", tests, NULL, NULL);
}
