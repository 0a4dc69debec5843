/* Diagnostics: init, energies, contact counts, dissipation tracking and memory. */
#include "capi_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static sedem_diagnostics diagnostics(const sedem_sim *sim) {
    sedem_diagnostics d;
    sedem_diagnostics_init(&d);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &d));
    return d;
}

static void test_diagnostics_init(void **state) {
    (void)state;
    sedem_diagnostics d;
    memset(&d, 0xEF, sizeof d);
    sedem_diagnostics_init(&d);
    assert_int_equal(d.struct_size, sizeof(sedem_diagnostics));
}

static void test_diagnostics_energies_of_free_discs(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(0u, 0.3, -9.81);
    const int32_t m = capi_add_soft_material(sim);
    const double xy[] = {0.1, 0.5, -0.2, -0.3}, r[] = {0.01, 0.02}, v[] = {1.0, 2.0, 0.0, -1.0};
    const int32_t mat[] = {m, m};
    ASSERT_OK(sim, sedem_add_discs(sim, 2, xy, r, mat, v, NULL));
    const sedem_diagnostics d = diagnostics(sim);
    const double m0 = capi_mass(CAPI_SOFT_DENSITY, r[0]), m1 = capi_mass(CAPI_SOFT_DENSITY, r[1]);
    ASSERT_NEAR(d.kinetic_energy, 0.5 * m0 * 5.0 + 0.5 * m1 * 1.0, 1e-14, 0.0);
    ASSERT_NEAR(d.gravitational_energy, -(m0 * (0.3 * 0.1 - 9.81 * 0.5) + m1 * (0.3 * -0.2 - 9.81 * -0.3)), 1e-14,
                0.0);
    ASSERT_DBL_EQ(d.elastic_energy, 0.0);
    assert_int_equal(d.contact_count, 0);
    assert_int_equal(d.boundary_contact_count, 0);
    ASSERT_DBL_EQ(d.max_overlap_ratio, 0.0);
    assert_int_equal(d.neighbour_rebuilds, 1); /* diagnostics built the lists to see the contacts */
    assert_int_equal(d.dissipation_tracked, 0);
    assert_true(isnan(d.dissipated_energy));
    assert_true(d.memory_bytes > 0);
    /* Stepping builds the neighbour list. */
    ASSERT_OK(sim, sedem_step(sim, 1));
    const sedem_diagnostics d1 = diagnostics(sim);
    assert_true(d1.neighbour_rebuilds >= 1);
    sedem_destroy(sim);
}

/* Three discs stacked on a floor, settled by the dashpot and viscous damping (the stack is exactly
 * vertical, so nothing pushes it sideways). A fourth disc, far away, falls freely. */
static sedem_sim *stack(uint32_t extra_effects) {
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING | SEDEM_EFFECT_NORMAL_DASHPOT | extra_effects, 0.0,
                                 -9.81);
    sedem_material mat;
    sedem_material_init(&mat);
    mat.density = CAPI_SOFT_DENSITY;
    mat.normal_stiffness = CAPI_SOFT_KN;
    mat.shear_stiffness = CAPI_SOFT_KS;
    mat.normal_damping_ratio = 0.5;
    int32_t m, floor_id;
    ASSERT_OK(sim, sedem_add_material(sim, &mat, &m));
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &floor_id));
    const double floor_xy[] = {-0.5, 0.0, 0.5, 0.0};
    ASSERT_OK(sim, sedem_add_polyline(sim, floor_id, floor_xy, 2, 0, NULL));
    const double xy[] = {0.0, 0.01, 0.0, 0.03, 0.0, 0.05, 0.8, 0.9}, r[] = {0.01, 0.01, 0.01, 0.01};
    const int32_t mats[] = {m, m, m, m};
    ASSERT_OK(sim, sedem_add_discs(sim, 4, xy, r, mats, NULL, NULL));
    ASSERT_OK(sim, sedem_advance(sim, 0.1));
    return sim;
}

static void expect_resting_contacts(const sedem_sim *sim, const sedem_diagnostics *d) {
    const double mass = capi_mass(CAPI_SOFT_DENSITY, 0.01), weight = mass * 9.81;
    assert_int_equal(d->contact_count, 2);          /* disc 2 on disc 1, disc 1 on disc 0 */
    assert_int_equal(d->boundary_contact_count, 1); /* disc 0 on the floor */
    /* The floor carries three weights: overlap 3 m g / K_n, ratio to r = 0.01. */
    ASSERT_NEAR(d->max_overlap_ratio, 3.0 * weight / CAPI_SOFT_KN / 0.01, 1e-3, 0.0);
    /* Elastic energy of the three springs carrying 1, 2 and 3 weights: (1 + 4 + 9)/2 (m g)^2/K_n. */
    ASSERT_NEAR(d->elastic_energy, 7.0 * weight * weight / CAPI_SOFT_KN, 1e-3, 0.0);
    /* Kinetic energy is that of the velocities; the stack is at rest, the far disc falls. */
    double v[8];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_field(sim, SEDEM_FIELD_VELOCITY, v, 8, &needed));
    double ke = 0.0;
    for (int k = 0; k < 4; ++k) ke += 0.5 * mass * (v[2 * k] * v[2 * k] + v[2 * k + 1] * v[2 * k + 1]);
    ASSERT_NEAR(d->kinetic_energy, ke, 1e-12, 0.0);
    for (int k = 0; k < 6; ++k) assert_true(fabs(v[k]) < 1e-4);
    assert_true(v[7] < -0.5); /* falling for 0.1 s */
}

static void test_diagnostics_resting_stack_untracked(void **state) {
    (void)state;
    sedem_sim *sim = stack(0u);
    const sedem_diagnostics d = diagnostics(sim);
    expect_resting_contacts(sim, &d);
    assert_int_equal(d.dissipation_tracked, 0);
    assert_true(isnan(d.dissipated_energy));
    sedem_destroy(sim);
}

static void test_diagnostics_resting_stack_tracked(void **state) {
    (void)state;
    sedem_sim *sim = stack(SEDEM_EFFECT_ENERGY_TRACKING);
    const sedem_diagnostics d = diagnostics(sim);
    expect_resting_contacts(sim, &d);
    assert_int_equal(d.dissipation_tracked, 1);
    assert_true(isfinite(d.dissipated_energy));
    assert_true(d.dissipated_energy > 0.0); /* the dashpot and the viscous damping did work */
    /* "since creation": removing the falling disc (which dissipated by viscous damping) keeps its
     * share in the total; stepping on adds more. */
    const uint64_t falling = 3;
    ASSERT_OK(sim, sedem_remove_discs(sim, 1, &falling));
    sedem_diagnostics d1;
    sedem_diagnostics_init(&d1);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &d1));
    ASSERT_NEAR(d1.dissipated_energy, d.dissipated_energy, 1e-12, 0.0);
    sedem_destroy(sim);
}

static void test_diagnostics_memory_grows_with_effects(void **state) {
    (void)state;
    const uint32_t sets[] = {0u, SEDEM_EFFECT_ROTATION, SEDEM_EFFECT_ENERGY_TRACKING};
    size_t bytes[3], bytes_stepped[3];
    for (int k = 0; k < 3; ++k) {
        sedem_sim *sim = capi_create(sets[k], 0.0, 0.0);
        const int32_t m = capi_add_soft_material(sim);
        double xy[2 * 50], r[50];
        int32_t mats[50];
        for (int j = 0; j < 50; ++j) {
            xy[2 * j] = -0.5 + 0.021 * (j % 10);
            xy[2 * j + 1] = -0.5 + 0.021 * (j / 10);
            r[j] = 0.01;
            mats[j] = m;
        }
        ASSERT_OK(sim, sedem_add_discs(sim, 50, xy, r, mats, NULL, NULL));
        bytes[k] = diagnostics(sim).memory_bytes;
        ASSERT_OK(sim, sedem_step(sim, 2));
        bytes_stepped[k] = diagnostics(sim).memory_bytes;
        sedem_destroy(sim);
    }
    /* Rotation keeps angle, angular velocity, torque and inertia: 4 doubles per disc at least. */
    assert_true(bytes[1] >= bytes[0] + 4 * 50 * sizeof(double));
    assert_true(bytes_stepped[1] > bytes_stepped[0]);
    /* Energy tracking keeps one double per disc (and per pair). */
    assert_true(bytes[2] >= bytes[0] + 50 * sizeof(double));
    assert_true(bytes_stepped[2] > bytes_stepped[0]);
}

static void test_diagnostics_bad_input(void **state) {
    sedem_sim *sim = *state;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_diagnostics(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_diagnostics");
    const size_t sizes[] = {0, sizeof(sedem_diagnostics) - sizeof(size_t), offsetof(sedem_diagnostics, memory_bytes)};
    for (size_t k = 0; k < 3; ++k) {
        sedem_diagnostics d;
        sedem_diagnostics_init(&d);
        d.struct_size = sizes[k];
        d.kinetic_energy = CAPI_SENTINEL;
        d.contact_count = 4242u;
        ASSERT_FAIL_UNCHANGED(sim, sedem_get_diagnostics(sim, &d), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
        ASSERT_DBL_EQ(d.kinetic_energy, CAPI_SENTINEL); /* nothing written */
        assert_int_equal(d.contact_count, 4242u);
    }
}

int capi_run_diagnostics(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_diagnostics_init),
        cmocka_unit_test(test_diagnostics_energies_of_free_discs),
        cmocka_unit_test(test_diagnostics_resting_stack_untracked),
        cmocka_unit_test(test_diagnostics_resting_stack_tracked),
        cmocka_unit_test(test_diagnostics_memory_grows_with_effects),
        cmocka_unit_test_setup_teardown(test_diagnostics_bad_input, capi_setup_full, capi_teardown),
    };
    return cmocka_run_group_tests_name("capi_diagnostics", tests, NULL, NULL);
}
