/* Discs: adding, removing, counting, losing, and the bulk queries (fields, ids, materials). */
#include "capi_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Two materials on a fresh simulator: 0 = soft (2000 kg/m^3), 1 = light (1000 kg/m^3). */
static void two_materials(sedem_sim *sim) {
    assert_int_equal(capi_add_soft_material(sim), 0);
    sedem_material m;
    sedem_material_init(&m);
    m.density = 1000.0;
    m.normal_stiffness = 2.0e6;
    m.shear_stiffness = 5.0e5;
    int32_t id = -1;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    assert_int_equal(id, 1);
}
static const double kDensity[2] = {CAPI_SOFT_DENSITY, 1000.0};

/* ---- adding ------------------------------------------------------------------------------------------ */
static void test_add_discs_success(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_ROTATION, 0.0, 0.0);
    two_materials(sim);
    const double xy[] = {0.1, 0.2, -0.3, 0.4, 0.5, -0.6};
    const double r[] = {0.01, 0.02, 0.015};
    const int32_t mat[] = {1, 0, 1};
    const double v[] = {1.0, -2.0, 0.0, 0.5, -0.25, 0.0};
    uint64_t ids[3] = {99, 99, 99};
    ASSERT_OK(sim, sedem_add_discs(sim, 3, xy, r, mat, v, ids));
    assert_int_equal(ids[0], 0);
    assert_int_equal(ids[1], 1);
    assert_int_equal(ids[2], 2);
    assert_int_equal(capi_disc_count(sim), 3);

    /* vxy NULL: at rest; ids NULL: allowed. */
    const double xy2[] = {0.7, 0.7, -0.7, -0.7};
    const double r2[] = {0.012, 0.011};
    const int32_t mat2[] = {0, 0};
    ASSERT_OK(sim, sedem_add_discs(sim, 2, xy2, r2, mat2, NULL, NULL));
    assert_int_equal(capi_disc_count(sim), 5);

    size_t n = 0;
    double *pos = capi_field(sim, SEDEM_FIELD_POSITION, &n);
    assert_int_equal(n, 10);
    double *vel = capi_field(sim, SEDEM_FIELD_VELOCITY, NULL);
    double *rad = capi_field(sim, SEDEM_FIELD_RADIUS, &n);
    assert_int_equal(n, 5);
    double *mass = capi_field(sim, SEDEM_FIELD_MASS, NULL);
    double *created = capi_field(sim, SEDEM_FIELD_CREATION_TIME, NULL);
    double *force = capi_field(sim, SEDEM_FIELD_FORCE, NULL);
    double *angle = capi_field(sim, SEDEM_FIELD_ANGLE, NULL);
    double *omega = capi_field(sim, SEDEM_FIELD_ANGULAR_VELOCITY, NULL);
    const double all_xy[] = {0.1, 0.2, -0.3, 0.4, 0.5, -0.6, 0.7, 0.7, -0.7, -0.7};
    const double all_v[] = {1.0, -2.0, 0.0, 0.5, -0.25, 0.0, 0.0, 0.0, 0.0, 0.0};
    const double all_r[] = {0.01, 0.02, 0.015, 0.012, 0.011};
    const int32_t all_m[] = {1, 0, 1, 0, 0};
    for (int k = 0; k < 10; ++k) {
        ASSERT_DBL_EQ(pos[k], all_xy[k]);
        ASSERT_DBL_EQ(vel[k], all_v[k]);
        assert_true(isfinite(force[k]));
    }
    for (int k = 0; k < 5; ++k) {
        ASSERT_DBL_EQ(rad[k], all_r[k]);
        ASSERT_NEAR(mass[k], capi_mass(kDensity[all_m[k]], all_r[k]), 1e-15, 0.0);
        ASSERT_DBL_EQ(created[k], 0.0);
        ASSERT_DBL_EQ(angle[k], 0.0);
        ASSERT_DBL_EQ(omega[k], 0.0);
    }
    int32_t dm[5];
    uint64_t di[5];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_materials(sim, dm, 5, &needed));
    assert_int_equal(needed, 5);
    ASSERT_OK(sim, sedem_get_ids(sim, di, 5, &needed));
    assert_int_equal(needed, 5);
    for (int k = 0; k < 5; ++k) {
        assert_int_equal(dm[k], all_m[k]);
        assert_int_equal(di[k], (uint64_t)k);
    }
    free(pos); free(vel); free(rad); free(mass); free(created); free(force); free(angle); free(omega);

    /* A disc added later carries the model time of its addition and the next id. */
    ASSERT_OK(sim, sedem_advance(sim, 0.0123));
    const double t = capi_time(sim);
    assert_true(t > 0.0);
    const double xy3[] = {0.0, -0.9}, r3 = 0.01;
    const int32_t m3 = 1;
    uint64_t id3 = 99;
    ASSERT_OK(sim, sedem_add_discs(sim, 1, xy3, &r3, &m3, NULL, &id3));
    assert_int_equal(id3, 5);
    created = capi_field(sim, SEDEM_FIELD_CREATION_TIME, &n);
    assert_int_equal(n, 6);
    for (int k = 0; k < 5; ++k) ASSERT_DBL_EQ(created[k], 0.0);
    ASSERT_DBL_EQ(created[5], t);
    free(created);
    sedem_destroy(sim);
}

static void test_add_zero_discs(void **state) {
    sedem_sim *sim = *state;
    capi_snapshot a, b;
    capi_snapshot_take(sim, &a);
    ASSERT_OK(sim, sedem_add_discs(sim, 0, NULL, NULL, NULL, NULL, NULL));
    capi_snapshot_take(sim, &b);
    capi_snapshot_expect_equal(&a, &b, __FILE__, __LINE__);
    capi_snapshot_free(&a);
    capi_snapshot_free(&b);
}

static void test_add_discs_bad_input(void **state) {
    sedem_sim *sim = *state; /* domain [-1, 1]^2, materials 0 and 1 */
    const double xy[] = {0.1, 0.3}, r = 0.01, v[] = {0.0, 0.0};
    const int32_t m = 0;
    uint64_t id = 4242;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, NULL, &r, &m, v, &id), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_add_discs");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, xy, NULL, &m, v, &id), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_add_discs");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, xy, &r, NULL, v, &id), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_add_discs");

    const double bad_pos[][2] = {{NAN, 0.3}, {0.1, NAN}, {INFINITY, 0.3}, {0.1, -INFINITY}};
    for (size_t k = 0; k < 4; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, bad_pos[k], &r, &m, v, &id), SEDEM_ERR_INVALID_ARGUMENT,
                              "position is not finite");
    const double outside[][2] = {{1.5, 0.0}, {-1.01, 0.0}, {0.0, 1.0001}, {0.0, -2.0}};
    for (size_t k = 0; k < 4; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, outside[k], &r, &m, v, &id), SEDEM_ERR_INVALID_ARGUMENT,
                              "outside the domain box");
    const double bad_r[] = {0.0, -0.01, NAN, INFINITY, -INFINITY};
    for (size_t k = 0; k < 5; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, xy, &bad_r[k], &m, v, &id), SEDEM_ERR_INVALID_ARGUMENT,
                              "radius");
    const int32_t bad_m[] = {-1, 2, 1000};
    for (size_t k = 0; k < 3; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, xy, &r, &bad_m[k], v, &id), SEDEM_ERR_UNKNOWN_ID,
                              "material");
    const double bad_v[][2] = {{NAN, 0.0}, {0.0, INFINITY}, {-INFINITY, 1.0}};
    for (size_t k = 0; k < 3; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, xy, &r, &m, bad_v[k], &id), SEDEM_ERR_INVALID_ARGUMENT,
                              "velocity");
    assert_int_equal(capi_disc_count(sim), CAPI_SCENE_DISCS);
}

static void test_add_discs_batch_is_all_or_nothing(void **state) {
    sedem_sim *sim = *state;
    const double xy[] = {0.1, 0.3, 0.2, 0.3, 0.3, 0.3};
    const double r_bad_last[] = {0.01, 0.01, 0.0};
    const int32_t m[] = {0, 1, 0};
    const int32_t m_bad_middle[] = {0, 7, 0};
    const double r[] = {0.01, 0.01, 0.01};
    /* The message names the offending disc's index in the batch. */
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 3, xy, r_bad_last, m, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT,
                          "disc 2");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 3, xy, r, m_bad_middle, NULL, NULL), SEDEM_ERR_UNKNOWN_ID,
                          "disc 1");
    const double xy_out[] = {0.1, 0.3, 0.2, 0.3, 0.3, 3.0};
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 3, xy_out, r, m, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT,
                          "disc 2");
    /* The ids skipped by failures are not consumed: the next disc gets the next id. */
    uint64_t ids[3] = {0, 0, 0};
    ASSERT_OK(sim, sedem_add_discs(sim, 3, xy, r, m, NULL, ids));
    assert_int_equal(ids[0], CAPI_SCENE_DISCS);
    assert_int_equal(ids[1], CAPI_SCENE_DISCS + 1);
    assert_int_equal(ids[2], CAPI_SCENE_DISCS + 2);
}

static void test_add_lighter_disc_under_explicit_dt_is_refused(void **state) {
    sedem_sim *sim = *state;
    double lim = 0.0;
    ASSERT_OK(sim, sedem_get_time_step_limit(sim, &lim));
    ASSERT_OK(sim, sedem_set_time_step(sim, 0.9 * lim));
    /* The lightest scene disc is material 1 (1000 kg/m^3) with r = 0.01; r/4 has 1/16 the mass, so
     * its limit is lim/4. */
    const double xy[] = {0.1, 0.4}, r_light = 0.0025, r_same = 0.01;
    const int32_t m = 1;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, xy, &r_light, &m, NULL, NULL), SEDEM_ERR_UNSTABLE_TIME_STEP,
                          "unstable");
    double dt = 0.0;
    ASSERT_OK(sim, sedem_get_time_step(sim, &dt));
    ASSERT_DBL_EQ(dt, 0.9 * lim);
    /* As heavy as the lightest present: accepted. */
    ASSERT_OK(sim, sedem_add_discs(sim, 1, xy, &r_same, &m, NULL, NULL));
    assert_int_equal(capi_disc_count(sim), CAPI_SCENE_DISCS + 1);
}

/* ---- removing ------------------------------------------------------------------------------------------ */
static sedem_sim *five_free_discs(void) {
    sedem_sim *sim = capi_create(0u, 0.0, 0.0);
    two_materials(sim);
    const double xy[] = {0.0, 0.0, 0.1, 0.0, 0.2, 0.0, 0.3, 0.0, 0.4, 0.0};
    const double r[] = {0.01, 0.011, 0.012, 0.013, 0.014};
    const int32_t m[] = {0, 1, 0, 1, 0};
    ASSERT_OK(sim, sedem_add_discs(sim, 5, xy, r, m, NULL, NULL));
    return sim;
}

static void test_remove_discs_removes_the_right_ids(void **state) {
    (void)state;
    sedem_sim *sim = five_free_discs();
    ASSERT_OK(sim, sedem_step(sim, 3));
    const uint64_t gone[] = {3, 1};
    ASSERT_OK(sim, sedem_remove_discs(sim, 2, gone));
    assert_int_equal(capi_disc_count(sim), 3);
    uint64_t ids[3];
    int32_t mats[3];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_ids(sim, ids, 3, &needed));
    assert_int_equal(needed, 3);
    assert_int_equal(ids[0], 0);
    assert_int_equal(ids[1], 2);
    assert_int_equal(ids[2], 4);
    ASSERT_OK(sim, sedem_get_materials(sim, mats, 3, &needed));
    assert_int_equal(mats[0], 0);
    assert_int_equal(mats[1], 0);
    assert_int_equal(mats[2], 0);
    double *pos = capi_field(sim, SEDEM_FIELD_POSITION, NULL);
    double *rad = capi_field(sim, SEDEM_FIELD_RADIUS, NULL);
    ASSERT_DBL_EQ(pos[0], 0.0);
    ASSERT_DBL_EQ(pos[2], 0.2);
    ASSERT_DBL_EQ(pos[4], 0.4);
    ASSERT_DBL_EQ(rad[0], 0.01);
    ASSERT_DBL_EQ(rad[1], 0.012);
    ASSERT_DBL_EQ(rad[2], 0.014);
    free(pos);
    free(rad);
    /* n = 0 is a no-op, even with NULL ids. */
    ASSERT_OK(sim, sedem_remove_discs(sim, 0, NULL));
    assert_int_equal(capi_disc_count(sim), 3);
    /* Ids are never reused. */
    const double xy[] = {0.6, 0.6}, r = 0.01;
    const int32_t m = 1;
    uint64_t id = 0;
    ASSERT_OK(sim, sedem_add_discs(sim, 1, xy, &r, &m, NULL, &id));
    assert_int_equal(id, 5);
    /* Removing everything leaves an empty simulator; removal is not "lost". */
    const uint64_t rest[] = {5, 0, 4, 2};
    ASSERT_OK(sim, sedem_remove_discs(sim, 4, rest));
    assert_int_equal(capi_disc_count(sim), 0);
    uint64_t lost = 99;
    ASSERT_OK(sim, sedem_get_lost_count(sim, &lost));
    assert_int_equal(lost, 0);
    sedem_destroy(sim);
}

static void test_remove_discs_bad_input(void **state) {
    sedem_sim *sim = *state;
    const uint64_t unknown[] = {999};
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 1, unknown), SEDEM_ERR_UNKNOWN_ID, "999");
    const uint64_t twice[] = {2, 2};
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 2, twice), SEDEM_ERR_INVALID_ARGUMENT, "twice");
    const uint64_t twice_apart[] = {1, 4, 1};
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 3, twice_apart), SEDEM_ERR_INVALID_ARGUMENT, "twice");
    const uint64_t partly_unknown[] = {0, 3, 5}; /* 5 has not been assigned yet */
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 3, partly_unknown), SEDEM_ERR_UNKNOWN_ID, "unknown disc id");
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 1, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_remove_discs");
    /* An id that existed but was removed is unknown. */
    const uint64_t one[] = {1};
    ASSERT_OK(sim, sedem_remove_discs(sim, 1, one));
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 1, one), SEDEM_ERR_UNKNOWN_ID, "unknown disc id");
    assert_int_equal(capi_disc_count(sim), CAPI_SCENE_DISCS - 1);
}

/* ---- counts and lost discs ---------------------------------------------------------------------------- */
static void test_counts_null_pointers(void **state) {
    sedem_sim *sim = *state;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_disc_count(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_disc_count");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_lost_count(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_lost_count");
}

static void test_disc_leaving_the_box_is_lost(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(0u, 0.0, 0.0); /* box [-1, 1]^2 */
    two_materials(sim);
    const double xy[] = {0.0, 0.0, 0.9, 0.0, -0.5, -0.5};
    const double r[] = {0.01, 0.01, 0.01};
    const int32_t m[] = {0, 0, 1};
    const double v[] = {0.0, 0.0, 50.0, 0.0, 0.0, 0.0};
    ASSERT_OK(sim, sedem_add_discs(sim, 3, xy, r, m, v, NULL));
    uint64_t lost = 99;
    ASSERT_OK(sim, sedem_get_lost_count(sim, &lost));
    assert_int_equal(lost, 0);
    ASSERT_OK(sim, sedem_advance(sim, 0.01)); /* disc 1 travels 0.5 m: out through x = 1 */
    ASSERT_OK(sim, sedem_get_lost_count(sim, &lost));
    assert_int_equal(lost, 1);
    assert_int_equal(capi_disc_count(sim), 2);
    uint64_t ids[2];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_ids(sim, ids, 2, &needed));
    assert_int_equal(needed, 2);
    assert_int_equal(ids[0], 0);
    assert_int_equal(ids[1], 2);
    /* The lost disc's id is gone for good. */
    const uint64_t gone = 1;
    ASSERT_FAIL_UNCHANGED(sim, sedem_remove_discs(sim, 1, &gone), SEDEM_ERR_UNKNOWN_ID, "unknown disc id");
    sedem_destroy(sim);
}

/* ---- bulk queries ------------------------------------------------------------------------------------- */
static void test_fields_in_ascending_id_order_after_reordering(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(0u, 0.0, 0.0); /* no forces at all: positions stay exact */
    two_materials(sim);
    /* Ids in reverse of the cell (row-major from the lower-left) order. */
    const double xy[] = {0.9, 0.9, -0.5, 0.9, 0.0, 0.0, 0.9, -0.9, 0.5, -0.9, -0.9, -0.9};
    const double r[] = {0.01, 0.011, 0.012, 0.013, 0.014, 0.015};
    const int32_t m[] = {0, 1, 1, 0, 1, 0};
    ASSERT_OK(sim, sedem_add_discs(sim, 6, xy, r, m, NULL, NULL));
    ASSERT_OK(sim, sedem_step(sim, 3)); /* the neighbour build re-sorts the storage */
    uint64_t ids[6];
    int32_t mats[6];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_ids(sim, ids, 6, &needed));
    ASSERT_OK(sim, sedem_get_materials(sim, mats, 6, &needed));
    double *pos = capi_field(sim, SEDEM_FIELD_POSITION, NULL);
    double *rad = capi_field(sim, SEDEM_FIELD_RADIUS, NULL);
    double *mass = capi_field(sim, SEDEM_FIELD_MASS, NULL);
    for (int k = 0; k < 6; ++k) {
        assert_int_equal(ids[k], (uint64_t)k);
        assert_int_equal(mats[k], m[k]);
        ASSERT_DBL_EQ(pos[2 * k], xy[2 * k]);
        ASSERT_DBL_EQ(pos[2 * k + 1], xy[2 * k + 1]);
        ASSERT_DBL_EQ(rad[k], r[k]);
        ASSERT_NEAR(mass[k], capi_mass(kDensity[m[k]], r[k]), 1e-15, 0.0);
    }
    free(pos); free(rad); free(mass);
    sedem_destroy(sim);
}

static void test_force_field_is_last_step_force(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(0u, 0.5, -9.81);
    two_materials(sim);
    const double xy[] = {0.0, 0.5, 0.5, 0.5}, r[] = {0.01, 0.02};
    const int32_t m[] = {0, 1};
    ASSERT_OK(sim, sedem_add_discs(sim, 2, xy, r, m, NULL, NULL));
    ASSERT_OK(sim, sedem_step(sim, 1));
    double *f = capi_field(sim, SEDEM_FIELD_FORCE, NULL);
    for (int k = 0; k < 2; ++k) { /* free flight: gravity only */
        const double mass = capi_mass(kDensity[m[k]], r[k]);
        ASSERT_NEAR(f[2 * k], mass * 0.5, 1e-14, 0.0);
        ASSERT_NEAR(f[2 * k + 1], mass * -9.81, 1e-14, 0.0);
    }
    free(f);
    sedem_destroy(sim);
}

static void test_get_field_buffers(void **state) {
    sedem_sim *sim = *state; /* full effects: every field exists */
    for (int f = 0; f < CAPI_N_FIELDS; ++f) {
        const size_t need = CAPI_SCENE_DISCS * (size_t)sedem_field_components((sedem_field)f);
        double buf[2 * CAPI_SCENE_DISCS + 3];
        size_t needed = 0;
        ASSERT_FAIL_UNCHANGED(sim, sedem_get_field(sim, (sedem_field)f, NULL, 0, &needed),
                              SEDEM_ERR_BUFFER_TOO_SMALL, "sedem_get_field");
        assert_int_equal(needed, need);
        for (size_t k = 0; k < need + 3; ++k) buf[k] = CAPI_SENTINEL;
        needed = 0;
        ASSERT_FAIL_UNCHANGED(sim, sedem_get_field(sim, (sedem_field)f, buf, need - 1, &needed),
                              SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
        assert_int_equal(needed, need);
        for (size_t k = 0; k < need + 3; ++k) ASSERT_DBL_EQ(buf[k], CAPI_SENTINEL);
        ASSERT_FAIL_UNCHANGED(sim, sedem_get_field(sim, (sedem_field)f, NULL, need, &needed),
                              SEDEM_ERR_NULL_ARGUMENT, "sedem_get_field");
        needed = 0;
        ASSERT_OK(sim, sedem_get_field(sim, (sedem_field)f, buf, need + 3, &needed));
        assert_int_equal(needed, need);
        for (size_t k = 0; k < need; ++k) assert_true(isfinite(buf[k]));
        for (size_t k = need; k < need + 3; ++k) ASSERT_DBL_EQ(buf[k], CAPI_SENTINEL);
    }
    /* The scene radii in id order. */
    double rad[CAPI_SCENE_DISCS];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_RADIUS, rad, CAPI_SCENE_DISCS, &needed));
    const double r[] = {0.02, 0.015, 0.02, 0.01, 0.012};
    for (int k = 0; k < CAPI_SCENE_DISCS; ++k) ASSERT_DBL_EQ(rad[k], r[k]);
}

static void test_get_ids_and_materials_buffers(void **state) {
    sedem_sim *sim = *state;
    uint64_t ids[CAPI_SCENE_DISCS + 2];
    int32_t mats[CAPI_SCENE_DISCS + 2];
    size_t needed = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_ids(sim, NULL, 0, &needed), SEDEM_ERR_BUFFER_TOO_SMALL, "sedem_get_ids");
    assert_int_equal(needed, CAPI_SCENE_DISCS);
    needed = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_materials(sim, NULL, 0, &needed), SEDEM_ERR_BUFFER_TOO_SMALL,
                          "sedem_get_materials");
    assert_int_equal(needed, CAPI_SCENE_DISCS);
    for (int k = 0; k < CAPI_SCENE_DISCS + 2; ++k) { ids[k] = 4242u; mats[k] = 4242; }
    needed = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_ids(sim, ids, CAPI_SCENE_DISCS - 1, &needed), SEDEM_ERR_BUFFER_TOO_SMALL,
                          "needed");
    assert_int_equal(needed, CAPI_SCENE_DISCS);
    needed = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_materials(sim, mats, 1, &needed), SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    assert_int_equal(needed, CAPI_SCENE_DISCS);
    for (int k = 0; k < CAPI_SCENE_DISCS + 2; ++k) {
        assert_int_equal(ids[k], 4242u);
        assert_int_equal(mats[k], 4242);
    }
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_ids(sim, NULL, CAPI_SCENE_DISCS, &needed), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_ids");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_materials(sim, NULL, CAPI_SCENE_DISCS, &needed), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_materials");
    ASSERT_OK(sim, sedem_get_ids(sim, ids, CAPI_SCENE_DISCS + 2, &needed));
    assert_int_equal(needed, CAPI_SCENE_DISCS);
    ASSERT_OK(sim, sedem_get_materials(sim, mats, CAPI_SCENE_DISCS + 2, &needed));
    const int32_t m[] = {0, 1, 0, 1, 0};
    for (int k = 0; k < CAPI_SCENE_DISCS; ++k) {
        assert_int_equal(ids[k], (uint64_t)k);
        assert_int_equal(mats[k], m[k]);
    }
    assert_int_equal(ids[CAPI_SCENE_DISCS], 4242u);
    assert_int_equal(mats[CAPI_SCENE_DISCS], 4242);
}

static void test_queries_on_empty_simulator(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_ROTATION, 0.0, -9.81);
    for (int f = 0; f < CAPI_N_FIELDS; ++f) {
        size_t needed = 99;
        ASSERT_OK(sim, sedem_get_field(sim, (sedem_field)f, NULL, 0, &needed));
        assert_int_equal(needed, 0);
    }
    size_t needed = 99;
    ASSERT_OK(sim, sedem_get_ids(sim, NULL, 0, &needed));
    assert_int_equal(needed, 0);
    needed = 99;
    ASSERT_OK(sim, sedem_get_materials(sim, NULL, 0, &needed));
    assert_int_equal(needed, 0);
    sedem_destroy(sim);
}

static void test_get_field_unknown_field(void **state) {
    sedem_sim *sim = *state;
    double buf[4 * CAPI_SCENE_DISCS];
    size_t needed = 0;
    const int bad[] = {9, 12, 15}; /* within the enum's value range, see test_status_names */
    for (size_t k = 0; k < 3; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_get_field(sim, (sedem_field)bad[k], buf, 4 * CAPI_SCENE_DISCS, &needed),
                              SEDEM_ERR_INVALID_ARGUMENT, "unknown field");
}

static void test_rotation_fields_need_rotation(void **state) {
    sedem_sim *sim = *state; /* default effects: no ROTATION */
    const sedem_field rot[] = {SEDEM_FIELD_ANGLE, SEDEM_FIELD_ANGULAR_VELOCITY, SEDEM_FIELD_TORQUE};
    for (size_t k = 0; k < 3; ++k) {
        double buf[CAPI_SCENE_DISCS];
        for (int j = 0; j < CAPI_SCENE_DISCS; ++j) buf[j] = CAPI_SENTINEL;
        size_t needed = 0;
        ASSERT_FAIL_UNCHANGED(sim, sedem_get_field(sim, rot[k], buf, CAPI_SCENE_DISCS, &needed),
                              SEDEM_ERR_EFFECT_OFF, "SEDEM_EFFECT_ROTATION");
        for (int j = 0; j < CAPI_SCENE_DISCS; ++j) ASSERT_DBL_EQ(buf[j], CAPI_SENTINEL);
    }
    /* The translational fields are there. */
    double *pos = capi_field(sim, SEDEM_FIELD_POSITION, NULL);
    free(pos);
}

static void test_rotation_fields_follow_rotation(void **state) {
    (void)state;
    /* A disc sliding along a frictional floor starts to roll: omega < 0 for motion in +x. */
    sedem_sim *sim = capi_create(SEDEM_EFFECT_ROTATION, 0.0, -9.81);
    int32_t m = capi_add_soft_material(sim), floor_id;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &floor_id));
    const double floor_xy[] = {-1.0, 0.0, 1.0, 0.0};
    ASSERT_OK(sim, sedem_add_polyline(sim, floor_id, floor_xy, 2, 0, NULL));
    const double r = 0.01, xy[] = {0.0, r - 1e-5}, v0[] = {0.5, 0.0};
    ASSERT_OK(sim, sedem_add_discs(sim, 1, xy, &r, &m, v0, NULL));
    ASSERT_OK(sim, sedem_advance(sim, 0.01));
    double angle = 0.0, omega = 0.0, torque = 0.0;
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_ANGLE, &angle, 1, &needed));
    assert_int_equal(needed, 1);
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_ANGULAR_VELOCITY, &omega, 1, &needed));
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_TORQUE, &torque, 1, &needed));
    assert_true(omega < 0.0);
    assert_true(angle < 0.0);
    assert_true(isfinite(torque));
    /* Kinetic energy includes the rotation, with the moment of inertia m r^2 / 2. */
    double v[2];
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_VELOCITY, v, 2, &needed));
    const double mass = capi_mass(CAPI_SOFT_DENSITY, r);
    sedem_diagnostics d;
    sedem_diagnostics_init(&d);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &d));
    const double rot_ke = 0.5 * (0.5 * mass * r * r) * omega * omega;
    assert_true(rot_ke > 1e-3 * d.kinetic_energy); /* the rotation is a visible part */
    ASSERT_NEAR(d.kinetic_energy, 0.5 * mass * (v[0] * v[0] + v[1] * v[1]) + rot_ke, 1e-12, 0.0);
    sedem_destroy(sim);
}

int capi_run_discs(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_add_discs_success),
        cmocka_unit_test_setup_teardown(test_add_zero_discs, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_add_discs_bad_input, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_add_discs_batch_is_all_or_nothing, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_add_lighter_disc_under_explicit_dt_is_refused, capi_setup_full,
                                        capi_teardown),
        cmocka_unit_test(test_remove_discs_removes_the_right_ids),
        cmocka_unit_test_setup_teardown(test_remove_discs_bad_input, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_counts_null_pointers, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_disc_leaving_the_box_is_lost),
        cmocka_unit_test(test_fields_in_ascending_id_order_after_reordering),
        cmocka_unit_test(test_force_field_is_last_step_force),
        cmocka_unit_test_setup_teardown(test_get_field_buffers, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_get_ids_and_materials_buffers, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_queries_on_empty_simulator),
        cmocka_unit_test_setup_teardown(test_get_field_unknown_field, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_rotation_fields_need_rotation, capi_setup_default, capi_teardown),
        cmocka_unit_test(test_rotation_fields_follow_rotation),
    };
    return cmocka_run_group_tests_name("capi_discs", tests, NULL, NULL);
}
