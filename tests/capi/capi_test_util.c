/* Helpers of the C API contract tests: assertions, snapshots and scenes. */
#include "capi_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- assertions ---------------------------------------------------------------------------------- */
void capi_check_ok(const sedem_sim *sim, sedem_status st, const char *expr, const char *file, int line) {
    if (st != SEDEM_OK) {
        print_error("%s returned %s: \"%s\"\n", expr, sedem_status_name(st), sedem_last_error(sim));
        _fail(file, line);
    }
}

void capi_check_fail(const sedem_sim *sim, sedem_status got, sedem_status want, const char *substr,
                     const char *expr, const char *file, int line) {
    const char *msg = sedem_last_error(sim);
    if (msg == NULL) {
        print_error("%s: sedem_last_error returned NULL\n", expr);
        _fail(file, line);
        return;
    }
    if (got != want) {
        print_error("%s returned %s, expected %s (message \"%s\")\n", expr, sedem_status_name(got),
                    sedem_status_name(want), msg);
        _fail(file, line);
    }
    if (msg[0] == '\0') {
        print_error("%s failed with %s but sedem_last_error(%s) is empty\n", expr, sedem_status_name(got),
                    sim ? "sim" : "NULL");
        _fail(file, line);
    }
    if (substr && !strstr(msg, substr)) {
        print_error("%s: message \"%s\" does not mention \"%s\"\n", expr, msg, substr);
        _fail(file, line);
    }
}

void capi_check_dbl_eq(double a, double b, const char *ea, const char *eb, const char *file, int line) {
    if (!(a == b)) {
        print_error("%s == %s failed: %.17g != %.17g\n", ea, eb, a, b);
        _fail(file, line);
    }
}

void capi_check_near(double a, double b, double rel, double abs_tol, const char *ea, const char *eb,
                     const char *file, int line) {
    const double scale = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    if (!(fabs(a - b) <= rel * scale + abs_tol)) {
        print_error("%s ~ %s failed: %.17g vs %.17g (rel %.3g, abs %.3g)\n", ea, eb, a, b, rel, abs_tol);
        _fail(file, line);
    }
}

/* ---- snapshot ------------------------------------------------------------------------------------ */
static void snap_ok(sedem_status st, const char *what, const char *file, int line) {
    if (st != SEDEM_OK) {
        print_error("snapshot: %s failed with %s\n", what, sedem_status_name(st));
        _fail(file, line);
    }
}
#define SNAP(call) snap_ok((call), #call, __FILE__, __LINE__)

void capi_snapshot_take(const sedem_sim *sim, capi_snapshot *s) {
    memset(s, 0, sizeof *s);
    SNAP(sedem_get_effects(sim, &s->effects));
    SNAP(sedem_get_disc_count(sim, &s->discs));
    SNAP(sedem_get_segment_count(sim, &s->segments));
    SNAP(sedem_get_lost_count(sim, &s->lost));
    SNAP(sedem_get_step_count(sim, &s->steps));
    SNAP(sedem_get_material_count(sim, &s->materials));
    SNAP(sedem_get_body_count(sim, &s->bodies));
    SNAP(sedem_get_time(sim, &s->time));
    s->dt_status = sedem_get_time_step(sim, &s->dt);
    s->limit_status = sedem_get_time_step_limit(sim, &s->dt_limit);
    for (int f = 0; f < CAPI_N_FIELDS; ++f) {
        const int rot = f >= SEDEM_FIELD_ANGLE;
        if (rot && !(s->effects & SEDEM_EFFECT_ROTATION)) continue;
        const size_t len = s->discs * (size_t)sedem_field_components((sedem_field)f);
        s->field[f] = malloc((len + 1) * sizeof(double));
        s->field_len[f] = len;
        size_t needed = 0;
        SNAP(sedem_get_field(sim, (sedem_field)f, s->field[f], len, &needed));
    }
    size_t needed = 0;
    s->ids = malloc((s->discs + 1) * sizeof(uint64_t));
    SNAP(sedem_get_ids(sim, s->ids, s->discs, &needed));
    s->disc_materials = malloc((s->discs + 1) * sizeof(int32_t));
    SNAP(sedem_get_materials(sim, s->disc_materials, s->discs, &needed));
    s->segs = malloc((4 * s->segments + 1) * sizeof(double));
    SNAP(sedem_get_segments(sim, s->segs, 4 * s->segments, &needed));
    s->poses = malloc((3 * (size_t)s->bodies + 1) * sizeof(double));
    for (int32_t b = 0; b < s->bodies; ++b) SNAP(sedem_get_body_pose(sim, b, &s->poses[3 * b], &s->poses[3 * b + 1]));
    sedem_diagnostics_init(&s->diag);
    SNAP(sedem_get_diagnostics(sim, &s->diag));
}

static void diff_u(const char *what, uint64_t a, uint64_t b, int *bad) {
    if (a != b) {
        print_error("simulator changed by a failed call: %s %llu -> %llu\n", what, (unsigned long long)a,
                    (unsigned long long)b);
        *bad = 1;
    }
}
static void diff_d(const char *what, double a, double b, int *bad) {
    if (memcmp(&a, &b, sizeof a) != 0) {
        print_error("simulator changed by a failed call: %s %.17g -> %.17g\n", what, a, b);
        *bad = 1;
    }
}
static void diff_mem(const char *what, const void *a, const void *b, size_t bytes, int *bad) {
    if (bytes > 0 && memcmp(a, b, bytes) != 0) {
        print_error("simulator changed by a failed call: %s differ\n", what);
        *bad = 1;
    }
}

void capi_snapshot_expect_equal(const capi_snapshot *a, const capi_snapshot *b, const char *file, int line) {
    static const char *names[CAPI_N_FIELDS] = {"positions", "velocities",    "forces",
                                               "radii",     "masses",        "creation times",
                                               "angles",    "angular velocities", "torques"};
    int bad = 0;
    diff_u("effects", a->effects, b->effects, &bad);
    diff_u("disc count", a->discs, b->discs, &bad);
    diff_u("segment count", a->segments, b->segments, &bad);
    diff_u("lost count", a->lost, b->lost, &bad);
    diff_u("step count", a->steps, b->steps, &bad);
    diff_u("material count", (uint64_t)a->materials, (uint64_t)b->materials, &bad);
    diff_u("body count", (uint64_t)a->bodies, (uint64_t)b->bodies, &bad);
    diff_d("time", a->time, b->time, &bad);
    diff_u("time step status", a->dt_status, b->dt_status, &bad);
    if (a->dt_status == SEDEM_OK && b->dt_status == SEDEM_OK) diff_d("time step", a->dt, b->dt, &bad);
    diff_u("time step limit status", a->limit_status, b->limit_status, &bad);
    if (a->limit_status == SEDEM_OK && b->limit_status == SEDEM_OK)
        diff_d("time step limit", a->dt_limit, b->dt_limit, &bad);
    if (!bad) {
        for (int f = 0; f < CAPI_N_FIELDS; ++f)
            diff_mem(names[f], a->field[f], b->field[f], a->field_len[f] * sizeof(double), &bad);
        diff_mem("ids", a->ids, b->ids, a->discs * sizeof(uint64_t), &bad);
        diff_mem("disc materials", a->disc_materials, b->disc_materials, a->discs * sizeof(int32_t), &bad);
        diff_mem("segment endpoints", a->segs, b->segs, 4 * a->segments * sizeof(double), &bad);
        diff_mem("body poses", a->poses, b->poses, 3 * (size_t)a->bodies * sizeof(double), &bad);
        diff_d("kinetic energy", a->diag.kinetic_energy, b->diag.kinetic_energy, &bad);
        diff_d("elastic energy", a->diag.elastic_energy, b->diag.elastic_energy, &bad);
        diff_d("gravitational energy", a->diag.gravitational_energy, b->diag.gravitational_energy, &bad);
        diff_d("dissipated energy", a->diag.dissipated_energy, b->diag.dissipated_energy, &bad);
        diff_u("contact count", a->diag.contact_count, b->diag.contact_count, &bad);
        diff_u("boundary contact count", a->diag.boundary_contact_count, b->diag.boundary_contact_count, &bad);
        diff_d("max overlap ratio", a->diag.max_overlap_ratio, b->diag.max_overlap_ratio, &bad);
        diff_u("neighbour rebuilds", a->diag.neighbour_rebuilds, b->diag.neighbour_rebuilds, &bad);
        diff_u("memory bytes", a->diag.memory_bytes, b->diag.memory_bytes, &bad);
    }
    if (bad) _fail(file, line);
}

void capi_snapshot_free(capi_snapshot *s) {
    for (int f = 0; f < CAPI_N_FIELDS; ++f) free(s->field[f]);
    free(s->ids);
    free(s->disc_materials);
    free(s->segs);
    free(s->poses);
    memset(s, 0, sizeof *s);
}

/* ---- scenes ---------------------------------------------------------------------------------------- */
sedem_sim *capi_create(uint32_t effects, double gx, double gy) {
    sedem_options o;
    sedem_options_init(&o);
    o.effects = effects;
    o.domain_min[0] = -1.0; o.domain_min[1] = -1.0;
    o.domain_max[0] = 1.0; o.domain_max[1] = 1.0;
    o.gravity[0] = gx; o.gravity[1] = gy;
    o.threads = 1;
    if (effects & SEDEM_EFFECT_VISCOUS_DAMPING) o.viscous_damping = 0.5;
    sedem_sim *sim = NULL;
    capi_check_ok(NULL, sedem_create(&o, &sim), "sedem_create", __FILE__, __LINE__);
    assert_non_null(sim);
    return sim;
}

int32_t capi_add_soft_material(sedem_sim *sim) {
    sedem_material m;
    sedem_material_init(&m);
    m.density = CAPI_SOFT_DENSITY;
    m.normal_stiffness = CAPI_SOFT_KN;
    m.shear_stiffness = CAPI_SOFT_KS;
    m.friction = 0.4;
    int32_t id = -1;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &id));
    return id;
}

sedem_sim *capi_scene(uint32_t effects) {
    sedem_sim *sim = capi_create(effects, 0.0, -9.81);
    sedem_material m;
    sedem_material_init(&m);
    m.density = CAPI_SOFT_DENSITY;
    m.normal_stiffness = CAPI_SOFT_KN;
    m.shear_stiffness = CAPI_SOFT_KS;
    m.friction = 0.4;
    m.normal_damping_ratio = (effects & SEDEM_EFFECT_NORMAL_DASHPOT) ? 0.2 : 0.0;
    int32_t m0 = -1, m1 = -1;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &m0));
    m.density = 1000.0;
    m.normal_stiffness = 2.0e6;
    m.shear_stiffness = 5.0e5;
    m.friction = 0.3;
    m.normal_damping_ratio = 0.0;
    ASSERT_OK(sim, sedem_add_material(sim, &m, &m1));

    int32_t box = -1, tri = -1;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &box));
    const double walls[] = {-0.5, 0.5, -0.5, 0.0, 0.5, 0.0, 0.5, 0.5};
    ASSERT_OK(sim, sedem_add_polyline(sim, box, walls, 4, 0, NULL));
    ASSERT_OK(sim, sedem_add_body(sim, 0.2, &tri));
    const double triangle[] = {0.6, 0.6, 0.8, 0.6, 0.7, 0.8};
    ASSERT_OK(sim, sedem_add_polyline(sim, tri, triangle, 3, 1, NULL));
    if (effects & SEDEM_EFFECT_BODY_MOTION) {
        const double v[2] = {0.01, 0.0}, pivot[2] = {0.7, 0.7};
        ASSERT_OK(sim, sedem_set_body_motion(sim, tri, v, 0.1, pivot));
    }

    const double xy[] = {-0.2, 0.05, 0.0, 0.05, 0.2, 0.1, 0.0, 0.3, -0.3, 0.2};
    const double r[] = {0.02, 0.015, 0.02, 0.01, 0.012};
    const int32_t mat[] = {m0, m1, m0, m1, m0};
    const double v[] = {0.0, 0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, -0.5};
    ASSERT_OK(sim, sedem_add_discs(sim, CAPI_SCENE_DISCS, xy, r, mat, v, NULL));
    ASSERT_OK(sim, sedem_step(sim, 20));
    return sim;
}

int capi_setup_full(void **state) {
    *state = capi_scene(CAPI_ALL_EFFECTS);
    return *state ? 0 : -1;
}

int capi_setup_default(void **state) {
    *state = capi_scene(SEDEM_EFFECT_VISCOUS_DAMPING);
    return *state ? 0 : -1;
}

int capi_teardown(void **state) {
    sedem_destroy((sedem_sim *)*state);
    *state = NULL;
    return 0;
}

size_t capi_disc_count(const sedem_sim *sim) {
    size_t n = 0;
    ASSERT_OK(sim, sedem_get_disc_count(sim, &n));
    return n;
}

double capi_time(const sedem_sim *sim) {
    double t = -1.0;
    ASSERT_OK(sim, sedem_get_time(sim, &t));
    return t;
}

uint64_t capi_steps(const sedem_sim *sim) {
    uint64_t n = 0;
    ASSERT_OK(sim, sedem_get_step_count(sim, &n));
    return n;
}

double *capi_field(const sedem_sim *sim, sedem_field field, size_t *len) {
    size_t needed = 0;
    const size_t n = capi_disc_count(sim) * (size_t)sedem_field_components(field);
    double *out = malloc((n + 1) * sizeof(double));
    ASSERT_OK(sim, sedem_get_field(sim, field, out, n, &needed));
    assert_int_equal(needed, n);
    if (len) *len = n;
    return out;
}

double capi_mass(double density, double r) { return density * CAPI_PI * r * r; }
