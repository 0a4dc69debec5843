/* Bonds through the C API: the effect gates them, bad parameters and pairs are refused with
 * nothing made, bond_touching bonds contacts once, the getters follow the buffer conventions, and
 * a pair flying apart breaks its bond, which the break record reports. */
#include "capi_test.h"

#include <math.h>
#include <stdlib.h>

static sedem_sim *bonded_pair(uint32_t effects, double v, uint64_t ids[2]) {
    sedem_sim *sim = capi_create(effects, 0.0, 0.0);
    capi_add_soft_material(sim);
    const double xy[4] = {-0.1, 0.0, 0.1, 0.0}, r[2] = {0.1, 0.1}, vxy[4] = {-0.5 * v, 0.0, 0.5 * v, 0.0};
    const int32_t mat[2] = {0, 0};
    ASSERT_OK(sim, sedem_add_discs(sim, 2, xy, r, mat, vxy, ids));
    return sim;
}

static void test_bonds_need_the_effect_and_good_parameters(void **state) {
    (void)state;
    uint64_t ids[2];
    sedem_bond_params p;
    sedem_bond_params_init(&p);
    assert_int_equal(p.struct_size, sizeof p);
    assert_true(p.normal_stiffness == 0.0 && p.tensile_strength == 0.0);
    p.tensile_strength = p.shear_strength = 1.0;
    sedem_sim *off = bonded_pair(0, 0.0, ids);
    ASSERT_FAIL(off, sedem_add_bonds(off, 1, &ids[0], &ids[1], &p), SEDEM_ERR_EFFECT_OFF, "SEDEM_EFFECT_BONDS");
    sedem_destroy(off);

    sedem_sim *sim = bonded_pair(SEDEM_EFFECT_BONDS, 0.0, ids);
    uint64_t intact = 7, broken = 7, dropped = 7;
    sedem_bond_params bad = p;
    bad.tensile_strength = 0.0;
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[0], &ids[1], &bad), SEDEM_ERR_INVALID_ARGUMENT, "tensile_strength");
    bad = p;
    bad.shear_stiffness = NAN;
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[0], &ids[1], &bad), SEDEM_ERR_INVALID_ARGUMENT, "shear_stiffness");
    bad = p;
    bad.struct_size = sizeof(size_t);
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[0], &ids[1], &bad), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[0], &ids[1], NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_bonds");
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, NULL, &ids[1], &p), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_bonds");
    const uint64_t unknown = 99;
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[0], &unknown, &p), SEDEM_ERR_UNKNOWN_ID, "unknown disc id 99");
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[0], &ids[0], &p), SEDEM_ERR_INVALID_ARGUMENT, "itself");
    ASSERT_FAIL(sim, sedem_bond_touching(sim, 2, ids, 5, 0.0, &p, NULL), SEDEM_ERR_UNKNOWN_ID, "partner material");
    ASSERT_OK(sim, sedem_get_bond_counts(sim, &intact, &broken, &dropped));
    assert_true(intact == 0 && broken == 0 && dropped == 0);
    ASSERT_FAIL(sim, sedem_get_bond_counts(sim, &intact, NULL, &dropped), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_bond_counts");

    /* The two discs touch (r = R): bond_touching bonds them once. */
    uint64_t made = 7;
    ASSERT_OK(sim, sedem_bond_touching(sim, 1, &ids[1], -1, 0.0, &p, &made));
    assert_int_equal(made, 1);
    ASSERT_OK(sim, sedem_bond_touching(sim, 2, ids, -1, 0.0, &p, &made));
    assert_int_equal(made, 0);
    ASSERT_FAIL(sim, sedem_add_bonds(sim, 1, &ids[1], &ids[0], &p), SEDEM_ERR_INVALID_ARGUMENT, "already bonded");
    ASSERT_OK(sim, sedem_get_bond_counts(sim, &intact, &broken, &dropped));
    assert_int_equal(intact, 1);

    size_t needed = 0;
    uint64_t bid[2] = {7, 7};
    double tension = 7, shear = 7, created = 7;
    ASSERT_FAIL(sim, sedem_get_bonds(sim, bid, &tension, &shear, &created, 0, &needed), SEDEM_ERR_BUFFER_TOO_SMALL,
                "sedem_get_bonds");
    assert_int_equal(needed, 1);
    assert_true(bid[0] == 7 && tension == 7);  /* nothing written */
    ASSERT_FAIL(sim, sedem_get_bonds(sim, NULL, NULL, NULL, NULL, 0, NULL), SEDEM_ERR_BUFFER_TOO_SMALL, "bonds");
    ASSERT_OK(sim, sedem_get_bonds(sim, bid, &tension, NULL, &created, 1, &needed));
    assert_true(bid[0] == ids[0] && bid[1] == ids[1]);
    ASSERT_DBL_EQ(created, 0.0);
    ASSERT_DBL_EQ(tension, 0.0);  /* not evaluated yet */

    /* Removing a disc drops its bond (not a break). */
    ASSERT_OK(sim, sedem_remove_discs(sim, 1, &ids[1]));
    ASSERT_OK(sim, sedem_get_bond_counts(sim, &intact, &broken, &dropped));
    assert_true(intact == 0 && broken == 0 && dropped == 1);
    sedem_destroy(sim);
}

/* Two discs flying apart at v: peak tension sqrt(K m_red) v (docs/physics.md); a strength of 0.8
 * of it breaks, in tension, at its strength (within the first-order overshoot of a step). */
static void test_pair_breaks_and_is_recorded(void **state) {
    (void)state;
    const double v = 0.2, m = CAPI_SOFT_DENSITY * CAPI_PI * 0.01, m_red = 0.5 * m;
    const double peak = sqrt(CAPI_SOFT_KN * m_red) * v, T = 0.8 * peak;
    uint64_t ids[2];
    sedem_sim *sim = bonded_pair(SEDEM_EFFECT_BONDS, v, ids);
    sedem_bond_params p;
    sedem_bond_params_init(&p);
    p.tensile_strength = T;
    p.shear_strength = 1e30;
    ASSERT_OK(sim, sedem_add_bonds(sim, 1, &ids[0], &ids[1], &p));
    const double omega = sqrt(CAPI_SOFT_KN / m_red);
    ASSERT_OK(sim, sedem_set_time_step(sim, 1e-3 / omega));
    ASSERT_OK(sim, sedem_advance(sim, 1.0 / omega));  /* past asin(0.8) / omega */
    uint64_t intact, broken, dropped;
    ASSERT_OK(sim, sedem_get_bond_counts(sim, &intact, &broken, &dropped));
    assert_true(intact == 0 && broken == 1 && dropped == 0);
    uint64_t bid[2];
    double t, xy[2], force;
    int32_t mode;
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_bond_breaks(sim, 0, bid, &t, xy, &force, &mode, 1, &needed));
    assert_int_equal(needed, 1);
    assert_true(bid[0] == ids[0] && bid[1] == ids[1]);
    assert_int_equal(mode, SEDEM_BOND_BROKE_IN_TENSION);
    ASSERT_NEAR(force, T, 2e-3, 0.0);
    ASSERT_NEAR(t, asin(0.8) / omega, 2e-3, 0.0);
    ASSERT_NEAR(xy[0], 0.0, 0.0, 1e-12);
    /* Read from the first-th on: past the end there is nothing. */
    ASSERT_OK(sim, sedem_get_bond_breaks(sim, 1, NULL, NULL, NULL, NULL, NULL, 0, &needed));
    assert_int_equal(needed, 0);
    ASSERT_FAIL(sim, sedem_get_bond_breaks(sim, 0, bid, NULL, NULL, NULL, NULL, 0, &needed), SEDEM_ERR_BUFFER_TOO_SMALL,
                "breaks");
    sedem_destroy(sim);
}

int capi_run_bonds(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bonds_need_the_effect_and_good_parameters),
        cmocka_unit_test(test_pair_breaks_and_is_recorded),
    };
    return cmocka_run_group_tests_name("bonds", tests, NULL, NULL);
}
