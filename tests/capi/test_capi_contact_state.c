/* Diagnostics describe the current contacts at any time, also right after discs or segments were
 * added or removed (the neighbour lists are rebuilt on demand). */
#include "capi_test.h"

#include <math.h>

/* Two discs stacked on a floor and settled, plus a free disc far away. */
static sedem_sim *settled_stack(void) {
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING | SEDEM_EFFECT_NORMAL_DASHPOT, 0.0, -9.81);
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
    const double xy[] = {0.0, 0.01, 0.0, 0.03, 0.8, 0.9}, r[] = {0.01, 0.01, 0.01};
    const int32_t mats[] = {m, m, m};
    ASSERT_OK(sim, sedem_add_discs(sim, 3, xy, r, mats, NULL, NULL));
    ASSERT_OK(sim, sedem_advance(sim, 0.1));
    return sim;
}

static void expect_same_contacts(const sedem_sim *sim, const sedem_diagnostics *ref) {
    sedem_diagnostics d;
    sedem_diagnostics_init(&d);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &d));
    assert_int_equal(d.contact_count, ref->contact_count);
    assert_int_equal(d.boundary_contact_count, ref->boundary_contact_count);
    ASSERT_DBL_EQ(d.elastic_energy, ref->elastic_energy);
    ASSERT_DBL_EQ(d.max_overlap_ratio, ref->max_overlap_ratio);
}

/* BUG: sedem_get_diagnostics reports contact_count = boundary_contact_count = 0, elastic_energy = 0
 * and max_overlap_ratio = 0 after any set-up call that invalidates the neighbour lists
 * (sedem_remove_discs, sedem_add_discs, sedem_add_polyline), until the next step, although the
 * discs still overlap exactly as in the last step. sedem.h: "Diagnostics of the current state
 * (from the forces of the last step)"; contact_count = "disc-disc contacts (overlapping pairs)". */
static void test_diagnostics_contacts_survive_remove_discs(void **state) {
    (void)state;
    sedem_sim *sim = settled_stack();
    sedem_diagnostics ref;
    sedem_diagnostics_init(&ref);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &ref));
    assert_int_equal(ref.contact_count, 1);
    assert_int_equal(ref.boundary_contact_count, 1);
    const uint64_t far = 2; /* touches nothing */
    ASSERT_OK(sim, sedem_remove_discs(sim, 1, &far));
    expect_same_contacts(sim, &ref); /* actual: 0 contacts, 0 boundary contacts, elastic 0 */
    sedem_destroy(sim);
}

static void test_diagnostics_contacts_survive_add_discs(void **state) {
    (void)state;
    sedem_sim *sim = settled_stack();
    sedem_diagnostics ref;
    sedem_diagnostics_init(&ref);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &ref));
    const double xy[] = {0.5, 0.5}, r = 0.01;
    const int32_t m = 0;
    ASSERT_OK(sim, sedem_add_discs(sim, 1, xy, &r, &m, NULL, NULL)); /* far from the stack */
    expect_same_contacts(sim, &ref);
    sedem_destroy(sim);
}

static void test_diagnostics_contacts_survive_add_polyline(void **state) {
    (void)state;
    sedem_sim *sim = settled_stack();
    sedem_diagnostics ref;
    sedem_diagnostics_init(&ref);
    ASSERT_OK(sim, sedem_get_diagnostics(sim, &ref));
    int32_t b;
    ASSERT_OK(sim, sedem_add_body(sim, 0.1, &b));
    const double seg[] = {0.7, -0.7, 0.8, -0.7}; /* far from the stack */
    ASSERT_OK(sim, sedem_add_polyline(sim, b, seg, 2, 0, NULL));
    expect_same_contacts(sim, &ref);
    sedem_destroy(sim);
}

int capi_run_contact_state(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_diagnostics_contacts_survive_remove_discs),
        cmocka_unit_test(test_diagnostics_contacts_survive_add_discs),
        cmocka_unit_test(test_diagnostics_contacts_survive_add_polyline),
    };
    return cmocka_run_group_tests_name("capi_contact_state", tests, NULL, NULL);
}
