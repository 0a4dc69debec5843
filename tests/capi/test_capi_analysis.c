/* Analysis: strain between two states (per disc and rasterised), surface profiles (of a simulator
 * and of caller arrays), front metrics, trajectory classes and failure depth. Success paths, and for each kind of
 * bad input the status, a message naming the function and the argument, and an output left
 * untouched; buffers too small report *needed. */
#include "capi_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NX 9
#define NZ 9
#define NL (NX * NZ)
#define NC SEDEM_STRAIN_COMPONENT_COUNT

/* A hexagonal lattice of NX x NZ points, spacing 1, ids 100 + k (ref); cur = F ref + t, stored in
 * reverse order. */
typedef struct lattice {
    uint64_t ref_ids[NL], cur_ids[NL];
    double ref_xy[2 * NL], cur_xy[2 * NL];
} lattice;

static void make_lattice(lattice *l, const double F[4], double tx, double tz) {
    for (int k = 0; k < NL; ++k) {
        const int i = k % NX, j = k / NX;
        l->ref_ids[k] = 100u + (uint64_t)k;
        l->ref_xy[2 * k] = i + 0.5 * (j % 2);
        l->ref_xy[2 * k + 1] = j * sqrt(3.0) / 2.0;
    }
    for (int k = 0; k < NL; ++k) {
        const int s = NL - 1 - k;
        const double x = l->ref_xy[2 * s], z = l->ref_xy[2 * s + 1];
        l->cur_ids[k] = l->ref_ids[s];
        l->cur_xy[2 * k] = F[0] * x + F[1] * z + tx;
        l->cur_xy[2 * k + 1] = F[2] * x + F[3] * z + tz;
    }
}

static sedem_strain_options strain_opts(double radius) {
    sedem_strain_options o;
    sedem_strain_options_init(&o);
    o.neighbour_radius_m = radius;
    return o;
}

static void fill(double *buf, size_t n) {
    for (size_t k = 0; k < n; ++k) buf[k] = CAPI_SENTINEL;
}
static void expect_untouched(const double *buf, size_t n) {
    for (size_t k = 0; k < n; ++k) ASSERT_DBL_EQ(buf[k], CAPI_SENTINEL);
}

/* ---- strain ----------------------------------------------------------------------------------- */
static void test_strain_options_init(void **state) {
    (void)state;
    sedem_strain_options o;
    memset(&o, 0xEF, sizeof o);
    sedem_strain_options_init(&o);
    assert_int_equal(o.struct_size, sizeof(sedem_strain_options));
    ASSERT_DBL_EQ(o.neighbour_radius_m, 0.0);
    assert_int_equal(o.min_neighbours, 3);
    sedem_strain_options_init(NULL); /* harmless */
    sedem_grid g;
    memset(&g, 0xEF, sizeof g);
    sedem_grid_init(&g);
    assert_int_equal(g.struct_size, sizeof(sedem_grid));
    ASSERT_DBL_EQ(g.x0, 0.0);
    ASSERT_DBL_EQ(g.dz, 1.0);
    assert_int_equal(g.nx, 0);
    assert_int_equal(g.nz, 0);
}

static void test_strain_simple_shear_and_new_disc(void **state) {
    (void)state;
    static lattice l;
    const double g = 0.5, F[4] = {1.0, g, 0.0, 1.0};
    make_lattice(&l, F, 2.0, -1.0);
    const sedem_strain_options o = strain_opts(1.5);
    static double out[NL * NC];
    size_t needed = 0;
    ASSERT_OK(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, out, NL * NC, &needed));
    assert_int_equal(needed, NL * NC);
    const double q = sqrt(1.0 + g * g / 4.0);
    int valid = 0;
    for (int k = 0; k < NL; ++k) {
        const double *r = &out[k * NC];
        if (isnan(r[SEDEM_STRAIN_MAX_SHEAR])) {
            assert_true(r[SEDEM_STRAIN_NEIGHBOURS] < 3.0);
            continue;
        }
        ++valid;
        ASSERT_NEAR(r[SEDEM_STRAIN_MAX_SHEAR], g * q, 0.0, 1e-12);
        ASSERT_NEAR(r[SEDEM_STRAIN_DILATION], 0.0, 0.0, 1e-12);
        ASSERT_NEAR(r[SEDEM_STRAIN_ROTATION], -atan(g / 2.0), 0.0, 1e-12);
        ASSERT_NEAR(r[SEDEM_STRAIN_EXTENSION], q + g / 2.0 - 1.0, 0.0, 1e-12);
        ASSERT_NEAR(r[SEDEM_STRAIN_SHORTENING], q - g / 2.0 - 1.0, 0.0, 1e-12);
    }
    assert_true(valid >= NL - 2);
    /* The disc in the middle (id 100 + 40, stored at row NL - 1 - 40) has 6 neighbours. */
    ASSERT_DBL_EQ(out[(NL - 1 - 40) * NC + SEDEM_STRAIN_NEIGHBOURS], 6.0);

    /* A new deposit (an id absent from ref): NaN strain, 0 neighbours. */
    static uint64_t ids2[NL + 1];
    static double xy2[2 * (NL + 1)];
    memcpy(ids2, l.cur_ids, sizeof l.cur_ids);
    memcpy(xy2, l.cur_xy, sizeof l.cur_xy);
    ids2[NL] = 99999u;
    xy2[2 * NL] = 4.0;
    xy2[2 * NL + 1] = 3.0;
    static double out2[(NL + 1) * NC];
    ASSERT_OK(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL + 1, ids2, xy2, &o, out2, (NL + 1) * NC, &needed));
    assert_int_equal(needed, (NL + 1) * NC);
    for (int c = 0; c < SEDEM_STRAIN_NEIGHBOURS; ++c) assert_true(isnan(out2[NL * NC + c]));
    ASSERT_DBL_EQ(out2[NL * NC + SEDEM_STRAIN_NEIGHBOURS], 0.0);
}

static void test_strain_buffer_too_small(void **state) {
    (void)state;
    static lattice l;
    const double I[4] = {1.0, 0.0, 0.0, 1.0};
    make_lattice(&l, I, 0.0, 0.0);
    const sedem_strain_options o = strain_opts(1.5);
    static double out[NL * NC + 4];
    size_t needed = 0;
    /* A count whose values overflow size_t is refused, not wrapped into a small "needed". */
    needed = 7;
    ASSERT_FAIL(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, SIZE_MAX / 6 + 1, l.cur_ids, l.cur_xy, &o, out, 1, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "too large");
    assert_int_equal(needed, 7);
    ASSERT_FAIL(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, NULL, 0, &needed),
                SEDEM_ERR_BUFFER_TOO_SMALL, "sedem_strain_between");
    assert_int_equal(needed, NL * NC);
    needed = 0;
    fill(out, NL * NC + 4);
    ASSERT_FAIL(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, out, NL * NC - 1, &needed),
                SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    assert_int_equal(needed, NL * NC);
    expect_untouched(out, NL * NC + 4);
    ASSERT_FAIL(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, NULL, NL * NC, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "sedem_strain_between");
    ASSERT_OK(NULL, sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, out, NL * NC + 4, NULL));
    ASSERT_DBL_EQ(out[NL * NC], CAPI_SENTINEL); /* nothing beyond what is needed */
}

/* Each bad input: the status, the function and the argument in the message, out untouched. */
#define STRAIN_FAIL(call, want, substr)                                    \
    do {                                                                   \
        fill(out, NL * NC);                                                \
        ASSERT_FAIL(NULL, (call), (want), "sedem_strain_between");         \
        ASSERT_FAIL(NULL, (call), (want), (substr));                       \
        expect_untouched(out, NL * NC);                                    \
    } while (0)

static void test_strain_bad_input(void **state) {
    (void)state;
    static lattice l, bad;
    const double I[4] = {1.0, 0.0, 0.0, 1.0};
    make_lattice(&l, I, 0.0, 0.0);
    sedem_strain_options o = strain_opts(1.5);
    static double out[NL * NC];
    size_t needed = 0;
    const size_t len = NL * NC;
    /* NULL pointers, named. */
    STRAIN_FAIL(sedem_strain_between(NL, NULL, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "ref_ids");
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, NULL, NL, l.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "ref_xy");
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, NULL, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "cur_ids");
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, NULL, &o, out, len, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "cur_xy");
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, NULL, out, len, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "options");
    /* Options. */
    sedem_strain_options q = o;
    q.struct_size = 8;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &q, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    sedem_strain_options_init(&q); /* radius left at 0 */
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &q, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "neighbour_radius_m");
    q = o;
    q.neighbour_radius_m = NAN;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &q, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "neighbour_radius_m");
    q = o;
    q.neighbour_radius_m = -2.0;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &q, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "neighbour_radius_m");
    q = o;
    q.min_neighbours = 1;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &q, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "min_neighbours");
    /* Empty states. */
    STRAIN_FAIL(sedem_strain_between(0, NULL, NULL, NL, l.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "n_ref");
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, 0, NULL, NULL, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "n_cur");
    /* Duplicate ids, non-finite coordinates, no disc in common. */
    bad = l;
    bad.ref_ids[5] = bad.ref_ids[60];
    STRAIN_FAIL(sedem_strain_between(NL, bad.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "ref_ids");
    bad = l;
    bad.cur_ids[0] = bad.cur_ids[NL - 1];
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, bad.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "cur_ids");
    bad = l;
    bad.ref_xy[33] = NAN;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, bad.ref_xy, NL, l.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "ref_xy");
    bad = l;
    bad.cur_xy[0] = INFINITY;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, bad.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "cur_xy");
    bad = l;
    for (int k = 0; k < NL; ++k) bad.cur_ids[k] += 1000u;
    STRAIN_FAIL(sedem_strain_between(NL, l.ref_ids, l.ref_xy, NL, bad.cur_ids, l.cur_xy, &o, out, len, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "the two states share no disc: different particle sets");
}

static void test_strain_grid(void **state) {
    (void)state;
    static lattice l;
    const double s = 1.2, F[4] = {s, 0.0, 0.0, 1.0 / s};
    make_lattice(&l, F, 0.0, 0.0);
    const sedem_strain_options o = strain_opts(1.5);
    sedem_grid g;
    sedem_grid_init(&g);
    g.x0 = -1.0;
    g.z0 = -1.0;
    g.dx = 2.0;
    g.dz = 2.5;
    g.nx = 8;
    g.nz = 4;
    double out[8 * 4 + 2];
    size_t needed = 0;
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, &g,
                                        NULL, 0, &needed),
                SEDEM_ERR_BUFFER_TOO_SMALL, "sedem_strain_grid");
    assert_int_equal(needed, 32);
    fill(out, 34);
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, &g,
                                        out, 31, &needed),
                SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    expect_untouched(out, 34);
    ASSERT_OK(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, &g,
                                      out, 34, &needed));
    assert_int_equal(needed, 32);
    ASSERT_DBL_EQ(out[32], CAPI_SENTINEL);
    int filled = 0;
    for (int c = 0; c < 32; ++c)
        if (!isnan(out[c])) {
            ASSERT_NEAR(out[c], 0.2, 0.0, 1e-12);
            ++filled;
        }
    /* The lattice spans x in [0, 8.5] x 1.2 = [0, 10.2] (columns 0 to 5) and z in [0, 6.93] / 1.2 =
     * [0, 5.77] (rows 0 to 2): 18 cells hold discs, the rest are NaN. */
    assert_int_equal(filled, 18);
    for (int k = 0; k < 4; ++k) assert_true(isnan(out[k * 8 + 7]));
    for (int i = 0; i < 8; ++i) assert_true(isnan(out[3 * 8 + i]));

    /* Bad input. */
    sedem_grid h = g;
    h.dx = 0.0;
    fill(out, 34);
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, &h,
                                        out, 34, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "dx");
    h = g;
    h.nz = 0;
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, &h,
                                        out, 34, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "nz");
    h = g;
    h.struct_size = 0;
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, &h,
                                        out, 34, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, SEDEM_STRAIN_EXTENSION, NULL,
                                        out, 34, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "grid");
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o,
                                        SEDEM_STRAIN_COMPONENT_COUNT, &g, out, 34, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "component");
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, &o, (sedem_strain_component)-1,
                                        &g, out, 34, &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "component");
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, 0, NULL, NULL, &o, SEDEM_STRAIN_EXTENSION, &g, out, 34,
                                        &needed),
                SEDEM_ERR_INVALID_ARGUMENT, "n_cur");
    ASSERT_FAIL(NULL, sedem_strain_grid(NL, l.ref_ids, l.ref_xy, NL, l.cur_ids, l.cur_xy, NULL, SEDEM_STRAIN_EXTENSION, &g,
                                        out, 34, &needed),
                SEDEM_ERR_NULL_ARGUMENT, "options");
    expect_untouched(out, 34);
}

/* ---- surface profile ------------------------------------------------------------------------------ */
static void test_surface_profile_of_known_arrangement(void **state) {
    (void)state;
    /* A floor z = 0 on [0, 10]; discs r = 1 resting on it at x = 1 and 3; a wall at x = 10. */
    const double segs[] = {0.0, 0.0, 10.0, 0.0, 10.0, 0.0, 10.0, 4.0};
    const double xz[] = {1.0, 1.0, 3.0, 1.0};
    const double r[] = {1.0, 1.0};
    const double x[] = {-1.0, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 10.5};
    double z[8];
    fill(z, 8);
    ASSERT_OK(NULL, sedem_surface_profile_of(2, xz, r, 2, segs, 8, x, z));
    assert_true(isnan(z[0]));
    ASSERT_NEAR(z[1], 1.0 + sqrt(0.75), 1e-15, 0.0);
    ASSERT_DBL_EQ(z[2], 2.0);
    ASSERT_DBL_EQ(z[3], 1.0);
    ASSERT_DBL_EQ(z[4], 2.0);
    ASSERT_DBL_EQ(z[5], 0.0);
    ASSERT_DBL_EQ(z[6], 4.0); /* the wall's top at exactly its x */
    assert_true(isnan(z[7]));
    /* Empty sets with NULL pointers are fine. */
    ASSERT_OK(NULL, sedem_surface_profile_of(0, NULL, NULL, 2, segs, 8, x, z));
    ASSERT_DBL_EQ(z[2], 0.0);
    ASSERT_OK(NULL, sedem_surface_profile_of(2, xz, r, 0, NULL, 8, x, z));
    assert_true(isnan(z[5]));
    ASSERT_OK(NULL, sedem_surface_profile_of(2, xz, r, 2, segs, 0, NULL, NULL));
}

static void test_surface_profile_of_bad_input(void **state) {
    (void)state;
    const double segs[] = {0.0, 0.0, 10.0, 0.0};
    const double xz[] = {1.0, 1.0, 3.0, 1.0};
    const double r[] = {1.0, 1.0}, r_bad[] = {1.0, -1.0};
    const double x[] = {0.5, 1.0}, x_bad[] = {0.5, NAN};
    const double xz_bad[] = {1.0, NAN, 3.0, 1.0}, segs_bad[] = {0.0, 0.0, INFINITY, 0.0};
    double z[2];
    fill(z, 2);
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, NULL, r, 1, segs, 2, x, z), SEDEM_ERR_NULL_ARGUMENT, "disc_xz");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, NULL, 1, segs, 2, x, z), SEDEM_ERR_NULL_ARGUMENT, "radii");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, r, 1, NULL, 2, x, z), SEDEM_ERR_NULL_ARGUMENT, "segments");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, r, 1, segs, 2, NULL, z), SEDEM_ERR_NULL_ARGUMENT, "x");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, r, 1, segs, 2, x, NULL), SEDEM_ERR_NULL_ARGUMENT, "z");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, r_bad, 1, segs, 2, x, z), SEDEM_ERR_INVALID_ARGUMENT, "radii");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz_bad, r, 1, segs, 2, x, z), SEDEM_ERR_INVALID_ARGUMENT, "disc_xz");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, r, 1, segs_bad, 2, x, z), SEDEM_ERR_INVALID_ARGUMENT, "segments");
    ASSERT_FAIL(NULL, sedem_surface_profile_of(2, xz, r, 1, segs, 2, x_bad, z), SEDEM_ERR_INVALID_ARGUMENT,
                "sedem_surface_profile_of: x");
    expect_untouched(z, 2);
}

static void test_surface_profile_of_simulator(void **state) {
    sedem_sim *sim = *state; /* the standard scene: 5 discs, 6 segments */
    enum { NS = 41 };
    double x[NS], z[NS], z_of[NS];
    for (int k = 0; k < NS; ++k) x[k] = -1.0 + 0.05 * k;
    ASSERT_OK(sim, sedem_surface_profile(sim, NS, x, z));
    /* The same from the arrays the API reports. */
    size_t n = 0, needed = 0;
    double *pos = capi_field(sim, SEDEM_FIELD_POSITION, &n);
    double *rad = capi_field(sim, SEDEM_FIELD_RADIUS, NULL);
    double segs[4 * CAPI_SCENE_SEGMENTS];
    ASSERT_OK(sim, sedem_get_segments(sim, segs, 4 * CAPI_SCENE_SEGMENTS, &needed));
    ASSERT_OK(NULL, sedem_surface_profile_of(n / 2, pos, rad, CAPI_SCENE_SEGMENTS, segs, NS, x, z_of));
    int covered = 0;
    for (int k = 0; k < NS; ++k) {
        if (isnan(z[k])) {
            assert_true(isnan(z_of[k]));
            continue;
        }
        ASSERT_DBL_EQ(z[k], z_of[k]);
        ++covered;
    }
    assert_true(covered > 20); /* the box spans x in [-0.5, 0.5], the triangle [0.6, 0.8] */
    assert_true(isnan(z[0]));  /* x = -1: nothing there */
    free(pos);
    free(rad);
    /* Bad input: NULL handle, NULL buffers; the simulator is unchanged. */
    ASSERT_NULL_HANDLE(sedem_surface_profile(NULL, NS, x, z), "sedem_surface_profile");
    ASSERT_FAIL_UNCHANGED(sim, sedem_surface_profile(sim, NS, NULL, z), SEDEM_ERR_NULL_ARGUMENT, "x");
    ASSERT_FAIL_UNCHANGED(sim, sedem_surface_profile(sim, NS, x, NULL), SEDEM_ERR_NULL_ARGUMENT, "z");
    x[3] = NAN;
    fill(z, NS);
    ASSERT_FAIL_UNCHANGED(sim, sedem_surface_profile(sim, NS, x, z), SEDEM_ERR_INVALID_ARGUMENT,
                          "sedem_surface_profile: x: sample 3");
    expect_untouched(z, NS);
}

/* ---- front metrics ------------------------------------------------------------------------------- */
enum { NW = 1001 };
static double wedge_x[NW], wedge_z[NW];
static const double kDip = 32.0;

static void make_wedge(void) {
    const double t = tan(kDip * CAPI_PI / 180.0);
    for (int k = 0; k < NW; ++k) {
        const double x = 2.0 * k;
        wedge_x[k] = x;
        wedge_z[k] = x <= 1000.0 ? 0.0 : fmax(-200.0, -(x - 1000.0) * t);
    }
}

static void test_front_options_init(void **state) {
    (void)state;
    sedem_front_options o;
    memset(&o, 0xEF, sizeof o);
    sedem_front_options_init(&o);
    assert_int_equal(o.struct_size, sizeof(sedem_front_options));
    ASSERT_DBL_EQ(o.sea_level_m, 0.0);
    assert_int_equal(o.direction, 1);
    ASSERT_DBL_EQ(o.window_m, 0.0);
    ASSERT_DBL_EQ(o.brink_slope_deg, 10.0);
    ASSERT_DBL_EQ(o.toe_slope_deg, 5.0);
    ASSERT_DBL_EQ(o.foreset_low_fraction, 0.2);
    ASSERT_DBL_EQ(o.foreset_high_fraction, 0.8);
    sedem_front f;
    memset(&f, 0xEF, sizeof f);
    sedem_front_init(&f);
    assert_int_equal(f.struct_size, sizeof(sedem_front));
    assert_int_equal(f.flags, 0);
}

static void test_front_of_wedge(void **state) {
    (void)state;
    make_wedge();
    sedem_front_options o;
    sedem_front_options_init(&o);
    o.window_m = 6.0;
    sedem_front f;
    sedem_front_init(&f);
    ASSERT_OK(NULL, sedem_measure_front(NW, wedge_x, wedge_z, &o, &f));
    const uint32_t all = SEDEM_FRONT_SHORELINE | SEDEM_FRONT_BRINK | SEDEM_FRONT_TOE | SEDEM_FRONT_FORESET;
    assert_int_equal(f.flags, all);
    ASSERT_DBL_EQ(f.shoreline_x_m, 1000.0);
    ASSERT_NEAR(f.brink_x_m, 1000.0, 0.0, 2.0);
    ASSERT_DBL_EQ(f.brink_z_m, 0.0);
    ASSERT_DBL_EQ(f.toe_z_m, -200.0);
    ASSERT_DBL_EQ(f.front_height_m, 200.0);
    ASSERT_NEAR(f.foreset_dip_deg, kDip, 0.0, 1e-9);
    assert_true(f.foreset_fit_rms_m < 1e-9);
    assert_true(f.foreset_samples > 90);
    ASSERT_DBL_EQ(f.window_used_m, 6.0);
    /* Defaults (options NULL): automatic window of 4 m, same front. */
    sedem_front g;
    sedem_front_init(&g);
    ASSERT_OK(NULL, sedem_measure_front(NW, wedge_x, wedge_z, NULL, &g));
    assert_int_equal(g.flags, all);
    ASSERT_DBL_EQ(g.window_used_m, 4.0);
    ASSERT_NEAR(g.foreset_dip_deg, kDip, 0.0, 1e-9);
    /* A sea level below the whole profile: no shoreline, not an error. */
    o.sea_level_m = -500.0;
    ASSERT_OK(NULL, sedem_measure_front(NW, wedge_x, wedge_z, &o, &f));
    assert_int_equal(f.flags & SEDEM_FRONT_SHORELINE, 0);
    assert_true(isnan(f.shoreline_x_m));
    assert_true(f.flags & SEDEM_FRONT_BRINK);
}

#define FRONT_FAIL(call, want, substr)                                  \
    do {                                                                \
        f.brink_x_m = CAPI_SENTINEL;                                    \
        f.flags = 4242u;                                                \
        ASSERT_FAIL(NULL, (call), (want), "sedem_measure_front");       \
        ASSERT_FAIL(NULL, (call), (want), (substr));                    \
        ASSERT_DBL_EQ(f.brink_x_m, CAPI_SENTINEL);                      \
        assert_int_equal(f.flags, 4242u);                               \
    } while (0)

static void test_front_bad_input(void **state) {
    (void)state;
    make_wedge();
    sedem_front_options o, q;
    sedem_front_options_init(&o);
    sedem_front f;
    sedem_front_init(&f);
    FRONT_FAIL(sedem_measure_front(NW, NULL, wedge_z, &o, &f), SEDEM_ERR_NULL_ARGUMENT, "x");
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, NULL, &o, &f), SEDEM_ERR_NULL_ARGUMENT, "z");
    ASSERT_FAIL(NULL, sedem_measure_front(NW, wedge_x, wedge_z, &o, NULL), SEDEM_ERR_NULL_ARGUMENT, "front");
    FRONT_FAIL(sedem_measure_front(1, wedge_x, wedge_z, &o, &f), SEDEM_ERR_INVALID_ARGUMENT, "n:");
    FRONT_FAIL(sedem_measure_front(0, NULL, NULL, &o, &f), SEDEM_ERR_INVALID_ARGUMENT, "n:");
    q = o; q.struct_size = 4;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    q = o; q.direction = 0;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "direction");
    q = o; q.sea_level_m = INFINITY;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "sea_level_m");
    q = o; q.window_m = -3.0;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "window_m");
    q = o; q.brink_slope_deg = 0.0;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "brink_slope_deg");
    q = o; q.toe_slope_deg = 20.0;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "toe_slope_deg");
    q = o; q.foreset_low_fraction = 0.8; q.foreset_high_fraction = 0.2;
    FRONT_FAIL(sedem_measure_front(NW, wedge_x, wedge_z, &q, &f), SEDEM_ERR_INVALID_ARGUMENT, "foreset_low_fraction");
    double x_bad[4] = {0.0, 1.0, 1.0, 2.0}, z4[4] = {0.0, 0.0, -1.0, -2.0};
    FRONT_FAIL(sedem_measure_front(4, x_bad, z4, &o, &f), SEDEM_ERR_INVALID_ARGUMENT, "strictly ascending");
    double x4[4] = {0.0, 1.0, 2.0, 3.0};
    z4[2] = INFINITY;
    FRONT_FAIL(sedem_measure_front(4, x4, z4, &o, &f), SEDEM_ERR_INVALID_ARGUMENT, "z: sample 2");
    sedem_front small;
    sedem_front_init(&small);
    small.struct_size = sizeof(sedem_front) - sizeof(double);
    small.flags = 4242u;
    ASSERT_FAIL(NULL, sedem_measure_front(NW, wedge_x, wedge_z, &o, &small), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    assert_int_equal(small.flags, 4242u);
}

/* ---- trajectories -------------------------------------------------------------------------------- */
static void test_classify_trajectory(void **state) {
    (void)state;
    /* prograding, aggrading, retrograding, stationary, falling, prograding (falling) */
    const double xz[] = {0, 0, 100, 10, 105, 60, 50, 70, 50.5, 70.5, 50.5, 60, 150, 40};
    int32_t c[8];
    for (int k = 0; k < 8; ++k) c[k] = 4242;
    size_t needed = 0;
    ASSERT_FAIL(NULL, sedem_classify_trajectory(7, xz, 1, 1.0, NULL, 0, &needed), SEDEM_ERR_BUFFER_TOO_SMALL,
                "sedem_classify_trajectory");
    assert_int_equal(needed, 6);
    ASSERT_FAIL(NULL, sedem_classify_trajectory(7, xz, 1, 1.0, c, 5, &needed), SEDEM_ERR_BUFFER_TOO_SMALL, "needed");
    for (int k = 0; k < 8; ++k) assert_int_equal(c[k], 4242);
    ASSERT_OK(NULL, sedem_classify_trajectory(7, xz, 1, 1.0, c, 8, &needed));
    assert_int_equal(needed, 6);
    assert_int_equal(c[0], SEDEM_TRAJECTORY_PROGRADATION);
    assert_int_equal(c[1], SEDEM_TRAJECTORY_AGGRADATION);
    assert_int_equal(c[2], SEDEM_TRAJECTORY_RETROGRADATION);
    assert_int_equal(c[3], SEDEM_TRAJECTORY_STATIONARY);
    assert_int_equal(c[4], SEDEM_TRAJECTORY_FALL);
    assert_int_equal(c[5], SEDEM_TRAJECTORY_PROGRADATION);
    assert_int_equal(c[6], 4242);
    /* Read as prograding towards -x, the seaward moves become landward. */
    ASSERT_OK(NULL, sedem_classify_trajectory(7, xz, -1, 1.0, c, 8, &needed));
    assert_int_equal(c[0], SEDEM_TRAJECTORY_RETROGRADATION);
    assert_int_equal(c[2], SEDEM_TRAJECTORY_PROGRADATION);
    /* Fewer than two points: no interval. */
    ASSERT_OK(NULL, sedem_classify_trajectory(1, xz, 1, 1.0, NULL, 0, &needed));
    assert_int_equal(needed, 0);
    ASSERT_OK(NULL, sedem_classify_trajectory(0, NULL, 1, 1.0, NULL, 0, &needed));
    assert_int_equal(needed, 0);
}

static void test_classify_trajectory_bad_input(void **state) {
    (void)state;
    const double xz[] = {0, 0, 100, 10, 105, NAN};
    int32_t c[3] = {4242, 4242, 4242};
    size_t needed = 0;
    ASSERT_FAIL(NULL, sedem_classify_trajectory(3, NULL, 1, 1.0, c, 3, &needed), SEDEM_ERR_NULL_ARGUMENT, "brink_xz");
    ASSERT_FAIL(NULL, sedem_classify_trajectory(3, xz, 1, 1.0, c, 3, &needed), SEDEM_ERR_INVALID_ARGUMENT,
                "brink_xz: point 2");
    ASSERT_FAIL(NULL, sedem_classify_trajectory(2, xz, 0, 1.0, c, 3, &needed), SEDEM_ERR_INVALID_ARGUMENT, "direction");
    ASSERT_FAIL(NULL, sedem_classify_trajectory(2, xz, 1, -0.5, c, 3, &needed), SEDEM_ERR_INVALID_ARGUMENT, "tol_m");
    ASSERT_FAIL(NULL, sedem_classify_trajectory(2, xz, 1, NAN, c, 3, &needed), SEDEM_ERR_INVALID_ARGUMENT,
                "sedem_classify_trajectory: tol_m");
    ASSERT_FAIL(NULL, sedem_classify_trajectory(2, xz, 1, 1.0, NULL, 3, &needed), SEDEM_ERR_NULL_ARGUMENT,
                "sedem_classify_trajectory");
    for (int k = 0; k < 3; ++k) assert_int_equal(c[k], 4242);
}

/* ---- failure depth ---------------------------------------------------------------------------- */
/* Discs of radius 1 on a square lattice of spacing 2 under the profile z = 0 (x <= 20), a 45 degree
 * front down to z = -20 (x = 40), flat beyond; a column of localised discs at x = 25 from the
 * surface down to z = -19: 14 m below the profile there (-5), 0.7 of the 20 m front. */
#define FD_MAX 2000
typedef struct failure_scene {
    size_t n;
    double xz[2 * FD_MAX], r[FD_MAX], strain[FD_MAX];
    double px[121], pz[121];
    sedem_front front;
} failure_scene;

static double fd_surface(double x) { return x <= 20 ? 0.0 : (x >= 40 ? -20.0 : -(x - 20)); }

static void make_failure_scene(failure_scene *f) {
    f->n = 0;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 20; ++j) {
            const double x = 1 + 2 * i, z = -39 + 2 * j;
            if (z + 1 > fd_surface(x)) continue;
            f->xz[2 * f->n] = x;
            f->xz[2 * f->n + 1] = z;
            f->r[f->n] = 1.0;
            f->strain[f->n] = (x == 25 && z >= -19) ? 0.5 : 0.001;
            ++f->n;
        }
    for (int k = 0; k <= 120; ++k) {
        f->px[k] = 0.5 * k;
        f->pz[k] = fd_surface(f->px[k]);
    }
    sedem_front_init(&f->front);
    f->front.flags = SEDEM_FRONT_BRINK | SEDEM_FRONT_TOE;
    f->front.brink_x_m = 20;
    f->front.toe_x_m = 40;
    f->front.front_height_m = 20;
}

static void test_failure_depth_of_column(void **state) {
    (void)state;
    static failure_scene f;
    make_failure_scene(&f);
    sedem_failure_options o;
    memset(&o, 0xEF, sizeof o);
    sedem_failure_options_init(&o);
    assert_int_equal(o.struct_size, sizeof(sedem_failure_options));
    assert_int_equal(o.direction, 1);
    ASSERT_DBL_EQ(o.band_strain, 0.01);
    ASSERT_DBL_EQ(o.link_factor, 1.5);
    ASSERT_DBL_EQ(o.min_band_extent_m, 0.0);
    ASSERT_DBL_EQ(o.landward_margin_fraction, 0.5);
    sedem_failure r;
    sedem_failure_init(&r);
    ASSERT_OK(NULL, sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, NULL, &r));
    assert_int_equal(r.flags, SEDEM_FAILURE_FRONT | SEDEM_FAILURE_BAND);
    ASSERT_DBL_EQ(r.depth_m, 14.0);
    ASSERT_DBL_EQ(r.depth_fraction, 0.7);
    ASSERT_DBL_EQ(r.deepest_x_m, 25.0);
    ASSERT_DBL_EQ(r.deepest_z_m, -19.0);
    assert_int_equal(r.band_discs, 7); /* z = -19, -17, ..., -7 */
    assert_int_equal(r.bands, 1);
    assert_int_equal(r.localised_discs, 7);
    ASSERT_DBL_EQ(r.min_band_extent_used_m, 10.0);
    /* A threshold above the column's strain: nothing localised, no band, NaN depth. */
    o.band_strain = 0.6;
    ASSERT_OK(NULL, sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r));
    assert_int_equal(r.flags, SEDEM_FAILURE_FRONT);
    assert_true(isnan(r.depth_m));
    /* No brink: no zone. */
    f.front.flags = SEDEM_FRONT_TOE;
    ASSERT_OK(NULL, sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, NULL, &r));
    assert_int_equal(r.flags, 0);
}

static void test_failure_depth_bad_input(void **state) {
    (void)state;
    static failure_scene f;
    make_failure_scene(&f);
    sedem_failure_options o;
    sedem_failure_options_init(&o);
    sedem_failure r;
    sedem_failure_init(&r);
    r.depth_m = CAPI_SENTINEL;
#define FAILURE_FAIL(call, want, substr)                                 \
    do {                                                                 \
        ASSERT_FAIL(NULL, (call), (want), "sedem_measure_failure_depth"); \
        ASSERT_FAIL(NULL, (call), (want), (substr));                     \
        ASSERT_DBL_EQ(r.depth_m, CAPI_SENTINEL);                         \
    } while (0)
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, NULL, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_NULL_ARGUMENT, "disc_xz");
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, NULL, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_NULL_ARGUMENT, "radii");
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, NULL, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_NULL_ARGUMENT, "shear_strain");
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, NULL, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_NULL_ARGUMENT, "profile_x");
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, NULL, &o, &r),
                 SEDEM_ERR_NULL_ARGUMENT, "front");
    ASSERT_FAIL(NULL, sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, NULL),
                SEDEM_ERR_NULL_ARGUMENT, "failure");
    o.direction = 0;
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_INVALID_ARGUMENT, "direction");
    sedem_failure_options_init(&o);
    o.band_strain = -1;
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_INVALID_ARGUMENT, "band_strain");
    sedem_failure_options_init(&o);
    o.struct_size = 8;
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    sedem_failure_options_init(&o);
    f.r[3] = -1;
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_INVALID_ARGUMENT, "radii[3]");
    f.r[3] = 1;
    f.px[10] = f.px[9];
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_INVALID_ARGUMENT, "ascending");
    f.px[10] = 5.0;
    f.front.struct_size = 4;
    FAILURE_FAIL(sedem_measure_failure_depth(f.n, f.xz, f.r, f.strain, 121, f.px, f.pz, &f.front, &o, &r),
                 SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
#undef FAILURE_FAIL
}

int capi_run_analysis(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strain_options_init),
        cmocka_unit_test(test_strain_simple_shear_and_new_disc),
        cmocka_unit_test(test_strain_buffer_too_small),
        cmocka_unit_test(test_strain_bad_input),
        cmocka_unit_test(test_strain_grid),
        cmocka_unit_test(test_surface_profile_of_known_arrangement),
        cmocka_unit_test(test_surface_profile_of_bad_input),
        cmocka_unit_test_setup_teardown(test_surface_profile_of_simulator, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_front_options_init),
        cmocka_unit_test(test_front_of_wedge),
        cmocka_unit_test(test_front_bad_input),
        cmocka_unit_test(test_classify_trajectory),
        cmocka_unit_test(test_classify_trajectory_bad_input),
        cmocka_unit_test(test_failure_depth_of_column),
        cmocka_unit_test(test_failure_depth_bad_input),
    };
    return cmocka_run_group_tests_name("capi_analysis", tests, NULL, NULL);
}
