/*
 * Shared helpers of the C API contract tests (CMocka, C99).
 *
 * The suite tests sedem only through include/sedem/sedem.h and the shared library: every
 * function's success path, and for each kind of bad input the status, the message and that the
 * simulator is unchanged (a snapshot of everything the API can observe, taken before and after).
 */
#ifndef SEDEM_CAPI_TEST_H
#define SEDEM_CAPI_TEST_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "sedem/sedem.h"

#define CAPI_PI 3.14159265358979323846
#define CAPI_ALL_EFFECTS                                                                        \
    ((uint32_t)(SEDEM_EFFECT_ROTATION | SEDEM_EFFECT_NORMAL_DASHPOT | SEDEM_EFFECT_VISCOUS_DAMPING | \
                SEDEM_EFFECT_BODY_MOTION | SEDEM_EFFECT_ENERGY_TRACKING))
#define CAPI_N_FIELDS 9
#define CAPI_SENTINEL 12345.678

/* ---- assertions (report the expression, the values and the library's message) ------------- */
void capi_check_ok(const sedem_sim *sim, sedem_status st, const char *expr, const char *file, int line);
void capi_check_fail(const sedem_sim *sim, sedem_status got, sedem_status want, const char *substr,
                     const char *expr, const char *file, int line);
void capi_check_dbl_eq(double a, double b, const char *ea, const char *eb, const char *file, int line);
void capi_check_near(double a, double b, double rel, double abs_tol, const char *ea, const char *eb,
                     const char *file, int line);

/* The call must succeed. */
#define ASSERT_OK(sim, call) capi_check_ok((sim), (call), #call, __FILE__, __LINE__)
/* The call must fail with status want; sedem_last_error(sim) (sim may be NULL) must be non-empty
 * and contain substr. */
#define ASSERT_FAIL(sim, call, want, substr) \
    capi_check_fail((sim), (call), (want), (substr), #call, __FILE__, __LINE__)
/* Bitwise-meaningful equality of doubles (a == b). */
#define ASSERT_DBL_EQ(a, b) capi_check_dbl_eq((a), (b), #a, #b, __FILE__, __LINE__)
/* |a - b| <= rel * max(|a|, |b|) + abs_tol. */
#define ASSERT_NEAR(a, b, rel, abs_tol) capi_check_near((a), (b), (rel), (abs_tol), #a, #b, __FILE__, __LINE__)

/* ---- snapshot: everything the C API reports about a simulator --------------------------------- */
typedef struct capi_snapshot {
    uint32_t effects;
    size_t discs, segments;
    uint64_t lost, steps;
    int32_t materials, bodies;
    double time;
    sedem_status dt_status, limit_status;
    double dt, dt_limit;
    double *field[CAPI_N_FIELDS]; /* NULL for rotation fields when ROTATION is off */
    size_t field_len[CAPI_N_FIELDS];
    uint64_t *ids;
    int32_t *disc_materials;
    double *segs;
    double *poses; /* angle, offset x, offset y per body */
    sedem_diagnostics diag;
} capi_snapshot;

void capi_snapshot_take(const sedem_sim *sim, capi_snapshot *s);
void capi_snapshot_expect_equal(const capi_snapshot *before, const capi_snapshot *after, const char *file,
                                int line);
void capi_snapshot_free(capi_snapshot *s);

/* The call must fail as ASSERT_FAIL says, and leave the simulator exactly as it was. */
#define ASSERT_FAIL_UNCHANGED(sim, call, want, substr)                                        \
    do {                                                                                       \
        capi_snapshot before_, after_;                                                         \
        capi_snapshot_take((sim), &before_);                                                   \
        capi_check_fail((sim), (call), (want), (substr), #call, __FILE__, __LINE__);           \
        capi_snapshot_take((sim), &after_);                                                    \
        capi_snapshot_expect_equal(&before_, &after_, __FILE__, __LINE__);                     \
        capi_snapshot_free(&before_);                                                          \
        capi_snapshot_free(&after_);                                                           \
    } while (0)

/* A call with a NULL handle must return SEDEM_ERR_NULL_ARGUMENT and name the function in
 * sedem_last_error(NULL). */
#define ASSERT_NULL_HANDLE(call, fname) ASSERT_FAIL(NULL, (call), SEDEM_ERR_NULL_ARGUMENT, fname)

/* ---- scenes ---------------------------------------------------------------------------------------- */
/* Soft material used by most tests (so automatic steps are long and the suite fast). */
#define CAPI_SOFT_DENSITY 2000.0
#define CAPI_SOFT_KN 1.0e6
#define CAPI_SOFT_KS 2.0e5

sedem_sim *capi_create(uint32_t effects, double gx, double gy); /* domain [-1,1]^2 */
int32_t capi_add_soft_material(sedem_sim *sim);                 /* density 2000, kn 1e6, ks 2e5 */
/* The standard scene: 2 materials, 2 bodies (open box of 3 segments, closed triangle of 3),
 * 5 discs (ids 0..4), body 1 moving when BODY_MOTION is on, 20 steps taken. */
sedem_sim *capi_scene(uint32_t effects);
#define CAPI_SCENE_DISCS 5
#define CAPI_SCENE_SEGMENTS 6

/* CMocka fixtures: *state holds a scene with all effects / with the default effects. */
int capi_setup_full(void **state);
int capi_setup_default(void **state);
int capi_teardown(void **state);

/* Small getters that assert success. */
size_t capi_disc_count(const sedem_sim *sim);
double capi_time(const sedem_sim *sim);
uint64_t capi_steps(const sedem_sim *sim);
double *capi_field(const sedem_sim *sim, sedem_field field, size_t *len); /* malloc'd */
double capi_mass(double density, double r);

/* Test groups (one per source file). Each returns the number of failed tests. */
int capi_run_basics(void);
int capi_run_setup(void);
int capi_run_discs(void);
int capi_run_time(void);
int capi_run_diagnostics(void);
int capi_run_contact_state(void);
int capi_run_scene(void);
int capi_run_guard(void);
int capi_run_analysis(void);
int capi_run_calibration(void);
int capi_run_bonds(void);
int capi_run_checkpoint(void);

#endif
