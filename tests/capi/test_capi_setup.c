/* Materials, bodies, polylines, body motion, segments and body poses. */
#include "capi_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- materials ------------------------------------------------------------------------------------ */
static void test_material_init_defaults(void **state) {
    (void)state;
    sedem_material m;
    memset(&m, 0xCD, sizeof m);
    sedem_material_init(&m);
    assert_int_equal(m.struct_size, sizeof(sedem_material));
    ASSERT_DBL_EQ(m.density, 2200.0);
    ASSERT_DBL_EQ(m.normal_stiffness, 1e10);
    ASSERT_NEAR(m.shear_stiffness, 2.0 / 7.0 * 1e10, 1e-15, 0.0);
    ASSERT_DBL_EQ(m.friction, 0.5);
    ASSERT_DBL_EQ(m.normal_damping_ratio, 0.0);
    ASSERT_DBL_EQ(m.rolling_friction, 0.0);
    ASSERT_DBL_EQ(m.rolling_damping_ratio, 0.3);
}

static void test_add_material_ids_and_count(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_NORMAL_DASHPOT, 0.0, -9.81);
    int32_t count = -1;
    ASSERT_OK(sim, sedem_get_material_count(sim, &count));
    assert_int_equal(count, 0);
    sedem_material m;
    sedem_material_init(&m);
    for (int32_t k = 0; k < 3; ++k) {
        int32_t id = -1;
        m.density = 1000.0 + 100.0 * k;
        m.normal_damping_ratio = 0.3 * k; /* 0, 0.3, 0.6 all inside [0, 1) with the dashpot on */
        m.friction = 0.0;                 /* frictionless is allowed */
        ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
        assert_int_equal(id, k);
        ASSERT_OK(sim, sedem_get_material_count(sim, &count));
        assert_int_equal(count, k + 1);
    }
    sedem_destroy(sim);
}

static void expect_material_refused(sedem_sim *sim, sedem_material m, const char *what) {
    int32_t id = 4242;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_material(sim, &m, &id), SEDEM_ERR_INVALID_ARGUMENT, what);
}

static void test_add_material_bad_values(void **state) {
    sedem_sim *sim = *state; /* full effects: the dashpot is on */
    sedem_material base, m;
    sedem_material_init(&base);
    base.density = CAPI_SOFT_DENSITY;
    base.normal_stiffness = CAPI_SOFT_KN;
    base.shear_stiffness = CAPI_SOFT_KS;
    const double not_positive[] = {0.0, -1.0, NAN, INFINITY, -INFINITY};
    for (size_t k = 0; k < sizeof not_positive / sizeof not_positive[0]; ++k) {
        m = base; m.density = not_positive[k];
        expect_material_refused(sim, m, "density");
        m = base; m.normal_stiffness = not_positive[k];
        expect_material_refused(sim, m, "normal_stiffness");
    }
    const double bad_nonneg[] = {-1e-3, -1.0, NAN, INFINITY};
    for (size_t k = 0; k < sizeof bad_nonneg / sizeof bad_nonneg[0]; ++k) {
        m = base; m.shear_stiffness = bad_nonneg[k];
        expect_material_refused(sim, m, "shear_stiffness");
        m = base; m.friction = bad_nonneg[k];
        expect_material_refused(sim, m, "friction");
    }
    const double bad_zeta[] = {-0.01, 1.0, 1.5, NAN, INFINITY};
    for (size_t k = 0; k < sizeof bad_zeta / sizeof bad_zeta[0]; ++k) {
        m = base; m.normal_damping_ratio = bad_zeta[k];
        expect_material_refused(sim, m, "normal_damping_ratio");
    }
    m = base; m.struct_size = sizeof(sedem_material) - sizeof(double);
    expect_material_refused(sim, m, "struct_size");
    m = base; m.struct_size = 0;
    expect_material_refused(sim, m, "struct_size");
    /* The boundary values are accepted. */
    int32_t id = -1, count = 0;
    m = base; m.normal_damping_ratio = 0.999; m.friction = 0.0;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    ASSERT_OK(sim, sedem_get_material_count(sim, &count));
    assert_int_equal(id, 2);
    assert_int_equal(count, 3);
}

static void test_add_material_damping_needs_dashpot(void **state) {
    sedem_sim *sim = *state; /* default effects: no dashpot */
    sedem_material m;
    sedem_material_init(&m);
    m.density = CAPI_SOFT_DENSITY;
    m.normal_stiffness = CAPI_SOFT_KN;
    m.shear_stiffness = CAPI_SOFT_KS;
    m.normal_damping_ratio = 0.3;
    expect_material_refused(sim, m, "SEDEM_EFFECT_NORMAL_DASHPOT");
}

static void test_add_material_null_pointers(void **state) {
    sedem_sim *sim = *state;
    sedem_material m;
    sedem_material_init(&m);
    int32_t id = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_material(sim, NULL, &id), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_material");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_material(sim, &m, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_material");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_material_count(sim, NULL), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_material_count");
}

static void test_add_material_unstable_under_explicit_dt(void **state) {
    sedem_sim *sim = *state;
    double lim = 0.0;
    ASSERT_OK(sim, sedem_get_time_step_limit(sim, &lim));
    ASSERT_OK(sim, sedem_set_time_step(sim, 0.9 * lim));
    sedem_material m;
    sedem_material_init(&m);
    m.density = CAPI_SOFT_DENSITY;
    m.normal_stiffness = 100.0 * CAPI_SOFT_KN; /* 50x the scene's stiffness bound 2e6: limit / 7 */
    m.shear_stiffness = CAPI_SOFT_KS;
    int32_t id = -1;
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_material(sim, &m, &id), SEDEM_ERR_UNSTABLE_TIME_STEP, "unstable");
    /* A material within the limit is still accepted. */
    m.normal_stiffness = CAPI_SOFT_KN;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    assert_int_equal(id, 2);
}

/* ---- bodies --------------------------------------------------------------------------------------- */
static void test_add_body_ids_and_count(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    int32_t count = -1;
    ASSERT_OK(sim, sedem_get_body_count(sim, &count));
    assert_int_equal(count, 0);
    const double friction[] = {0.0, 0.5, 3.0};
    for (int32_t k = 0; k < 3; ++k) {
        int32_t id = -1;
        ASSERT_OK(sim, sedem_add_body(sim, friction[k], &id));
        assert_int_equal(id, k);
        ASSERT_OK(sim, sedem_get_body_count(sim, &count));
        assert_int_equal(count, k + 1);
        /* A new body starts at rest in its reference pose. */
        double angle = 9.0, off[2] = {9.0, 9.0};
        ASSERT_OK(sim, sedem_get_body_pose(sim, id, &angle, off));
        ASSERT_DBL_EQ(angle, 0.0);
        ASSERT_DBL_EQ(off[0], 0.0);
        ASSERT_DBL_EQ(off[1], 0.0);
    }
    sedem_destroy(sim);
}

static void test_add_body_bad_friction_and_null(void **state) {
    sedem_sim *sim = *state;
    const double bad[] = {-0.1, -INFINITY, INFINITY, NAN};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        int32_t id = 4242;
        ASSERT_FAIL_UNCHANGED(sim, sedem_add_body(sim, bad[k], &id), SEDEM_ERR_INVALID_ARGUMENT, "friction");
    }
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_body(sim, 0.5, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_body_count(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_body_count");
}

/* Rolling resistance: the effect needs rotation; the material's rolling fields are validated and
 * need the effect; a caller built against 0.1 (struct without the rolling fields) gets their
 * defaults, and a struct shorter than 0.1's is refused. */
static void test_rolling_resistance_material_and_effect(void **state) {
    (void)state;
    sedem_options o;
    sedem_options_init(&o);
    o.effects = SEDEM_EFFECT_ROLLING_RESISTANCE;
    sedem_sim *bad = (sedem_sim *)0x1;
    ASSERT_FAIL(NULL, sedem_create(&o, &bad), SEDEM_ERR_INVALID_ARGUMENT, "needs SEDEM_EFFECT_ROTATION");
    assert_null(bad);

    sedem_sim *off = capi_create(SEDEM_EFFECT_ROTATION, 0.0, -9.81);
    sedem_material m;
    sedem_material_init(&m);
    m.rolling_friction = 0.2;
    expect_material_refused(off, m, "SEDEM_EFFECT_ROLLING_RESISTANCE is off");
    sedem_destroy(off);

    sedem_sim *sim = capi_create(SEDEM_EFFECT_ROTATION | SEDEM_EFFECT_ROLLING_RESISTANCE, 0.0, -9.81);
    const double bad_mu[] = {-0.1, NAN, INFINITY};
    for (size_t k = 0; k < sizeof bad_mu / sizeof bad_mu[0]; ++k) {
        sedem_material_init(&m);
        m.rolling_friction = bad_mu[k];
        expect_material_refused(sim, m, "rolling_friction");
    }
    const double bad_eta[] = {-0.1, 1.0, NAN};
    for (size_t k = 0; k < sizeof bad_eta / sizeof bad_eta[0]; ++k) {
        sedem_material_init(&m);
        m.rolling_damping_ratio = bad_eta[k];
        expect_material_refused(sim, m, "rolling_damping_ratio");
    }
    sedem_material_init(&m);
    m.rolling_friction = 0.2;
    int32_t id = -1;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    assert_int_equal(id, 0);
    /* 0.1's struct: its size ends before rolling_friction; what follows is not read. */
    sedem_material old;
    memset(&old, 0xFF, sizeof old); /* NaN bit patterns where the new fields would be */
    sedem_material_init(&old);
    old.rolling_friction = NAN;
    old.rolling_damping_ratio = NAN;
    old.struct_size = offsetof(sedem_material, rolling_friction);
    ASSERT_OK(sim, sedem_add_material(sim, &old, &id));
    assert_int_equal(id, 1);
    old.struct_size = offsetof(sedem_material, normal_damping_ratio);
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_material(sim, &old, &id), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    sedem_destroy(sim);
}

static void test_body_rolling_friction(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_ROTATION | SEDEM_EFFECT_ROLLING_RESISTANCE, 0.0, -9.81);
    int32_t body = -1;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &body));
    ASSERT_OK(sim, sedem_set_body_rolling_friction(sim, body, 0.25));
    ASSERT_OK(sim, sedem_set_body_rolling_friction(sim, body, 0.0));
    const double bad[] = {-0.1, NAN, INFINITY};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k)
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_rolling_friction(sim, body, bad[k]), SEDEM_ERR_INVALID_ARGUMENT,
                              "rolling friction");
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_rolling_friction(sim, body + 1, 0.1), SEDEM_ERR_UNKNOWN_ID, "body");
    sedem_destroy(sim);

    sedem_sim *off = capi_create(SEDEM_EFFECT_ROTATION, 0.0, -9.81);
    ASSERT_OK(off, sedem_add_body(off, 0.5, &body));
    ASSERT_OK(off, sedem_set_body_rolling_friction(off, body, 0.0)); /* 0 is what it has */
    ASSERT_FAIL_UNCHANGED(off, sedem_set_body_rolling_friction(off, body, 0.1), SEDEM_ERR_INVALID_ARGUMENT,
                          "SEDEM_EFFECT_ROLLING_RESISTANCE is off");
    sedem_destroy(off);
}

/* ---- polylines and segments ------------------------------------------------------------------------ */
static void expect_segments(const sedem_sim *sim, const double *expect, size_t nseg) {
    size_t count = 99, needed = 99;
    ASSERT_OK(sim, sedem_get_segment_count(sim, &count));
    assert_int_equal(count, nseg);
    double *buf = malloc((4 * nseg + 1) * sizeof(double));
    ASSERT_OK(sim, sedem_get_segments(sim, buf, 4 * nseg, &needed));
    assert_int_equal(needed, 4 * nseg);
    for (size_t k = 0; k < 4 * nseg; ++k) ASSERT_DBL_EQ(buf[k], expect[k]);
    free(buf);
}

static void test_add_polyline_open_and_closed(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    size_t needed = 99;
    /* No segments yet: a NULL buffer of length 0 is a complete answer. */
    ASSERT_OK(sim, sedem_get_segments(sim, NULL, 0, &needed));
    assert_int_equal(needed, 0);

    int32_t b0 = -1, b1 = -1, first = -1;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b0));
    ASSERT_OK(sim, sedem_add_body(sim, 0.1, &b1));
    const double open[] = {0.0, 1.0, 0.0, 0.0, 2.0, 0.0};
    ASSERT_OK(sim, sedem_add_polyline(sim, b0, open, 3, 0, &first));
    assert_int_equal(first, 0);
    const double closed[] = {5.0, 5.0, 6.0, 5.0, 5.5, 6.0};
    ASSERT_OK(sim, sedem_add_polyline(sim, b1, closed, 3, 1, &first));
    assert_int_equal(first, 2);
    /* Two points make one segment; first_segment may be NULL. */
    const double two[] = {-3.0, -3.0, -2.0, -2.5};
    ASSERT_OK(sim, sedem_add_polyline(sim, b0, two, 2, 0, NULL));
    /* Any nonzero 'closed' closes the polyline. */
    const double square[] = {10.0, 10.0, 11.0, 10.0, 11.0, 11.0, 10.0, 11.0};
    ASSERT_OK(sim, sedem_add_polyline(sim, b1, square, 4, 7, &first));
    assert_int_equal(first, 6);

    const double expect[] = {
        0.0,  1.0,  0.0,  0.0,  /* open: p0-p1 */
        0.0,  0.0,  2.0,  0.0,  /*       p1-p2 */
        5.0,  5.0,  6.0,  5.0,  /* closed: p0-p1 */
        6.0,  5.0,  5.5,  6.0,  /*         p1-p2 */
        5.5,  6.0,  5.0,  5.0,  /*         p2-p0 */
        -3.0, -3.0, -2.0, -2.5, /* two points */
        10.0, 10.0, 11.0, 10.0, 11.0, 10.0, 11.0, 11.0, 11.0, 11.0, 10.0, 11.0, 10.0, 11.0, 10.0, 10.0,
    };
    expect_segments(sim, expect, 10);
    int32_t bodies = 0;
    ASSERT_OK(sim, sedem_get_body_count(sim, &bodies));
    assert_int_equal(bodies, 2);
    sedem_destroy(sim);
}

static void test_add_polyline_bad_input(void **state) {
    sedem_sim *sim = *state;
    int32_t first = 4242;
    const double ok[] = {0.0, 0.5, 0.1, 0.5, 0.2, 0.6};
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, -1, ok, 3, 0, &first), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 2, ok, 3, 0, &first), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, NULL, 3, 0, &first), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_add_polyline");
    /* Degenerate polylines. */
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, ok, 1, 0, &first), SEDEM_ERR_INVALID_ARGUMENT,
                          "at least 2 points");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, ok, 0, 0, &first), SEDEM_ERR_INVALID_ARGUMENT,
                          "at least 2 points");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, ok, 2, 1, &first), SEDEM_ERR_INVALID_ARGUMENT,
                          "closed");
    const double zero_len[] = {0.0, 0.5, 0.1, 0.5, 0.1, 0.5, 0.2, 0.6};
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, zero_len, 4, 0, &first), SEDEM_ERR_INVALID_ARGUMENT,
                          "zero length");
    const double two_same[] = {0.3, 0.3, 0.3, 0.3};
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, two_same, 2, 0, &first), SEDEM_ERR_INVALID_ARGUMENT,
                          "zero length");
    /* Closed with the last point repeating the first: the closing segment has zero length. */
    const double closed_repeat[] = {0.0, 0.5, 0.1, 0.5, 0.1, 0.6, 0.0, 0.5};
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 0, closed_repeat, 4, 1, &first), SEDEM_ERR_INVALID_ARGUMENT,
                          "zero length");
    const double bad_values[] = {NAN, INFINITY, -INFINITY};
    for (size_t k = 0; k < 3; ++k) {
        for (size_t c = 0; c < 6; ++c) {
            double xy[6];
            memcpy(xy, ok, sizeof xy);
            xy[c] = bad_values[k];
            ASSERT_FAIL_UNCHANGED(sim, sedem_add_polyline(sim, 1, xy, 3, 0, &first), SEDEM_ERR_INVALID_ARGUMENT,
                                  "not finite");
        }
    }
    assert_int_equal(first, 4242);
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_segment_count(sim, NULL), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_segment_count");
}

/* Fixed elements are zero-length segments with a capsule radius; polyline segments have radius 0. */
static void test_add_elements_and_radii(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    int32_t first = 4242, b0 = -1, b1 = -1;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b0));
    ASSERT_OK(sim, sedem_add_body(sim, 0.0, &b1));
    const double line[] = {0.0, 0.0, 1.0, 0.0};
    ASSERT_OK(sim, sedem_add_polyline(sim, 0, line, 2, 0, NULL));
    const double xy[] = {0.2, 0.3, 0.6, 0.3}, radii[] = {0.05, 0.1};
    ASSERT_OK(sim, sedem_add_elements(sim, 1, xy, radii, 2, &first));
    assert_int_equal(first, 1);
    const double expect[] = {0.0, 0.0, 1.0, 0.0, 0.2, 0.3, 0.2, 0.3, 0.6, 0.3, 0.6, 0.3};
    expect_segments(sim, expect, 3);
    double r[3] = {-1, -1, -1};
    size_t needed = 99;
    ASSERT_OK(sim, sedem_get_segment_radii(sim, r, 3, &needed));
    assert_int_equal(needed, 3);
    ASSERT_DBL_EQ(r[0], 0.0);
    ASSERT_DBL_EQ(r[1], 0.05);
    ASSERT_DBL_EQ(r[2], 0.1);
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_segment_radii(sim, r, 2, &needed), SEDEM_ERR_BUFFER_TOO_SMALL, "sedem_get_segment_radii");
    const double zero[] = {0.0}, nan_xy[] = {NAN, 0.0};
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_elements(sim, 0, xy, zero, 1, &first), SEDEM_ERR_INVALID_ARGUMENT, "radius");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_elements(sim, 0, nan_xy, radii, 1, &first), SEDEM_ERR_INVALID_ARGUMENT, "finite");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_elements(sim, 7, xy, radii, 1, &first), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_elements(sim, 0, xy, radii, 0, &first), SEDEM_ERR_INVALID_ARGUMENT, "n must be");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_elements(sim, 0, NULL, radii, 1, &first), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_elements");
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_elements(sim, 0, xy, NULL, 1, &first), SEDEM_ERR_NULL_ARGUMENT, "sedem_add_elements");
    expect_segments(sim, expect, 3);
    sedem_destroy(sim);
}

static void test_get_segments_buffers(void **state) {
    sedem_sim *sim = *state;
    const size_t need = 4 * CAPI_SCENE_SEGMENTS;
    double buf[4 * CAPI_SCENE_SEGMENTS + 4];
    size_t needed = 0;
    /* Size query. */
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_segments(sim, NULL, 0, &needed), SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    assert_int_equal(needed, need);
    /* Short buffer: nothing written, needed reported. */
    for (size_t k = 0; k < need + 4; ++k) buf[k] = CAPI_SENTINEL;
    needed = 0;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_segments(sim, buf, need - 1, &needed), SEDEM_ERR_BUFFER_TOO_SMALL,
                          "sedem_get_segments");
    assert_int_equal(needed, need);
    for (size_t k = 0; k < need + 4; ++k) ASSERT_DBL_EQ(buf[k], CAPI_SENTINEL);
    /* NULL buffer that claims to be long enough. */
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_segments(sim, NULL, need, &needed), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_segments");
    /* Exact and longer buffers: the scene's fixed open box, then the triangle, nothing past 'need'. */
    ASSERT_OK(sim, sedem_get_segments(sim, buf, need + 4, &needed));
    assert_int_equal(needed, need);
    const double box[] = {-0.5, 0.5, -0.5, 0.0, -0.5, 0.0, 0.5, 0.0, 0.5, 0.0, 0.5, 0.5};
    for (size_t k = 0; k < 12; ++k) ASSERT_DBL_EQ(buf[k], box[k]);
    for (size_t k = need; k < need + 4; ++k) ASSERT_DBL_EQ(buf[k], CAPI_SENTINEL);
}

/* ---- body motion and pose --------------------------------------------------------------------------- */
static void check_moving_bodies(sedem_sim *sim, double t0) {
    /* body 0: segment (0,0.2)-(0.3,0.2), translating at v; body 1: segment (-0.5,-0.5)-(-0.2,-0.5),
     * rotating at omega about (-0.5,-0.5); body 2: fixed. */
    const double v[2] = {0.02, -0.01}, omega = 0.5;
    double t = capi_time(sim) - t0;
    assert_true(t > 0.0);
    double seg[12];
    size_t needed = 0;
    ASSERT_OK(sim, sedem_get_segments(sim, seg, 12, &needed));
    ASSERT_NEAR(seg[0], 0.0 + v[0] * t, 1e-9, 1e-12);
    ASSERT_NEAR(seg[1], 0.2 + v[1] * t, 1e-9, 1e-12);
    ASSERT_NEAR(seg[2], 0.3 + v[0] * t, 1e-9, 1e-12);
    ASSERT_NEAR(seg[3], 0.2 + v[1] * t, 1e-9, 1e-12);
    ASSERT_NEAR(seg[4], -0.5, 1e-9, 1e-12);
    ASSERT_NEAR(seg[5], -0.5, 1e-9, 1e-12);
    ASSERT_NEAR(seg[6], -0.5 + 0.3 * cos(omega * t), 1e-9, 1e-12);
    ASSERT_NEAR(seg[7], -0.5 + 0.3 * sin(omega * t), 1e-9, 1e-12);
    const double fixed[] = {0.5, -0.8, 0.8, -0.8};
    for (int k = 0; k < 4; ++k) ASSERT_DBL_EQ(seg[8 + k], fixed[k]);

    double angle = 9.0, off[2] = {9.0, 9.0};
    ASSERT_OK(sim, sedem_get_body_pose(sim, 0, &angle, off));
    ASSERT_DBL_EQ(angle, 0.0);
    ASSERT_NEAR(off[0], v[0] * t, 1e-9, 1e-15);
    ASSERT_NEAR(off[1], v[1] * t, 1e-9, 1e-15);
    ASSERT_OK(sim, sedem_get_body_pose(sim, 1, &angle, off));
    ASSERT_NEAR(angle, omega * t, 1e-9, 0.0);
    /* offset: where the body point that started at the origin is now (rotated about the pivot). */
    const double a = omega * t;
    ASSERT_NEAR(off[0], -0.5 + 0.5 * cos(a) - 0.5 * sin(a), 1e-9, 1e-12);
    ASSERT_NEAR(off[1], -0.5 + 0.5 * sin(a) + 0.5 * cos(a), 1e-9, 1e-12);
    ASSERT_OK(sim, sedem_get_body_pose(sim, 2, &angle, off));
    ASSERT_DBL_EQ(angle, 0.0);
    ASSERT_DBL_EQ(off[0], 0.0);
    ASSERT_DBL_EQ(off[1], 0.0);
}

static sedem_sim *moving_scene(int with_disc) {
    sedem_sim *sim = capi_create(SEDEM_EFFECT_BODY_MOTION, 0.0, 0.0);
    int32_t b0, b1, b2;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b0));
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b1));
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b2));
    const double s0[] = {0.0, 0.2, 0.3, 0.2}, s1[] = {-0.5, -0.5, -0.2, -0.5}, s2[] = {0.5, -0.8, 0.8, -0.8};
    ASSERT_OK(sim, sedem_add_polyline(sim, b0, s0, 2, 0, NULL));
    ASSERT_OK(sim, sedem_add_polyline(sim, b1, s1, 2, 0, NULL));
    ASSERT_OK(sim, sedem_add_polyline(sim, b2, s2, 2, 0, NULL));
    if (with_disc) { /* far from every segment's path */
        const int32_t m = capi_add_soft_material(sim);
        const double xy[2] = {0.8, 0.8}, r = 0.01;
        ASSERT_OK(sim, sedem_add_discs(sim, 1, xy, &r, &m, NULL, NULL));
    }
    const double v[2] = {0.02, -0.01}, zero[2] = {0.0, 0.0}, pivot0[2] = {0.0, 0.2}, pivot1[2] = {-0.5, -0.5};
    ASSERT_OK(sim, sedem_set_body_motion(sim, b0, v, 0.0, pivot0));
    ASSERT_OK(sim, sedem_set_body_motion(sim, b1, zero, 0.5, pivot1));
    return sim;
}

static void test_body_motion_moves_segments(void **state) {
    (void)state;
    sedem_sim *sim = moving_scene(1);
    /* Setting a motion does not move anything by itself. */
    double angle = 9.0, off[2] = {9.0, 9.0};
    ASSERT_OK(sim, sedem_get_body_pose(sim, 0, &angle, off));
    ASSERT_DBL_EQ(angle, 0.0);
    ASSERT_DBL_EQ(off[0], 0.0);
    ASSERT_DBL_EQ(off[1], 0.0);
    ASSERT_OK(sim, sedem_advance(sim, 0.25));
    check_moving_bodies(sim, 0.0);
    ASSERT_OK(sim, sedem_step(sim, 37));
    check_moving_bodies(sim, 0.0);
    sedem_destroy(sim);
}

static void test_body_motion_without_discs(void **state) {
    (void)state;
    /* "nothing to integrate: time still passes, boundaries still move" with an explicit time step. */
    sedem_sim *sim = moving_scene(0);
    ASSERT_OK(sim, sedem_set_time_step(sim, 1e-3));
    ASSERT_OK(sim, sedem_advance(sim, 0.25));
    ASSERT_DBL_EQ(capi_time(sim), 0.25);
    check_moving_bodies(sim, 0.0);
    sedem_destroy(sim);
}

/* Rotate p about c by angle a. */
static void rotate_about(const double c[2], double a, const double p[2], double out[2]) {
    const double dx = p[0] - c[0], dy = p[1] - c[1];
    out[0] = c[0] + cos(a) * dx - sin(a) * dy;
    out[1] = c[1] + sin(a) * dx + cos(a) * dy;
}

static void test_set_body_motion_again_continues_from_current_pose(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_BODY_MOTION, 0.0, 0.0);
    int32_t b;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &b));
    const double seg0[] = {0.1, 0.1, 0.3, 0.2};
    ASSERT_OK(sim, sedem_add_polyline(sim, b, seg0, 2, 0, NULL));
    ASSERT_OK(sim, sedem_set_time_step(sim, 1e-3));
    /* First motion: translate and rotate about p. */
    const double v1[2] = {0.1, 0.05}, w1 = 0.7, p[2] = {0.0, 0.0}, t1 = 0.5;
    ASSERT_OK(sim, sedem_set_body_motion(sim, b, v1, w1, p));
    ASSERT_OK(sim, sedem_advance(sim, t1));
    double s1[4], angle = 0.0, off[2];
    size_t needed;
    ASSERT_OK(sim, sedem_get_segments(sim, s1, 4, &needed));
    const double p1[2] = {p[0] + v1[0] * t1, p[1] + v1[1] * t1};
    for (int e = 0; e < 2; ++e) {
        double q[2];
        const double shifted[2] = {seg0[2 * e] + v1[0] * t1, seg0[2 * e + 1] + v1[1] * t1};
        rotate_about(p1, w1 * t1, shifted, q);
        ASSERT_NEAR(s1[2 * e], q[0], 1e-9, 1e-12);
        ASSERT_NEAR(s1[2 * e + 1], q[1], 1e-9, 1e-12);
    }
    ASSERT_OK(sim, sedem_get_body_pose(sim, b, &angle, off));
    ASSERT_NEAR(angle, w1 * t1, 1e-9, 0.0);
    ASSERT_NEAR(off[0], v1[0] * t1, 1e-9, 0.0);
    ASSERT_NEAR(off[1], v1[1] * t1, 1e-9, 0.0);
    const double a1 = angle;

    /* New motion "from now on" about a new pivot: nothing jumps... */
    const double v2[2] = {-0.2, 0.0}, w2 = -0.3, q[2] = {0.3, -0.1}, t2 = 0.4;
    ASSERT_OK(sim, sedem_set_body_motion(sim, b, v2, w2, q));
    double s2[4];
    ASSERT_OK(sim, sedem_get_segments(sim, s2, 4, &needed));
    assert_memory_equal(s1, s2, sizeof s1);
    ASSERT_OK(sim, sedem_get_body_pose(sim, b, &angle, off));
    ASSERT_DBL_EQ(angle, a1);
    /* ...and the body then moves about the new pivot. */
    ASSERT_OK(sim, sedem_advance(sim, t2));
    ASSERT_OK(sim, sedem_get_segments(sim, s2, 4, &needed));
    const double q2[2] = {q[0] + v2[0] * t2, q[1] + v2[1] * t2};
    for (int e = 0; e < 2; ++e) {
        double r[2];
        const double shifted[2] = {s1[2 * e] + v2[0] * t2, s1[2 * e + 1] + v2[1] * t2};
        rotate_about(q2, w2 * t2, shifted, r);
        ASSERT_NEAR(s2[2 * e], r[0], 1e-9, 1e-12);
        ASSERT_NEAR(s2[2 * e + 1], r[1], 1e-9, 1e-12);
    }
    ASSERT_OK(sim, sedem_get_body_pose(sim, b, &angle, off));
    ASSERT_NEAR(angle, a1 + w2 * t2, 1e-9, 0.0);
    sedem_destroy(sim);
}

static void test_set_body_motion_bad_input(void **state) {
    sedem_sim *sim = *state; /* full effects */
    const double v[2] = {0.1, 0.0}, p[2] = {0.0, 0.0};
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, -1, v, 0.0, p), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 2, v, 0.0, p), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, NULL, 0.0, p), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_set_body_motion");
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, v, 0.0, NULL), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_set_body_motion");
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (size_t k = 0; k < 3; ++k) {
        const double bv0[2] = {bad[k], 0.0}, bv1[2] = {0.0, bad[k]}, bp0[2] = {bad[k], 0.0}, bp1[2] = {0.0, bad[k]};
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, bv0, 0.0, p), SEDEM_ERR_INVALID_ARGUMENT, "finite");
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, bv1, 0.0, p), SEDEM_ERR_INVALID_ARGUMENT, "finite");
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, v, bad[k], p), SEDEM_ERR_INVALID_ARGUMENT, "finite");
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, v, 0.0, bp0), SEDEM_ERR_INVALID_ARGUMENT, "finite");
        ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, v, 0.0, bp1), SEDEM_ERR_INVALID_ARGUMENT, "finite");
    }
    /* The failed calls set no motion: body 0 is still fixed after stepping. */
    double before[4 * CAPI_SCENE_SEGMENTS], after[4 * CAPI_SCENE_SEGMENTS];
    size_t needed;
    ASSERT_OK(sim, sedem_get_segments(sim, before, 4 * CAPI_SCENE_SEGMENTS, &needed));
    ASSERT_OK(sim, sedem_step(sim, 10));
    ASSERT_OK(sim, sedem_get_segments(sim, after, 4 * CAPI_SCENE_SEGMENTS, &needed));
    assert_memory_equal(before, after, 12 * sizeof(double));          /* body 0 (the box) stays */
    assert_memory_not_equal(before + 12, after + 12, 12 * sizeof(double)); /* body 1 still moves */
    double angle, off[2];
    ASSERT_OK(sim, sedem_get_body_pose(sim, 0, &angle, off));
    ASSERT_DBL_EQ(angle, 0.0);
    ASSERT_DBL_EQ(off[0], 0.0);
    ASSERT_DBL_EQ(off[1], 0.0);
}

static void test_set_body_motion_effect_off(void **state) {
    sedem_sim *sim = *state; /* default effects: no BODY_MOTION */
    const double v[2] = {0.1, 0.0}, p[2] = {0.0, 0.0};
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 0, v, 0.0, p), SEDEM_ERR_EFFECT_OFF,
                          "SEDEM_EFFECT_BODY_MOTION");
    ASSERT_FAIL_UNCHANGED(sim, sedem_set_body_motion(sim, 1, v, 1.0, p), SEDEM_ERR_EFFECT_OFF,
                          "SEDEM_EFFECT_BODY_MOTION");
}

static void test_get_body_pose_bad_input(void **state) {
    sedem_sim *sim = *state;
    double angle = 4242.0, off[2] = {4242.0, 4242.0};
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_body_pose(sim, -1, &angle, off), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_body_pose(sim, 2, &angle, off), SEDEM_ERR_UNKNOWN_ID, "body");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_body_pose(sim, 0, NULL, off), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_body_pose");
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_body_pose(sim, 0, &angle, NULL), SEDEM_ERR_NULL_ARGUMENT,
                          "sedem_get_body_pose");
    ASSERT_DBL_EQ(angle, 4242.0);
    ASSERT_DBL_EQ(off[0], 4242.0);
    /* Scene body 1 rotates at 0.1 rad/s about (0.7, 0.7) and translates at (0.01, 0) since t = 0:
     * the point that started at the origin is at pivot(t) + R(a) (origin - pivot(0)). */
    const double t = capi_time(sim), a = 0.1 * t;
    ASSERT_OK(sim, sedem_get_body_pose(sim, 1, &angle, off));
    ASSERT_NEAR(angle, a, 1e-9, 0.0);
    ASSERT_NEAR(off[0], 0.7 + 0.01 * t - 0.7 * cos(a) + 0.7 * sin(a), 1e-9, 1e-12);
    ASSERT_NEAR(off[1], 0.7 - 0.7 * sin(a) - 0.7 * cos(a), 1e-9, 1e-12);
}

int capi_run_setup(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_material_init_defaults),
        cmocka_unit_test(test_add_material_ids_and_count),
        cmocka_unit_test(test_rolling_resistance_material_and_effect),
        cmocka_unit_test(test_body_rolling_friction),
        cmocka_unit_test_setup_teardown(test_add_material_bad_values, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_add_material_damping_needs_dashpot, capi_setup_default, capi_teardown),
        cmocka_unit_test_setup_teardown(test_add_material_null_pointers, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_add_material_unstable_under_explicit_dt, capi_setup_full,
                                        capi_teardown),
        cmocka_unit_test(test_add_body_ids_and_count),
        cmocka_unit_test_setup_teardown(test_add_body_bad_friction_and_null, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_add_polyline_open_and_closed),
        cmocka_unit_test_setup_teardown(test_add_polyline_bad_input, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_get_segments_buffers, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_add_elements_and_radii),
        cmocka_unit_test(test_body_motion_moves_segments),
        cmocka_unit_test(test_body_motion_without_discs),
        cmocka_unit_test(test_set_body_motion_again_continues_from_current_pose),
        cmocka_unit_test_setup_teardown(test_set_body_motion_bad_input, capi_setup_full, capi_teardown),
        cmocka_unit_test_setup_teardown(test_set_body_motion_effect_off, capi_setup_default, capi_teardown),
        cmocka_unit_test_setup_teardown(test_get_body_pose_bad_input, capi_setup_full, capi_teardown),
    };
    return cmocka_run_group_tests_name("capi_setup", tests, NULL, NULL);
}
