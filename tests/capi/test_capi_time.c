/* Time stepping: automatic and explicit time steps, the stability limit, step, advance, time and
 * step count. */
#include "capi_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Discs of r = 0.01 and 0.02 of one material (2000 kg/m^3, K_n 1e6, K_s 4e5: 3 K_s > K_n). */
static sedem_sim *two_disc_sim(uint32_t effects, double safety) {
    sedem_options o;
    sedem_options_init(&o);
    o.effects = effects;
    o.viscous_damping = 0.0;
    o.gravity[1] = 0.0;
    o.time_step_safety = safety;
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create(&o, &sim));
    sedem_material m;
    sedem_material_init(&m);
    m.density = 2000.0;
    m.normal_stiffness = 1.0e6;
    m.shear_stiffness = 4.0e5;
    int32_t id;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    const double xy[] = {0.0, 0.0, 1.0, 0.0}, r[] = {0.01, 0.02};
    const int32_t mat[] = {id, id};
    ASSERT_OK(sim, sedem_add_discs(sim, 2, xy, r, mat, NULL, NULL));
    return sim;
}

static void expect_time_step(const sedem_sim *sim, double safety, double m_min, double k) {
    double dt = 0.0, lim = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_OK(sim, sedem_get_time_step_limit(sim, &lim));
    ASSERT_NEAR(dt, safety * sqrt(m_min / k), 1e-14, 0.0);
    ASSERT_NEAR(lim, 2.0 / sqrt(2.0 * k / m_min), 1e-14, 0.0);
}

static void test_automatic_time_step_and_limit(void **state) {
    (void)state;
    const double m_small = capi_mass(2000.0, 0.01), m_big = capi_mass(2000.0, 0.02);
    /* Without rotation the bound is K_n; with rotation max(K_n, 3 K_s) = 1.2e6. */
    sedem_sim *plain = two_disc_sim(0u, 0.1);
    expect_time_step(plain, 0.1, m_small, 1.0e6);
    sedem_sim *rot = two_disc_sim(SEDEM_EFFECT_ROTATION, 0.1);
    expect_time_step(rot, 0.1, m_small, 1.2e6);
    sedem_sim *safe = two_disc_sim(0u, 0.3);
    expect_time_step(safe, 0.3, m_small, 1.0e6);
    /* The automatic step follows the discs present: without the light disc it grows. */
    const uint64_t light = 0;
    ASSERT_OK(plain, sedem_remove_discs(plain, 1, &light));
    expect_time_step(plain, 0.1, m_big, 1.0e6);
    sedem_destroy(plain);
    sedem_destroy(rot);
    sedem_destroy(safe);
}

static void test_time_step_needs_discs(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    int32_t m = capi_add_soft_material(sim);
    double dt = 4242.0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time_step(sim, &dt), SEDEM_ERR_WRONG_ORDER, "discs");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time_step_limit(sim, &dt), SEDEM_ERR_WRONG_ORDER, "discs");
    ASSERT_DBL_EQ(dt, 4242.0);
    /* Without discs and without an explicit step, nothing defines a step length. */
    ASSERT_FAIL_UNCHANGED(sim, sedem_step(sim, 1), SEDEM_ERR_WRONG_ORDER, "time step");
    ASSERT_FAIL_UNCHANGED(sim, sedem_advance(sim, 0.1), SEDEM_ERR_WRONG_ORDER, "time step");
    /* With a disc it works; removing the last disc brings the error back. */
    const double xy[] = {0.0, 0.0}, r = 0.01;
    uint64_t id;
    ASSERT_OK(sim, sedem_add_discs(sim, 1, xy, &r, &m, NULL, &id));
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    assert_true(dt > 0.0);
    ASSERT_OK(sim, sedem_remove_discs(sim, 1, &id));
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time_step(sim, &dt), SEDEM_ERR_WRONG_ORDER, "discs");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time_step_limit(sim, &dt), SEDEM_ERR_WRONG_ORDER, "discs");
    sedem_destroy(sim);
}

static void test_set_time_step_explicit_and_back_to_automatic(void **state) {
    sedem_sim *sim = *state;
    double auto_dt = 0.0, lim = 0.0, dt = 0.0, lim2 = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &auto_dt));
    ASSERT_OK(sim, sedem_get_time_step_limit(sim, &lim));
    assert_true(auto_dt < lim);
    ASSERT_OK(sim, sedem_set_time_step(sim, 0.5 * lim));
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_DBL_EQ(dt, 0.5 * lim);
    ASSERT_OK(sim, sedem_get_time_step_limit(sim, &lim2));
    ASSERT_DBL_EQ(lim2, lim); /* the limit depends on the discs, not on the chosen step */
    /* Steps use the explicit step. */
    const double t0 = capi_time(sim);
    const uint64_t s0 = capi_steps(sim);
    ASSERT_OK(sim, sedem_step(sim, 4));
    ASSERT_NEAR(capi_time(sim), t0 + 4.0 * 0.5 * lim, 1e-12, 0.0);
    assert_int_equal(capi_steps(sim), s0 + 4);
    /* Exactly the limit is allowed ("refused above"). */
    ASSERT_OK(sim, sedem_set_time_step(sim, lim));
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_DBL_EQ(dt, lim);
    /* 0 returns to automatic. */
    ASSERT_OK(sim, sedem_set_time_step(sim, 0.0));
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_DBL_EQ(dt, auto_dt);
}

static void test_set_time_step_bad_input(void **state) {
    sedem_sim *sim = *state;
    const double bad[] = {NAN, INFINITY, -INFINITY, -1e-6, -1.0};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_time_step(sim, bad[k]), SEDEM_ERR_INVALID_ARGUMENT, "time step");
    double lim = 0.0;
    ASSERT_OK(sim, sedem_get_time_step_limit(sim, &lim));
    char lim_text[64];
    snprintf(lim_text, sizeof lim_text, "%.10g", lim); /* the message prints the limit */
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_time_step(sim, 1.5 * lim), SEDEM_ERR_UNSTABLE_TIME_STEP, lim_text);
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_time_step(sim, lim * (1.0 + 1e-9)), SEDEM_ERR_UNSTABLE_TIME_STEP,
                          "stability limit");
    /* A refused step leaves an explicit step in force. */
    ASSERT_OK(sim, sedem_set_time_step(sim, 0.25 * lim));
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_time_step(sim, 10.0 * lim), SEDEM_ERR_UNSTABLE_TIME_STEP, lim_text);
    double dt = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_DBL_EQ(dt, 0.25 * lim);
}

static void test_step_advances_step_count(void **state) {
    sedem_sim *sim = *state;
    const double t0 = capi_time(sim);
    const uint64_t s0 = capi_steps(sim);
    assert_int_equal(s0, 20); /* the scene took 20 steps */
    double dt = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_NEAR(t0, 20.0 * dt, 1e-12, 0.0);
    double *p0 = capi_field(sim, SEDEM_FIELD_POSITION, NULL);
    ASSERT_OK(sim, sedem_step(sim, 7));
    assert_int_equal(capi_steps(sim), s0 + 7);
    ASSERT_NEAR(capi_time(sim), t0 + 7.0 * dt, 1e-12, 0.0);
    double *p1 = capi_field(sim, SEDEM_FIELD_POSITION, NULL);
    assert_memory_not_equal(p0, p1, 2 * CAPI_SCENE_DISCS * sizeof(double)); /* the discs moved */
    free(p0);
    free(p1);
    /* step(0) does nothing. */
    capi_snapshot a, b;
    capi_snapshot_take(sim, &a);
    ASSERT_OK(sim, sedem_step(sim, 0));
    capi_snapshot_take(sim, &b);
    capi_snapshot_expect_equal(&a, &b, __FILE__, __LINE__);
    capi_snapshot_free(&a);
    capi_snapshot_free(&b);
}

static void test_advance_lands_exactly(void **state) {
    sedem_sim *sim = *state;
    double dt = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    /* 10.5 steps: 10 full steps and one half step. */
    double t0 = capi_time(sim);
    uint64_t s0 = capi_steps(sim);
    const double d1 = 10.5 * dt;
    ASSERT_OK(sim, sedem_advance(sim, d1));
    assert_true(capi_time(sim) == t0 + d1);
    assert_int_equal(capi_steps(sim), s0 + 11);
    /* Shorter than one step: one short step. */
    t0 = capi_time(sim);
    s0 = capi_steps(sim);
    const double d2 = 0.3 * dt;
    ASSERT_OK(sim, sedem_advance(sim, d2));
    assert_true(capi_time(sim) == t0 + d2);
    assert_int_equal(capi_steps(sim), s0 + 1);
    /* A whole number of steps: no extra step. */
    t0 = capi_time(sim);
    s0 = capi_steps(sim);
    ASSERT_OK(sim, sedem_advance(sim, 10.0 * dt));
    assert_true(capi_time(sim) == t0 + 10.0 * dt);
    assert_int_equal(capi_steps(sim), s0 + 10);
    /* A round model time. */
    t0 = capi_time(sim);
    ASSERT_OK(sim, sedem_advance(sim, 0.01));
    assert_true(capi_time(sim) == t0 + 0.01);
    /* The automatic step is unchanged by the short remainder step. */
    double dt2 = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt2));
    ASSERT_DBL_EQ(dt2, dt);
}

static void test_advance_without_discs_uses_explicit_step(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    ASSERT_OK(sim, sedem_set_time_step(sim, 1e-3)); /* no discs: nothing to be unstable */
    ASSERT_OK(sim, sedem_advance(sim, 0.0105));
    assert_true(capi_time(sim) == 0.0105);
    assert_int_equal(capi_steps(sim), 11);
    ASSERT_OK(sim, sedem_step(sim, 2));
    assert_int_equal(capi_steps(sim), 13);
    ASSERT_NEAR(capi_time(sim), 0.0125, 1e-12, 0.0);
    sedem_destroy(sim);
}

static void test_advance_bad_duration(void **state) {
    sedem_sim *sim = *state;
    const double bad[] = {0.0, -0.0, -1e-3, NAN, INFINITY, -INFINITY};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_advance(sim, bad[k]), SEDEM_ERR_INVALID_ARGUMENT, "duration");
}

static void test_time_queries_null_pointers(void **state) {
    sedem_sim *sim = *state;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_time");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_step_count(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_step_count");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time_step(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_time_step");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_time_step_limit(sim, NULL), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_time_step_limit");
}

int capi_run_time(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_automatic_time_step_and_limit),
        cmocka_unit_test(test_time_step_needs_discs),
        cmocka_unit_test_setup_teardown(test_set_time_step_explicit_and_back_to_automatic, capi_setup_full,
                                        capi_teardown),
        cmocka_unit_test_setup_teardown(test_set_time_step_bad_input, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_step_advances_step_count, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_advance_lands_exactly, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_advance_without_discs_uses_explicit_step),
        cmocka_unit_test_setup_teardown(test_advance_bad_duration, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_time_queries_null_pointers, capi_setup_full, capi_teardown),
    };
    return cmocka_run_group_tests_name("capi_time", tests, NULL, NULL);
}
