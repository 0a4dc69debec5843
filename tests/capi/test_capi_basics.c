/* Version, status names, last-error rules, options, creation, destruction, effects, field
 * components, and the NULL-handle rule for every function that takes a handle. */
#include "capi_test.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

/* ---- version ------------------------------------------------------------------------------------ */
static void test_version_string_matches_macros(void **state) {
    (void)state;
    const char *v = sedem_version_string();
    assert_non_null(v);
    assert_string_equal(v, "0.1.0");
    char expect[64];
    snprintf(expect, sizeof expect, "%d.%d.%d", SEDEM_VERSION_MAJOR, SEDEM_VERSION_MINOR, SEDEM_VERSION_PATCH);
    assert_string_equal(v, expect);
    assert_ptr_equal(v, sedem_version_string()); /* a static string */
}

static void test_abi_version_matches_macro(void **state) {
    (void)state;
    assert_int_equal(sedem_abi_version(), SEDEM_ABI_VERSION);
    assert_int_equal(SEDEM_ABI_VERSION, 1); /* = the SONAME of libsedem.so.1 */
}

/* ---- status names -------------------------------------------------------------------------------- */
static void test_status_names(void **state) {
    (void)state;
    static const struct { sedem_status s; const char *name; } table[] = {
        {SEDEM_OK, "SEDEM_OK"},
        {SEDEM_ERR_NULL_ARGUMENT, "SEDEM_ERR_NULL_ARGUMENT"},
        {SEDEM_ERR_INVALID_ARGUMENT, "SEDEM_ERR_INVALID_ARGUMENT"},
        {SEDEM_ERR_UNKNOWN_ID, "SEDEM_ERR_UNKNOWN_ID"},
        {SEDEM_ERR_BUFFER_TOO_SMALL, "SEDEM_ERR_BUFFER_TOO_SMALL"},
        {SEDEM_ERR_WRONG_ORDER, "SEDEM_ERR_WRONG_ORDER"},
        {SEDEM_ERR_UNSTABLE_TIME_STEP, "SEDEM_ERR_UNSTABLE_TIME_STEP"},
        {SEDEM_ERR_EFFECT_OFF, "SEDEM_ERR_EFFECT_OFF"},
        {SEDEM_ERR_OUT_OF_MEMORY, "SEDEM_ERR_OUT_OF_MEMORY"},
        {SEDEM_ERR_INTERNAL, "SEDEM_ERR_INTERNAL"},
    };
    for (size_t k = 0; k < sizeof table / sizeof table[0]; ++k) {
        const char *n = sedem_status_name(table[k].s);
        assert_non_null(n);
        assert_string_equal(n, table[k].name);
    }
    /* Values outside the enum still give a string (never NULL), which is none of the above. (Kept
     * within the enum's value range 0..15: the library is C++, where loading a value outside it is
     * undefined behaviour.) */
    const sedem_status odd[] = {(sedem_status)10, (sedem_status)15};
    for (size_t j = 0; j < sizeof odd / sizeof odd[0]; ++j) {
        const char *n = sedem_status_name(odd[j]);
        assert_non_null(n);
        for (size_t k = 0; k < sizeof table / sizeof table[0]; ++k) assert_string_not_equal(n, table[k].name);
    }
}

/* ---- last error ------------------------------------------------------------------------------------ */
static void test_last_error_empty_on_new_handle_and_kept_after_success(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    assert_non_null(sedem_last_error(sim));
    assert_string_equal(sedem_last_error(sim), "");
    int32_t id;
    ASSERT_OK(sim, sedem_add_body(sim, 0.3, &id));
    assert_string_equal(sedem_last_error(sim), ""); /* a success writes no message */

    ASSERT_FAIL(sim, sedem_add_body(sim, -1.0, &id), SEDEM_ERR_INVALID_ARGUMENT, "friction");
    char msg[512];
    snprintf(msg, sizeof msg, "%s", sedem_last_error(sim));
    /* The message is the last *failed* call's: a later success does not clear it. */
    int32_t count = 0;
    ASSERT_OK(sim, sedem_get_body_count(sim, &count));
    assert_int_equal(count, 1);
    assert_string_equal(sedem_last_error(sim), msg);
    sedem_destroy(sim);
}

static void test_last_error_handle_and_null_are_separate(void **state) {
    (void)state;
    sedem_sim *sim = capi_create(SEDEM_EFFECT_VISCOUS_DAMPING, 0.0, -9.81);
    double t;
    ASSERT_NULL_HANDLE(sedem_get_time(NULL, &t), "sedem_get_time");
    char null_msg[512];
    snprintf(null_msg, sizeof null_msg, "%s", sedem_last_error(NULL));
    /* A failure on a valid handle goes to that handle, not to sedem_last_error(NULL). */
    ASSERT_FAIL(sim, sedem_get_time(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_time");
    assert_string_equal(sedem_last_error(NULL), null_msg);
    /* ...and a NULL-handle failure does not touch the handle's message. */
    char sim_msg[512];
    snprintf(sim_msg, sizeof sim_msg, "%s", sedem_last_error(sim));
    size_t n;
    ASSERT_NULL_HANDLE(sedem_get_disc_count(NULL, &n), "sedem_get_disc_count");
    assert_string_equal(sedem_last_error(sim), sim_msg);
    sedem_destroy(sim);
}

typedef struct thread_result {
    char before[256]; /* sedem_last_error(NULL) on a fresh thread */
    char after[256];  /* after a NULL-handle failure on that thread */
    sedem_status status;
} thread_result;

static void *thread_body(void *arg) {
    thread_result *r = arg;
    snprintf(r->before, sizeof r->before, "%s", sedem_last_error(NULL));
    uint64_t steps;
    r->status = sedem_get_step_count(NULL, &steps);
    snprintf(r->after, sizeof r->after, "%s", sedem_last_error(NULL));
    return NULL;
}

static void test_last_error_null_is_per_thread(void **state) {
    (void)state;
    int32_t c;
    ASSERT_NULL_HANDLE(sedem_get_body_count(NULL, &c), "sedem_get_body_count");
    char main_msg[256];
    snprintf(main_msg, sizeof main_msg, "%s", sedem_last_error(NULL));

    thread_result r;
    memset(&r, 0, sizeof r);
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, thread_body, &r), 0);
    assert_int_equal(pthread_join(th, NULL), 0);
    assert_string_equal(r.before, ""); /* nothing failed on that thread yet */
    assert_int_equal(r.status, SEDEM_ERR_NULL_ARGUMENT);
    assert_non_null(strstr(r.after, "sedem_get_step_count"));
    /* The other thread's failure did not overwrite this thread's message. */
    assert_string_equal(sedem_last_error(NULL), main_msg);
}

/* ---- options and creation ---------------------------------------------------------------------------- */
static void test_options_init_defaults(void **state) {
    (void)state;
    sedem_options o;
    memset(&o, 0xAB, sizeof o);
    sedem_options_init(&o);
    assert_int_equal(o.struct_size, sizeof(sedem_options));
    assert_int_equal(o.effects, SEDEM_EFFECT_VISCOUS_DAMPING);
    assert_int_equal(o.threads, 0);
    for (int d = 0; d < 2; ++d) {
        ASSERT_DBL_EQ(o.domain_min[d], -1e4);
        ASSERT_DBL_EQ(o.domain_max[d], 1e4);
    }
    ASSERT_DBL_EQ(o.gravity[0], 0.0);
    ASSERT_DBL_EQ(o.gravity[1], -9.81);
    ASSERT_DBL_EQ(o.viscous_damping, 0.0);
    ASSERT_DBL_EQ(o.neighbour_skin, 0.0);
    ASSERT_DBL_EQ(o.time_step_safety, 0.1);
}

/* A preset sets only the time-step factor (draft 0.5, standard 0.3, reference 0.1). */
static void test_options_set_accuracy(void **state) {
    (void)state;
    sedem_options o, before;
    sedem_options_init(&o);
    o.viscous_damping = 7.0;
    const sedem_accuracy presets[] = {SEDEM_ACCURACY_DRAFT, SEDEM_ACCURACY_STANDARD, SEDEM_ACCURACY_REFERENCE};
    const double factors[] = {0.5, 0.3, 0.1};
    for (int k = 0; k < 3; ++k) {
        before = o;
        ASSERT_OK(NULL, sedem_options_set_accuracy(&o, presets[k]));
        ASSERT_DBL_EQ(o.time_step_safety, factors[k]);
        before.time_step_safety = o.time_step_safety;
        assert_memory_equal(&before, &o, sizeof o); /* nothing else changed */
    }
    before = o;
    ASSERT_FAIL(NULL, sedem_options_set_accuracy(&o, (sedem_accuracy)3), SEDEM_ERR_INVALID_ARGUMENT, "unknown preset 3");
    /* Any int is a valid value of the enum (its reserved range), refused as a preset. */
    ASSERT_FAIL(NULL, sedem_options_set_accuracy(&o, (sedem_accuracy)-7), SEDEM_ERR_INVALID_ARGUMENT, "unknown preset -7");
    ASSERT_FAIL(NULL, sedem_options_set_accuracy(&o, SEDEM_ACCURACY_RESERVED_MAX_), SEDEM_ERR_INVALID_ARGUMENT, "unknown preset");
    assert_int_equal(sizeof(sedem_accuracy), sizeof(int));
    assert_int_equal(sizeof(sedem_disc_record), sizeof(int));
    assert_memory_equal(&before, &o, sizeof o);
    o.struct_size = 4;
    ASSERT_FAIL(NULL, sedem_options_set_accuracy(&o, SEDEM_ACCURACY_DRAFT), SEDEM_ERR_INVALID_ARGUMENT, "struct_size");
    ASSERT_FAIL(NULL, sedem_options_set_accuracy(NULL, SEDEM_ACCURACY_DRAFT), SEDEM_ERR_NULL_ARGUMENT,
                "sedem_options_set_accuracy");
}

static void expect_fresh(sedem_sim *sim, uint32_t effects) {
    uint32_t e = 0xFFFFFFFFu;
    ASSERT_OK(sim, sedem_get_effects(sim, &e));
    assert_int_equal(e, effects);
    int32_t nm = -1, nb = -1;
    size_t ns = 99, nd = 99;
    uint64_t lost = 99, steps = 99;
    double t = -1.0;
    ASSERT_OK(sim, sedem_get_material_count(sim, &nm));
    ASSERT_OK(sim, sedem_get_body_count(sim, &nb));
    ASSERT_OK(sim, sedem_get_segment_count(sim, &ns));
    ASSERT_OK(sim, sedem_get_disc_count(sim, &nd));
    ASSERT_OK(sim, sedem_get_lost_count(sim, &lost));
    ASSERT_OK(sim, sedem_get_step_count(sim, &steps));
    ASSERT_OK(sim, sedem_get_time(sim, &t));
    assert_int_equal(nm, 0);
    assert_int_equal(nb, 0);
    assert_int_equal(ns, 0);
    assert_int_equal(nd, 0);
    assert_int_equal(lost, 0);
    assert_int_equal(steps, 0);
    ASSERT_DBL_EQ(t, 0.0);
}

static void test_create_with_null_options_uses_defaults(void **state) {
    (void)state;
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create(NULL, &sim));
    assert_non_null(sim);
    expect_fresh(sim, SEDEM_EFFECT_VISCOUS_DAMPING);
    /* Default box [-1e4, 1e4]^2: a disc just inside is accepted, one just outside refused. */
    int32_t m = capi_add_soft_material(sim);
    const double inside[] = {9999.0, -9999.0}, outside[] = {10001.0, 0.0}, r = 0.1;
    ASSERT_OK(sim, sedem_add_discs(sim, 1, inside, &r, &m, NULL, NULL));
    ASSERT_FAIL_UNCHANGED(sim, sedem_add_discs(sim, 1, outside, &r, &m, NULL, NULL), SEDEM_ERR_INVALID_ARGUMENT,
                          "domain");
    sedem_destroy(sim);
}

static void test_create_with_options_and_every_effect(void **state) {
    (void)state;
    sedem_options o;
    sedem_options_init(&o);
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create(&o, &sim));
    expect_fresh(sim, SEDEM_EFFECT_VISCOUS_DAMPING);
    sedem_destroy(sim);

    const uint32_t sets[] = {0u,
                             SEDEM_EFFECT_ROTATION,
                             SEDEM_EFFECT_NORMAL_DASHPOT,
                             SEDEM_EFFECT_BODY_MOTION,
                             SEDEM_EFFECT_ENERGY_TRACKING,
                             SEDEM_EFFECT_ROTATION | SEDEM_EFFECT_ENERGY_TRACKING,
                             CAPI_ALL_EFFECTS};
    for (size_t k = 0; k < sizeof sets / sizeof sets[0]; ++k) {
        sedem_options_init(&o);
        o.effects = sets[k];
        o.threads = 2;
        o.gravity[0] = 1.0;
        o.gravity[1] = 0.0;
        o.neighbour_skin = 0.01;
        o.time_step_safety = 0.2;
        sim = NULL;
        ASSERT_OK(NULL, sedem_create(&o, &sim));
        assert_non_null(sim);
        expect_fresh(sim, sets[k]);
        sedem_destroy(sim);
    }
}

typedef struct bad_option {
    const char *what; /* expected in the message */
    void (*apply)(sedem_options *o);
} bad_option;

static void bo_effect_bit(sedem_options *o) { o->effects |= 1u << 5; }
static void bo_effect_high(sedem_options *o) { o->effects = 0x80000000u; }
static void bo_threads(sedem_options *o) { o->threads = -1; }
static void bo_domain_inverted(sedem_options *o) { o->domain_min[0] = 1.0; o->domain_max[0] = -1.0; }
static void bo_domain_empty(sedem_options *o) { o->domain_min[1] = 2.0; o->domain_max[1] = 2.0; }
static void bo_domain_nan(sedem_options *o) { o->domain_min[1] = NAN; }
static void bo_domain_inf(sedem_options *o) { o->domain_max[0] = INFINITY; }
static void bo_gravity_nan(sedem_options *o) { o->gravity[1] = NAN; }
static void bo_gravity_inf(sedem_options *o) { o->gravity[0] = -INFINITY; }
static void bo_viscous_negative(sedem_options *o) { o->viscous_damping = -1.0; }
static void bo_viscous_nan(sedem_options *o) { o->viscous_damping = NAN; }
static void bo_viscous_effect_off(sedem_options *o) { o->effects = 0; o->viscous_damping = 1.0; }
static void bo_skin_negative(sedem_options *o) { o->neighbour_skin = -0.1; }
static void bo_skin_nan(sedem_options *o) { o->neighbour_skin = NAN; }
static void bo_safety_zero(sedem_options *o) { o->time_step_safety = 0.0; }
static void bo_safety_negative(sedem_options *o) { o->time_step_safety = -0.1; }
static void bo_safety_nan(sedem_options *o) { o->time_step_safety = NAN; }
static void bo_safety_above_limit(sedem_options *o) { o->time_step_safety = 2.0; }
static void bo_struct_small(sedem_options *o) { o->struct_size = offsetof(sedem_options, guard_interval_steps) - sizeof(double); }
static void bo_guard_overlap_zero(sedem_options *o) { o->guard_max_overlap_ratio = 0.0; }
static void bo_guard_overlap_nan(sedem_options *o) { o->guard_max_overlap_ratio = NAN; }
static void bo_guard_speed_negative(sedem_options *o) { o->guard_max_speed = -1.0; }
static void bo_struct_zero(sedem_options *o) { o->struct_size = 0; }

static void test_create_bad_options(void **state) {
    (void)state;
    static const bad_option cases[] = {
        {"effects", bo_effect_bit},
        {"effects", bo_effect_high},
        {"threads", bo_threads},
        {"domain", bo_domain_inverted},
        {"domain", bo_domain_empty},
        {"domain", bo_domain_nan},
        {"domain", bo_domain_inf},
        {"gravity", bo_gravity_nan},
        {"gravity", bo_gravity_inf},
        {"viscous_damping", bo_viscous_negative},
        {"viscous_damping", bo_viscous_nan},
        {"SEDEM_EFFECT_VISCOUS_DAMPING", bo_viscous_effect_off},
        {"neighbour_skin", bo_skin_negative},
        {"neighbour_skin", bo_skin_nan},
        {"time_step_safety", bo_safety_zero},
        {"time_step_safety", bo_safety_negative},
        {"time_step_safety", bo_safety_nan},
        {"time_step_safety", bo_safety_above_limit},
        {"struct_size", bo_struct_small},
        {"guard_max_overlap_ratio", bo_guard_overlap_zero},
        {"guard_max_overlap_ratio", bo_guard_overlap_nan},
        {"guard_max_speed", bo_guard_speed_negative},
        {"struct_size", bo_struct_zero},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        sedem_options o;
        sedem_options_init(&o);
        cases[k].apply(&o);
        sedem_sim *sim = (sedem_sim *)&o; /* must be overwritten with NULL */
        const sedem_status st = sedem_create(&o, &sim);
        if (st != SEDEM_ERR_INVALID_ARGUMENT || sim != NULL) print_error("bad option case %zu (%s)\n", k, cases[k].what);
        ASSERT_FAIL(NULL, st, SEDEM_ERR_INVALID_ARGUMENT, cases[k].what);
        assert_null(sim);
    }
}

static void test_create_null_output(void **state) {
    (void)state;
    ASSERT_FAIL(NULL, sedem_create(NULL, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_create");
    sedem_options o;
    sedem_options_init(&o);
    ASSERT_FAIL(NULL, sedem_create(&o, NULL), SEDEM_ERR_NULL_ARGUMENT, "sim");
}

static void test_destroy_null_is_safe(void **state) {
    (void)state;
    sedem_destroy(NULL);
    sedem_sim *sim = capi_scene(CAPI_ALL_EFFECTS); /* a populated simulator is destroyed cleanly */
    sedem_destroy(sim);
    sedem_destroy(NULL);
}

static void test_get_effects_null_pointer(void **state) {
    sedem_sim *sim = *state;
    ASSERT_FAIL_UNCHANGED(sim, sedem_get_effects(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_get_effects");
    uint32_t e = 0;
    ASSERT_OK(sim, sedem_get_effects(sim, &e));
    assert_int_equal(e, CAPI_ALL_EFFECTS);
}

/* ---- field components ------------------------------------------------------------------------------ */
static void test_field_components(void **state) {
    (void)state;
    assert_int_equal(sedem_field_components(SEDEM_FIELD_POSITION), 2);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_VELOCITY), 2);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_FORCE), 2);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_RADIUS), 1);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_MASS), 1);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_CREATION_TIME), 1);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_ANGLE), 1);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_ANGULAR_VELOCITY), 1);
    assert_int_equal(sedem_field_components(SEDEM_FIELD_TORQUE), 1);
    /* Unknown values (within the enum's value range 0..15, see test_status_names). */
    assert_int_equal(sedem_field_components((sedem_field)9), 0);
    assert_int_equal(sedem_field_components((sedem_field)12), 0);
    assert_int_equal(sedem_field_components((sedem_field)15), 0);
}

/* ---- NULL handle: every function that takes one ----------------------------------------------------- */
static void test_null_handle_every_function(void **state) {
    (void)state;
    /* Otherwise valid arguments; outputs must not be written. */
    uint32_t effects = 77u;
    int32_t i32 = 77;
    size_t sz = 77u;
    uint64_t u64 = 77u;
    double d = 77.0, off[2] = {77.0, 77.0}, buf[8] = {77, 77, 77, 77, 77, 77, 77, 77};
    uint64_t ubuf[2] = {77u, 77u};
    int32_t ibuf[2] = {77, 77};
    sedem_material m;
    sedem_material_init(&m);
    sedem_diagnostics diag;
    sedem_diagnostics_init(&diag);
    diag.contact_count = 77u;
    const double xy[] = {0.0, 0.0, 1.0, 0.0}, vel[2] = {1.0, 0.0}, pivot[2] = {0.0, 0.0}, r = 0.1;
    const int32_t mat = 0;
    const uint64_t id = 0;

    ASSERT_NULL_HANDLE(sedem_get_effects(NULL, &effects), "sedem_get_effects");
    ASSERT_NULL_HANDLE(sedem_add_material(NULL, &m, &i32), "sedem_add_material");
    ASSERT_NULL_HANDLE(sedem_get_material_count(NULL, &i32), "sedem_get_material_count");
    ASSERT_NULL_HANDLE(sedem_add_body(NULL, 0.5, &i32), "sedem_add_body");
    ASSERT_NULL_HANDLE(sedem_set_body_rolling_friction(NULL, 0, 0.1), "sedem_set_body_rolling_friction");
    ASSERT_NULL_HANDLE(sedem_add_polyline(NULL, 0, xy, 2, 0, &i32), "sedem_add_polyline");
    ASSERT_NULL_HANDLE(sedem_set_body_motion(NULL, 0, vel, 0.0, pivot), "sedem_set_body_motion");
    ASSERT_NULL_HANDLE(sedem_get_body_count(NULL, &i32), "sedem_get_body_count");
    ASSERT_NULL_HANDLE(sedem_get_segment_count(NULL, &sz), "sedem_get_segment_count");
    ASSERT_NULL_HANDLE(sedem_get_segments(NULL, buf, 8, &sz), "sedem_get_segments");
    ASSERT_NULL_HANDLE(sedem_get_body_pose(NULL, 0, &d, off), "sedem_get_body_pose");
    ASSERT_NULL_HANDLE(sedem_add_discs(NULL, 1, xy, &r, &mat, NULL, &u64), "sedem_add_discs");
    ASSERT_NULL_HANDLE(sedem_remove_discs(NULL, 1, &id), "sedem_remove_discs");
    ASSERT_NULL_HANDLE(sedem_get_disc_count(NULL, &sz), "sedem_get_disc_count");
    ASSERT_NULL_HANDLE(sedem_get_lost_count(NULL, &u64), "sedem_get_lost_count");
    ASSERT_NULL_HANDLE(sedem_get_field(NULL, SEDEM_FIELD_POSITION, buf, 8, &sz), "sedem_get_field");
    ASSERT_NULL_HANDLE(sedem_get_ids(NULL, ubuf, 2, &sz), "sedem_get_ids");
    ASSERT_NULL_HANDLE(sedem_get_materials(NULL, ibuf, 2, &sz), "sedem_get_materials");
    {
        sedem_bond_params bp;
        sedem_bond_params_init(&bp);
        bp.tensile_strength = bp.shear_strength = 1.0;
        ASSERT_NULL_HANDLE(sedem_add_bonds(NULL, 1, &id, &id, &bp), "sedem_add_bonds");
        ASSERT_NULL_HANDLE(sedem_bond_touching(NULL, 1, &id, -1, 0.0, &bp, &u64), "sedem_bond_touching");
        ASSERT_NULL_HANDLE(sedem_get_bond_counts(NULL, &u64, &u64, &u64), "sedem_get_bond_counts");
        sedem_area_balance ab;
        sedem_area_balance_init(&ab);
        ASSERT_NULL_HANDLE(sedem_scene_get_area_balance(NULL, &ab), "sedem_scene_get_area_balance");
        ASSERT_NULL_HANDLE(sedem_get_bonds(NULL, ubuf, buf, buf, buf, 1, &sz), "sedem_get_bonds");
        ASSERT_NULL_HANDLE(sedem_get_bond_breaks(NULL, 0, ubuf, buf, buf, buf, ibuf, 1, &sz), "sedem_get_bond_breaks");
    }
    ASSERT_NULL_HANDLE(sedem_save(NULL, "unused.h5"), "sedem_save");
    ASSERT_NULL_HANDLE(sedem_set_cancel_callback(NULL, NULL, NULL), "sedem_set_cancel_callback");
    {
        sedem_run_file *rf = NULL;
        ASSERT_NULL_HANDLE(sedem_run_file_create(NULL, "unused.h5", 0, &rf), "sedem_run_file_create");
    }
    ASSERT_NULL_HANDLE(sedem_set_time_step(NULL, 1e-4), "sedem_set_time_step");
    ASSERT_NULL_HANDLE(sedem_get_time_step(NULL, &d), "sedem_get_time_step");
    ASSERT_NULL_HANDLE(sedem_get_time_step_limit(NULL, &d), "sedem_get_time_step_limit");
    ASSERT_NULL_HANDLE(sedem_step(NULL, 1), "sedem_step");
    ASSERT_NULL_HANDLE(sedem_advance(NULL, 1.0), "sedem_advance");
    ASSERT_NULL_HANDLE(sedem_get_time(NULL, &d), "sedem_get_time");
    ASSERT_NULL_HANDLE(sedem_get_step_count(NULL, &u64), "sedem_get_step_count");
    ASSERT_NULL_HANDLE(sedem_get_diagnostics(NULL, &diag), "sedem_get_diagnostics");

    assert_int_equal(effects, 77u);
    assert_int_equal(i32, 77);
    assert_int_equal(sz, 77u);
    assert_int_equal(u64, 77u);
    ASSERT_DBL_EQ(d, 77.0);
    ASSERT_DBL_EQ(off[0], 77.0);
    ASSERT_DBL_EQ(off[1], 77.0);
    for (int k = 0; k < 8; ++k) ASSERT_DBL_EQ(buf[k], 77.0);
    assert_int_equal(ubuf[0], 77u);
    assert_int_equal(ibuf[0], 77);
    assert_int_equal(diag.contact_count, 77u);
}

int capi_run_basics(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_version_string_matches_macros),
        cmocka_unit_test(test_abi_version_matches_macro),
        cmocka_unit_test(test_status_names),
        cmocka_unit_test(test_last_error_empty_on_new_handle_and_kept_after_success),
        cmocka_unit_test(test_last_error_handle_and_null_are_separate),
        cmocka_unit_test(test_last_error_null_is_per_thread),
        cmocka_unit_test(test_options_init_defaults),
        cmocka_unit_test(test_options_set_accuracy),
        cmocka_unit_test(test_create_with_null_options_uses_defaults),
        cmocka_unit_test(test_create_with_options_and_every_effect),
        cmocka_unit_test(test_create_bad_options),
        cmocka_unit_test(test_create_null_output),
        cmocka_unit_test(test_destroy_null_is_safe),
        cmocka_unit_test_setup_teardown(test_get_effects_null_pointer, capi_setup_full, capi_teardown),
        cmocka_unit_test(test_field_components),
        cmocka_unit_test(test_null_handle_every_function),
    };
    return cmocka_run_group_tests_name("capi_basics", tests, NULL, NULL);
}
