/* scene_a: the Scene A kernel benchmark — a settled pile of 20,000 discs, timed in sedem.
 *
 *   bench_scene_a --dump settled.dump [--steps N] [--warmup N] [--threads T]
 *                 [--wall-left X] [--wall-right X] [--at-rest] [--rotation] [--rolling MU_R] [--bonded]
 *
 * Reads a LAMMPS `write_dump all custom FILE id x y radius mass` snapshot (the peer scene's
 * settled.dump, see bench/README.md; optional vx vy columns are used as initial velocities),
 * builds the same scene through the C API, runs --warmup untimed steps (default 500, as
 * in.bench2d does) and then --steps timed steps (default 10000), and prints one line:
 *
 *   SEDEM_BENCH threads=T discs=N steps=S warmup=W seconds=... ns_per_particle_step=...
 *               contacts_per_disc=... boundary_contacts=... rebuilds=... walls=XL,XR ...
 *
 * Timing: CLOCK_MONOTONIC around the single timed sedem_step call only (set-up, warm-up and
 * diagnostics are outside). ns_per_particle_step = 1e9 * seconds / (discs * steps), the same
 * definition as the LAMMPS peer's 1e9 * loop / (N * 20000). rebuilds counts the neighbour-list
 * rebuilds inside the timed steps only.
 *
 * contacts_per_disc = 2 * (disc-disc contacts) / discs, i.e. each contact counted at both of its
 * discs, which is what LAMMPS's `compute contact/atom` averaged over atoms reports (it counts
 * pair contacts only, not fix wall/gran contacts). Disc-boundary contacts are reported apart
 * (boundary_contacts) and in coordination = (2 * contacts + boundary_contacts) / discs.
 *
 * Differences from the peer (also printed as SEDEM_BENCH_NOTE lines on stderr):
 *  - LAMMPS is periodic in x over [0, 8000] m; sedem has no periodic boundaries, so the pile is
 *    closed by frictional (mu 0.5) vertical walls just outside, by default at x = -40 m and
 *    x = 8040 m. The discs at the two ends lose their periodic neighbours and slump into the gap.
 *  - A dump carries no contact history (tangential springs) and LAMMPS's discs rotate while
 *    sedem's run here does not (effects = VISCOUS_DAMPING only), so the packing is not in
 *    equilibrium for sedem at first and re-settles; see bench/README.md for how long that takes.
 *
 * C99, links only against sedem (and libm). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sedem/sedem.h"

/* Callgrind client requests (header only, no link dependency): with valgrind --instr-atstart=no
 * the warm-up runs uninstrumented and only the timed steps are instrumented. Natively they are a
 * few no-op instructions, placed outside the timed interval. */
#if defined(__has_include)
#  if __has_include(<valgrind/callgrind.h>)
#    include <valgrind/callgrind.h>
#    define SCENE_A_CALLGRIND 1
#  endif
#endif
#ifndef SCENE_A_CALLGRIND
#  define SCENE_A_CALLGRIND 0
#  define CALLGRIND_START_INSTRUMENTATION
#  define CALLGRIND_STOP_INSTRUMENTATION
#endif

/* ---- Scene A parameters (in.bench2d) ---------------------------------------------------- */
#define DENSITY 2200.0            /* kg/m^3 */
#define KN 1.0e10                 /* N/m per m */
#define KT (2.0 / 7.0 * KN)       /* N/m per m */
#define MU 0.5                    /* disc-disc and disc-wall friction */
#define GVIS 1.0e5                /* fix viscous gamma, kg/s per m */
#define SKIN 4.375                /* m, 0.2 x mean diameter */
#define SCENE_A_PI 3.14159265358979323846
#define RMIN 6.25                 /* m, smallest radius of the generator (in.gen2d) */
#define FLOOR_X0 (-100.0)         /* floor segment, y = 0 */
#define FLOOR_X1 8100.0
#define WALL_XL (-40.0)           /* default side walls standing in for LAMMPS's periodic x */
#define WALL_XR 8040.0
#define WALL_TOP 4000.0           /* top of the side walls (pile is ~1200 m high) */
/* The packed layer of --layer: Scene A's depth (~1250 m) at its mean disc size. */
#define LAYER_R 10.0              /* m */
#define LAYER_ROWS 62

static sedem_sim *g_sim = NULL;

#define CHECK(call)                                                                        \
    do {                                                                                   \
        sedem_status st_ = (call);                                                         \
        if (st_ != SEDEM_OK) {                                                             \
            fprintf(stderr, "scene_a: %s failed: %s: %s\n", #call, sedem_status_name(st_),  \
                    sedem_last_error(g_sim));                                              \
            exit(1);                                                                       \
        }                                                                                  \
    } while (0)

static void usage(FILE *f) {
    fprintf(f,
            "usage: bench_scene_a (--dump PATH | --layer N) [--steps N] [--warmup N] [--threads T]\n"
            "                     [--wall-left X] [--wall-right X] [--at-rest] [--rotation] [--rolling MU_R]\n"
            "                     [--bonded]\n"
            "                     [--write-state PATH]\n"
            "  --dump PATH    LAMMPS write_dump custom file with columns x y radius [id mass vx vy]\n"
            "  --layer N      instead of a dump: a packed layer of N discs (r %g m, %d rows, triangular\n"
            "                 lattice pre-compressed by its own weight, Scene A's material), for the N sweep\n"
            "  --steps N      timed steps (default 10000)\n"
            "  --warmup N     untimed steps before timing (default 500, as in.bench2d)\n"
            "  --threads T    sedem OpenMP threads (default 1; 0 = OpenMP default)\n"
            "  --wall-left X, --wall-right X\n"
            "                 x (m) of the frictional side walls standing in for LAMMPS's periodic x\n"
            "                 (default -40 and 8040)\n"
            "  --at-rest      ignore vx vy columns of the dump (start from rest)\n"
            "  --rotation     discs rotate (SEDEM_EFFECT_ROTATION), as LAMMPS's nve/sphere does\n"
            "  --rolling MU_R discs rotate with rolling resistance of coefficient MU_R (> 0) at every\n"
            "                 contact, walls included (SEDEM_EFFECT_ROLLING_RESISTANCE)\n"
            "  --bonded       after the warm-up, bond every pair within 0.05 r_min of touching with bonds\n"
            "                 too strong to break (SEDEM_EFFECT_BONDS): the cost of a fully bonded pile\n"
            "  --perturb      move the first disc by one unit in the last place of x: the size of a\n"
            "                 rounding-level difference, to compare two builds' trajectories against\n"
            "  --write-state PATH\n"
            "                 after the timed steps, write the state as a LAMMPS dump that --dump reads\n"
            "                 (ascending id, %%.17g): compares builds, or skips a later warm-up\n"
            "callgrind client requests: %s\n", LAYER_R, LAYER_ROWS, SCENE_A_CALLGRIND ? "yes" : "no");
}

static int parse_u64(const char *s, uint64_t *out) {
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || end == s || *end || s[0] == '-') return 0;
    *out = (uint64_t)v;
    return 1;
}

static int parse_double(const char *s, double *out) {
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (errno || end == s || *end || !isfinite(v)) return 0;
    *out = v;
    return 1;
}

static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The timed region, kept in its own non-inlined external function so that a profiler can be told
 * to collect only inside it (callgrind --toggle-collect=scene_a_timed_steps, and with
 * --instr-atstart=no to instrument only inside it). */
sedem_status scene_a_timed_steps(sedem_sim *sim, uint64_t n, double *seconds);
#if defined(__GNUC__)
__attribute__((noinline))
#endif
sedem_status scene_a_timed_steps(sedem_sim *sim, uint64_t n, double *seconds) {
    CALLGRIND_START_INSTRUMENTATION;
    const double t0 = now_seconds();
    const sedem_status st = sedem_step(sim, n);
    *seconds = now_seconds() - t0;
    CALLGRIND_STOP_INSTRUMENTATION;
    return st;
}

typedef struct {
    size_t n;
    double *xy, *vxy, *r, *mass;
    int has_v;
    long long *id;
    double box[4]; /* xlo xhi ylo yhi from the header */
} dump_t;

/* Read a LAMMPS text dump (one snapshot). Columns are located by name from the ITEM: ATOMS line. */
static int read_dump(const char *path, dump_t *d) {
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "scene_a: cannot open %s: %s\n", path, strerror(errno));
        return 0;
    }
    memset(d, 0, sizeof *d);
    char line[4096];
    long long natoms = -1;
    int ci = -1, cx = -1, cy = -1, cvx = -1, cvy = -1, cr = -1, cm = -1, ncol = 0;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "ITEM: NUMBER OF ATOMS", 21) == 0) {
            if (!fgets(line, sizeof line, f) || sscanf(line, "%lld", &natoms) != 1 || natoms <= 0) break;
        } else if (strncmp(line, "ITEM: BOX BOUNDS", 16) == 0) {
            for (int k = 0; k < 3 && fgets(line, sizeof line, f); ++k)
                if (k < 2) sscanf(line, "%lf %lf", &d->box[2 * k], &d->box[2 * k + 1]);
        } else if (strncmp(line, "ITEM: ATOMS", 11) == 0) {
            char *save = NULL;
            for (char *tok = strtok_r(line + 11, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save)) {
                if (!strcmp(tok, "id")) ci = ncol;
                else if (!strcmp(tok, "x")) cx = ncol;
                else if (!strcmp(tok, "y")) cy = ncol;
                else if (!strcmp(tok, "radius")) cr = ncol;
                else if (!strcmp(tok, "mass")) cm = ncol;
                else if (!strcmp(tok, "vx")) cvx = ncol;
                else if (!strcmp(tok, "vy")) cvy = ncol;
                ++ncol;
            }
            break;
        }
    }
    if (natoms <= 0 || cx < 0 || cy < 0 || cr < 0) {
        fprintf(stderr, "scene_a: %s: not a LAMMPS custom dump with NUMBER OF ATOMS and columns x y radius\n", path);
        fclose(f);
        return 0;
    }
    if (ncol > 32) ncol = 32;
    d->n = (size_t)natoms;
    d->has_v = cvx >= 0 && cvy >= 0;
    d->xy = malloc(2 * d->n * sizeof *d->xy);
    d->vxy = malloc(2 * d->n * sizeof *d->vxy);
    d->r = malloc(d->n * sizeof *d->r);
    d->mass = malloc(d->n * sizeof *d->mass);
    d->id = malloc(d->n * sizeof *d->id);
    if (!d->xy || !d->vxy || !d->r || !d->mass || !d->id) {
        fprintf(stderr, "scene_a: out of memory\n");
        fclose(f);
        return 0;
    }
    size_t k = 0;
    while (k < d->n && fgets(line, sizeof line, f)) {
        double v[32];
        int got = 0;
        char *p = line, *end;
        while (got < ncol) {
            v[got] = strtod(p, &end);
            if (end == p) break;
            p = end;
            ++got;
        }
        if (got == 0) continue; /* blank line */
        if (got < ncol) {
            fprintf(stderr, "scene_a: %s: atom line %zu has %d of %d columns\n", path, k + 1, got, ncol);
            fclose(f);
            return 0;
        }
        d->xy[2 * k] = v[cx];
        d->xy[2 * k + 1] = v[cy];
        d->vxy[2 * k] = d->has_v ? v[cvx] : 0.0;
        d->vxy[2 * k + 1] = d->has_v ? v[cvy] : 0.0;
        d->r[k] = v[cr];
        d->mass[k] = cm >= 0 ? v[cm] : NAN;
        d->id[k] = ci >= 0 ? (long long)v[ci] : (long long)k + 1;
        ++k;
    }
    fclose(f);
    if (k != d->n) {
        fprintf(stderr, "scene_a: %s: header says %zu atoms, read %zu\n", path, d->n, k);
        return 0;
    }
    return 1;
}

/* The state after the timed steps as a LAMMPS text dump (ascending id, %.17g), which --dump reads
 * back: compares the trajectories of two builds, and a settled state saves the next run its
 * warm-up (the contact history is not in it, so the pile re-mobilises friction for a few steps). */
static int write_state(sedem_sim *sim, const char *path) {
    size_t n = 0, needed = 0;
    if (sedem_get_disc_count(sim, &n) != SEDEM_OK) return 0;
    const size_t m = n ? n : 1;
    uint64_t *ids = malloc(m * sizeof *ids);
    double *xy = malloc(2 * m * sizeof *xy), *v = malloc(2 * m * sizeof *v);
    double *r = malloc(m * sizeof *r), *mass = malloc(m * sizeof *mass);
    FILE *f = fopen(path, "w");
    int ok = ids && xy && v && r && mass && f && sedem_get_ids(sim, ids, n, &needed) == SEDEM_OK &&
             sedem_get_field(sim, SEDEM_FIELD_POSITION, xy, 2 * n, &needed) == SEDEM_OK &&
             sedem_get_field(sim, SEDEM_FIELD_VELOCITY, v, 2 * n, &needed) == SEDEM_OK &&
             sedem_get_field(sim, SEDEM_FIELD_RADIUS, r, n, &needed) == SEDEM_OK &&
             sedem_get_field(sim, SEDEM_FIELD_MASS, mass, n, &needed) == SEDEM_OK;
    if (ok)
        ok = fprintf(f, "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS ff ff pp\n"
                        "-1000 9000\n-1000 5000\n-0.5 0.5\nITEM: ATOMS id x y vx vy radius mass\n", n) > 0;
    for (size_t k = 0; ok && k < n; ++k)
        ok = fprintf(f, "%llu %.17g %.17g %.17g %.17g %.17g %.17g\n", (unsigned long long)ids[k] + 1, xy[2 * k],
                     xy[2 * k + 1], v[2 * k], v[2 * k + 1], r[k], mass[k]) > 0;
    if (f && fclose(f) != 0) ok = 0;
    if (!ok) fprintf(stderr, "scene_a: could not write the state to %s: %s\n", path, sedem_last_error(sim));
    free(ids); free(xy); free(v); free(r); free(mass);
    return ok;
}

/* A packed layer: a triangular lattice of equal discs (horizontal spacing 2r), LAYER_ROWS rows,
 * rows alternately of C and C-1 discs so that every disc of a short row rests on two below. Each
 * row is placed at the overlap its contacts carry at rest (a disc in row k from the top bears
 * about k disc weights, shared by two contacts at 60 degrees: F = k m g / sqrt 3, overlap F/Kn),
 * so the layer starts near equilibrium and no disc moves far enough to need a rebuild. Returns the
 * wall positions (touching the row ends) and the layer's width. */
static int make_layer(size_t n, dump_t *d, double *wall_l, double *wall_r, double *width) {
    const double r = LAYER_R, a = 2.0 * r, m = DENSITY * SCENE_A_PI * r * r, g = 9.81;
    const size_t rows = n < 2 * LAYER_ROWS ? 2 : LAYER_ROWS;
    /* rows/2 long rows of C and rows/2 short rows of C-1: n = rows*C - rows/2 */
    const size_t cols = (n + rows / 2 + rows - 1) / rows;
    memset(d, 0, sizeof *d);
    d->n = n;
    d->xy = malloc(2 * n * sizeof *d->xy);
    d->vxy = calloc(2 * n, sizeof *d->vxy);
    d->r = malloc(n * sizeof *d->r);
    d->mass = malloc(n * sizeof *d->mass);
    d->id = malloc(n * sizeof *d->id);
    if (!d->xy || !d->vxy || !d->r || !d->mass || !d->id) { fprintf(stderr, "scene_a: out of memory\n"); return 0; }
    size_t k = 0;
    double y = r - (double)rows * m * g / KN; /* bottom row on the floor, carrying the whole column */
    for (size_t row = 0; row < rows && k < n; ++row) {
        const int short_row = row % 2 == 1;
        const size_t c = short_row ? cols - 1 : cols;
        for (size_t q = 0; q < c && k < n; ++q, ++k) {
            d->xy[2 * k] = (double)q * a + (short_row ? r : 0.0);
            d->xy[2 * k + 1] = y;
            d->r[k] = r;
            d->mass[k] = m;
            d->id[k] = (long long)k + 1;
        }
        const double above = (double)(rows - row - 1); /* rows resting on this one */
        const double dist = a - above * m * g / (sqrt(3.0) * KN);
        y += sqrt(dist * dist - r * r);
    }
    if (k != n) { fprintf(stderr, "scene_a: layer of %zu discs does not fit %zu rows\n", n, rows); return 0; }
    *wall_l = -r;
    *wall_r = (double)(cols - 1) * a + r;
    *width = *wall_r - *wall_l;
    return 1;
}

int main(int argc, char **argv) {
    const char *dump_path = NULL;
    uint64_t steps = 10000, warmup = 500, threads64 = 1;
    double wall_l = WALL_XL, wall_r = WALL_XR;
    int use_v = 1, rotation = 0, perturb = 0, bonded = 0;
    double rolling = 0.0; /* rolling friction of discs and walls; > 0 turns on rolling resistance */
    const char *state_path = NULL;
    uint64_t layer_n = 0;
    for (int a = 1; a < argc; ++a) {
        const char *o = argv[a];
        const char *v = a + 1 < argc ? argv[a + 1] : NULL;
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) { usage(stdout); return 0; }
        if (!strcmp(o, "--at-rest")) { use_v = 0; continue; }
        if (!strcmp(o, "--rotation")) { rotation = 1; continue; }
        if (!strcmp(o, "--perturb")) { perturb = 1; continue; }
        if (!strcmp(o, "--bonded")) { bonded = 1; continue; }
        if (!v) { fprintf(stderr, "scene_a: %s needs a value\n", o); usage(stderr); return 2; }
        if (!strcmp(o, "--dump")) dump_path = v;
        else if (!strcmp(o, "--write-state")) state_path = v;
        else if (!strcmp(o, "--layer")) { if (!parse_u64(v, &layer_n) || layer_n < 4) goto bad; }
        else if (!strcmp(o, "--steps")) { if (!parse_u64(v, &steps)) goto bad; }
        else if (!strcmp(o, "--warmup")) { if (!parse_u64(v, &warmup)) goto bad; }
        else if (!strcmp(o, "--threads")) { if (!parse_u64(v, &threads64) || threads64 > 1024) goto bad; }
        else if (!strcmp(o, "--rolling")) { if (!parse_double(v, &rolling) || !(rolling > 0)) goto bad; rotation = 1; }
        else if (!strcmp(o, "--wall-left")) { if (!parse_double(v, &wall_l)) goto bad; }
        else if (!strcmp(o, "--wall-right")) { if (!parse_double(v, &wall_r)) goto bad; }
        else { fprintf(stderr, "scene_a: unknown option %s\n", o); usage(stderr); return 2; }
        ++a;
        continue;
    bad:
        fprintf(stderr, "scene_a: bad value '%s' for %s\n", v, o);
        return 2;
    }
    if (!dump_path == !layer_n) { usage(stderr); return 2; }
    if (steps == 0) { fprintf(stderr, "scene_a: --steps must be > 0\n"); return 2; }

    dump_t d;
    double floor_x0 = FLOOR_X0, floor_x1 = FLOOR_X1, dom_x0 = -1000.0, dom_x1 = 9000.0, r_min = RMIN;
    char source[64];
    if (layer_n) {
        double width;
        if (!make_layer((size_t)layer_n, &d, &wall_l, &wall_r, &width)) return 1;
        floor_x0 = wall_l - 100.0; floor_x1 = wall_r + 100.0;
        dom_x0 = wall_l - 1000.0; dom_x1 = wall_r + 1000.0;
        r_min = LAYER_R;
        snprintf(source, sizeof source, "a packed layer");
        dump_path = source;
    } else if (!read_dump(dump_path, &d)) {
        return 1;
    }

    /* Sanity: sedem's mass (density * pi * r^2) must be LAMMPS's (density/disc). */
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY, rmin = INFINITY, rmax = 0;
    double mass_err = 0.0;
    for (size_t k = 0; k < d.n; ++k) {
        const double x = d.xy[2 * k], y = d.xy[2 * k + 1], r = d.r[k];
        if (x - r < xmin) xmin = x - r;
        if (x + r > xmax) xmax = x + r;
        if (y - r < ymin) ymin = y - r;
        if (y + r > ymax) ymax = y + r;
        if (r < rmin) rmin = r;
        if (r > rmax) rmax = r;
        if (!isnan(d.mass[k])) {
            const double e = fabs(d.mass[k] - DENSITY * SCENE_A_PI * r * r) / d.mass[k];
            if (e > mass_err) mass_err = e;
        }
    }
    if (mass_err > 1e-4) {
        fprintf(stderr, "scene_a: dump masses differ from %g*pi*r^2 by up to %.2g (relative): not Scene A?\n",
                DENSITY, mass_err);
        return 1;
    }
    if (xmin < wall_l - 0.5 * rmax || xmax > wall_r + 0.5 * rmax || ymin < -0.5 * rmax) { /* a settled state presses on them */
        fprintf(stderr, "scene_a: packing [%g, %g] x [%g, %g] overlaps the side walls/floor\n", xmin, xmax, ymin, ymax);
        return 1;
    }

    sedem_options opt;
    sedem_options_init(&opt);
    opt.effects = SEDEM_EFFECT_VISCOUS_DAMPING | (rotation ? SEDEM_EFFECT_ROTATION : 0u) |
                  (rolling > 0 ? SEDEM_EFFECT_ROLLING_RESISTANCE : 0u) | (bonded ? SEDEM_EFFECT_BONDS : 0u);
    opt.threads = (int)threads64;
    opt.domain_min[0] = dom_x0; opt.domain_min[1] = -1000.0;
    opt.domain_max[0] = dom_x1; opt.domain_max[1] = 5000.0;
    opt.gravity[0] = 0.0; opt.gravity[1] = -9.81;
    opt.viscous_damping = GVIS;
    opt.neighbour_skin = SKIN;
    if (sedem_create(&opt, &g_sim) != SEDEM_OK) {
        fprintf(stderr, "scene_a: sedem_create: %s\n", sedem_last_error(NULL));
        return 1;
    }
    sedem_sim *sim = g_sim;

    sedem_material mat;
    sedem_material_init(&mat);
    mat.density = DENSITY;
    mat.normal_stiffness = KN;
    mat.shear_stiffness = KT;
    mat.friction = MU;
    mat.normal_damping_ratio = 0.0;
    mat.rolling_friction = rolling;
    int32_t mid;
    CHECK(sedem_add_material(sim, &mat, &mid));

    /* Floor (fix wall/gran yplane 0) and the two side walls, all frictional (mu 0.5). */
    int32_t floor_body, walls_body;
    CHECK(sedem_add_body(sim, MU, &floor_body));
    const double floor_xy[] = {floor_x0, 0.0, floor_x1, 0.0};
    CHECK(sedem_add_polyline(sim, floor_body, floor_xy, 2, 0, NULL));
    CHECK(sedem_add_body(sim, MU, &walls_body));
    const double left_xy[] = {wall_l, 0.0, wall_l, WALL_TOP};
    const double right_xy[] = {wall_r, 0.0, wall_r, WALL_TOP};
    CHECK(sedem_add_polyline(sim, walls_body, left_xy, 2, 0, NULL));
    CHECK(sedem_add_polyline(sim, walls_body, right_xy, 2, 0, NULL));
    if (rolling > 0) {
        CHECK(sedem_set_body_rolling_friction(sim, floor_body, rolling));
        CHECK(sedem_set_body_rolling_friction(sim, walls_body, rolling));
    }

    int32_t *mats = malloc(d.n * sizeof *mats);
    if (!mats) { fprintf(stderr, "scene_a: out of memory\n"); return 1; }
    for (size_t k = 0; k < d.n; ++k) mats[k] = mid;
    if (perturb && d.n > 0) d.xy[0] = nextafter(d.xy[0], INFINITY);
    CHECK(sedem_add_discs(sim, d.n, d.xy, d.r, mats, use_v && d.has_v ? d.vxy : NULL, NULL));

    const double m_min = DENSITY * SCENE_A_PI * r_min * r_min;
    const double dt = 0.1 * sqrt(m_min / KN);
    CHECK(sedem_set_time_step(sim, dt));

    fprintf(stderr,
            "SEDEM_BENCH_NOTE sedem %s, scene A from %s: %zu discs, r %.4g-%.4g m, box [%.1f, %.1f] x [%.1f, %.1f] m\n"
            "SEDEM_BENCH_NOTE dt = 0.1*sqrt(m_min/Kn) = %.6g s (m_min = %.6g kg/m from r = %g m)\n"
            "SEDEM_BENCH_NOTE difference from LAMMPS: x is periodic over [0,8000] m there; here the pile is closed by\n"
            "SEDEM_BENCH_NOTE   frictional side walls at x = %g and %g m\n"
            "SEDEM_BENCH_NOTE difference from LAMMPS: no contact history is carried over, velocities %s, and discs %s\n"
            "SEDEM_BENCH_NOTE   the pile re-settles during the warm-up\n",
            sedem_version_string(), dump_path, d.n, rmin, rmax, xmin, xmax, ymin, ymax, dt, m_min, r_min,
            wall_l, wall_r, use_v && d.has_v ? "from the dump" : "zero (start at rest)",
            rotation ? "rotate (as LAMMPS nve/sphere);" : "do not rotate (the paper's elements; LAMMPS's do);");

    sedem_diagnostics dg;
    sedem_diagnostics_init(&dg);
    if (warmup > 0) CHECK(sedem_step(sim, warmup));
    CHECK(sedem_get_diagnostics(sim, &dg));
    uint64_t bonds = 0;
    if (bonded) {
        size_t nd_ids = 0;
        CHECK(sedem_get_disc_count(sim, &nd_ids));
        uint64_t *ids = malloc((nd_ids ? nd_ids : 1) * sizeof *ids);
        if (!ids) { fprintf(stderr, "scene_a: out of memory\n"); return 1; }
        CHECK(sedem_get_ids(sim, ids, nd_ids, &nd_ids));
        sedem_bond_params bp;
        sedem_bond_params_init(&bp);
        bp.tensile_strength = bp.shear_strength = 1e300;
        CHECK(sedem_bond_touching(sim, nd_ids, ids, -1, 0.05 * r_min, &bp, &bonds));
        free(ids);
        CHECK(sedem_get_diagnostics(sim, &dg));
    }
    const uint64_t rebuilds0 = dg.neighbour_rebuilds;
    const double cpd_warm = d.n ? 2.0 * (double)dg.contact_count / (double)d.n : 0.0;

    double seconds = 0.0;
    CHECK(scene_a_timed_steps(sim, steps, &seconds));

    CHECK(sedem_get_diagnostics(sim, &dg));
    size_t count;
    uint64_t lost;
    CHECK(sedem_get_disc_count(sim, &count));
    CHECK(sedem_get_lost_count(sim, &lost));
    const double nd = (double)d.n;
    printf("SEDEM_BENCH threads=%d rotation=%d rolling=%g bonds=%llu discs=%zu steps=%llu warmup=%llu seconds=%.6f ns_per_particle_step=%.3f "
           "contacts_per_disc=%.4f contacts_per_disc_after_warmup=%.4f contacts=%llu boundary_contacts=%llu "
           "coordination=%.4f rebuilds=%llu rebuilds_total=%llu max_overlap_ratio=%.4g kinetic_energy=%.6g "
           "lost=%llu dt=%.6g walls=%g,%g memory_bytes=%zu bytes_per_disc=%.1f\n",
           (int)threads64, rotation, rolling, (unsigned long long)bonds, d.n, (unsigned long long)steps, (unsigned long long)warmup, seconds,
           1e9 * seconds / (nd * (double)steps), 2.0 * (double)dg.contact_count / nd, cpd_warm,
           (unsigned long long)dg.contact_count, (unsigned long long)dg.boundary_contact_count,
           (2.0 * (double)dg.contact_count + (double)dg.boundary_contact_count) / nd,
           (unsigned long long)(dg.neighbour_rebuilds - rebuilds0), (unsigned long long)dg.neighbour_rebuilds,
           dg.max_overlap_ratio, dg.kinetic_energy, (unsigned long long)lost, dt, wall_l, wall_r, dg.memory_bytes,
           (double)dg.memory_bytes / nd);
    if (count != d.n) fprintf(stderr, "scene_a: warning: %zu of %zu discs left\n", count, d.n);
    if (state_path && !write_state(sim, state_path)) return 1;

    sedem_destroy(sim);
    free(mats);
    free(d.xy); free(d.vxy); free(d.r); free(d.mass); free(d.id);
    return 0;
}
