/* Checkpoint and restart through the C API: a simulator and a scene simulator saved, loaded into a
 * new handle and continued match the originals bit for bit; bad paths and files are refused with a
 * message and no handle. Run files written through the C API. */
#include "capi_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <unistd.h>

static void temp_path(char *buf, size_t n, const char *name) {
    snprintf(buf, n, "/tmp/sedem_capi_checkpoint_%ld_%s.h5", (long)getpid(), name);
}

/* Every field of every disc, in row order, bit for bit. */
static void expect_same_discs(const sedem_sim *a, const sedem_sim *b) {
    size_t na = 0, nb = 0;
    ASSERT_OK(a, sedem_get_disc_count(a, &na));
    ASSERT_OK(b, sedem_get_disc_count(b, &nb));
    assert_int_equal(na, nb);
    const sedem_field fields[] = {SEDEM_FIELD_POSITION, SEDEM_FIELD_VELOCITY, SEDEM_FIELD_FORCE,
                                  SEDEM_FIELD_ANGULAR_VELOCITY};
    double *fa = malloc(2 * na * sizeof *fa + 8), *fb = malloc(2 * nb * sizeof *fb + 8);
    uint32_t effects = 0;
    ASSERT_OK(a, sedem_get_effects(a, &effects));
    const size_t nf = (effects & SEDEM_EFFECT_ROTATION) ? 4 : 3;
    for (size_t k = 0; k < nf; ++k) {
        const size_t len = (size_t)sedem_field_components(fields[k]) * na;
        ASSERT_OK(a, sedem_get_field(a, fields[k], fa, len, NULL));
        ASSERT_OK(b, sedem_get_field(b, fields[k], fb, len, NULL));
        assert_memory_equal(fa, fb, len * sizeof *fa);
    }
    free(fa);
    free(fb);
    double ta = 0, tb = 1;
    ASSERT_OK(a, sedem_get_time(a, &ta));
    ASSERT_OK(b, sedem_get_time(b, &tb));
    assert_memory_equal(&ta, &tb, sizeof ta);
}

static sedem_sim *rotating_pile(void) {
    sedem_sim *sim = capi_create(SEDEM_EFFECT_ROTATION | SEDEM_EFFECT_VISCOUS_DAMPING | SEDEM_EFFECT_BODY_MOTION, 0.0, -9.81);
    capi_add_soft_material(sim);
    int32_t body = -1;
    ASSERT_OK(sim, sedem_add_body(sim, 0.5, &body));
    const double floor[4] = {-1.0, -0.9, 1.0, -0.9};
    int32_t seg = -1;
    ASSERT_OK(sim, sedem_add_polyline(sim, body, floor, 2, 0, &seg));
    const double v[2] = {0.01, 0.0}, pivot[2] = {0.0, 0.0};
    ASSERT_OK(sim, sedem_set_body_motion(sim, body, v, 0.0, pivot));
    double xy[2 * 60], r[60];
    int32_t mat[60];
    for (int k = 0; k < 60; ++k) {
        xy[2 * k] = -0.5 + 0.1 * (k % 10) + 0.01 * (k / 10);
        xy[2 * k + 1] = -0.7 + 0.1 * (k / 10);
        r[k] = 0.045;
        mat[k] = 0;
    }
    ASSERT_OK(sim, sedem_add_discs(sim, 60, xy, r, mat, NULL, NULL));
    return sim;
}

static void test_simulator_continues_bitwise(void **state) {
    (void)state;
    char path[256];
    temp_path(path, sizeof path, "sim");
    sedem_sim *sim = rotating_pile();
    ASSERT_OK(sim, sedem_step(sim, 3000));
    ASSERT_OK(sim, sedem_save(sim, path));
    ASSERT_OK(sim, sedem_step(sim, 3000));
    sedem_sim *loaded = NULL;
    ASSERT_OK(NULL, sedem_load(path, &loaded));
    assert_non_null(loaded);
    uint32_t ea = 0, eb = 1;
    ASSERT_OK(sim, sedem_get_effects(sim, &ea));
    ASSERT_OK(loaded, sedem_get_effects(loaded, &eb));
    assert_int_equal(ea, eb);
    double t = 0;
    ASSERT_FAIL(loaded, sedem_scene_get_time(loaded, &t), SEDEM_ERR_WRONG_ORDER, "not made from a scene");
    ASSERT_OK(loaded, sedem_step(loaded, 3000));
    expect_same_discs(sim, loaded);
    sedem_destroy(loaded);
    sedem_destroy(sim);
    remove(path);
}

static const char *kScene =
    "materials:\n"
    "  - {name: gravel, normal_stiffness: 1.0e9, shear_stiffness: 2.0e8, friction: 0.3}\n"
    "bodies:\n"
    "  - name: basin\n"
    "    polylines:\n"
    "      - [[-500, 300], [-500, 0], [0, -80], [1500, -80], [1500, 300]]\n"
    "domain: {min: [-600, -400], max: [1600, 400]}\n"
    "viscous_damping: 1.0e5\n"
    "effects: [viscous_damping]\n"
    "sea_level: {initial_m: 0, rate_m_per_ka: 0.5}\n"
    "supply:\n"
    "  area_m2_per_ka: 2000\n"
    "  package_interval_ka: 10\n"
    "  radius: {distribution: uniform, min_m: 15, max_m: 25}\n"
    "time: {duration_ka: 40, model_seconds_per_ka: 1, settle_model_seconds: 2, output_ka: [20, 40]}\n";

static void test_scene_continues_bitwise(void **state) {
    (void)state;
    char path[256];
    temp_path(path, sizeof path, "scene");
    sedem_sim *sim = NULL;
    ASSERT_OK(NULL, sedem_create_from_scene_text(kScene, "inline.yaml", &sim));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 15.0));
    ASSERT_OK(sim, sedem_scene_set_supply_rate(sim, 3000.0));  /* a host's change travels with the state */
    ASSERT_OK(sim, sedem_save(sim, path));
    ASSERT_OK(sim, sedem_scene_run_until(sim, 40.0));
    sedem_sim *loaded = NULL;
    ASSERT_OK(NULL, sedem_load(path, &loaded));
    double t = 0, rate = 0;
    ASSERT_OK(loaded, sedem_scene_get_time(loaded, &t));
    ASSERT_DBL_EQ(t, 15.0);
    ASSERT_OK(loaded, sedem_scene_get_supply_rate(loaded, &rate));
    ASSERT_DBL_EQ(rate, 3000.0);
    ASSERT_OK(loaded, sedem_scene_run_until(loaded, 40.0));
    expect_same_discs(sim, loaded);
    sedem_area_balance a, b;
    sedem_area_balance_init(&a);
    sedem_area_balance_init(&b);
    ASSERT_OK(sim, sedem_scene_get_area_balance(sim, &a));
    ASSERT_OK(loaded, sedem_scene_get_area_balance(loaded, &b));
    ASSERT_DBL_EQ(a.placed_m2, b.placed_m2);
    ASSERT_DBL_EQ(a.supplied_m2, b.supplied_m2);
    sedem_destroy(loaded);
    sedem_destroy(sim);
    remove(path);
}

static void test_bad_paths_and_files(void **state) {
    (void)state;
    sedem_sim *loaded = (sedem_sim *)&loaded; /* not NULL: a failed load must set it to NULL */
    assert_int_equal(sedem_load(NULL, &loaded), SEDEM_ERR_NULL_ARGUMENT);
    assert_int_equal(sedem_load("x.h5", NULL), SEDEM_ERR_NULL_ARGUMENT);
    loaded = (sedem_sim *)&loaded;
    ASSERT_FAIL(NULL, sedem_load("/nonexistent/dir/state.h5", &loaded), SEDEM_ERR_INVALID_ARGUMENT, "/nonexistent/dir/state.h5");
    assert_null(loaded);
    char path[256];
    temp_path(path, sizeof path, "text");
    FILE *f = fopen(path, "w");
    fputs("not a checkpoint\n", f);
    fclose(f);
    ASSERT_FAIL(NULL, sedem_load(path, &loaded), SEDEM_ERR_INVALID_ARGUMENT, "not an HDF5 file");
    assert_null(loaded);
    remove(path);

    sedem_sim *sim = rotating_pile();
    ASSERT_FAIL(sim, sedem_save(sim, NULL), SEDEM_ERR_NULL_ARGUMENT, "sedem_save");
    ASSERT_FAIL(sim, sedem_save(sim, "/nonexistent/dir/state.h5"), SEDEM_ERR_INVALID_ARGUMENT, "cannot create");
    ASSERT_FAIL(sim, sedem_save(sim, ""), SEDEM_ERR_INVALID_ARGUMENT, "empty path");
    sedem_destroy(sim);
}

static int exists(const char *path) {
    FILE *f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

/* Run files through the C API: a scene's snapshots at its own times, a plain simulator's at the
 * host's, the VTK series on request, errors on the file handle. */
static void test_run_files(void **state) {
    (void)state;
    char base[256], h5[300], xdmf[300], pvd[300], vtu[300];
    snprintf(base, sizeof base, "/tmp/sedem_capi_run_%ld", (long)getpid());
    snprintf(h5, sizeof h5, "%s.h5", base);
    snprintf(xdmf, sizeof xdmf, "%s.xdmf", base);
    snprintf(pvd, sizeof pvd, "%s.pvd", base);
    snprintf(vtu, sizeof vtu, "%s_vtk/000001.vtu", base);
    sedem_sim *scene = NULL;
    ASSERT_OK(NULL, sedem_create_from_scene_text(kScene, "inline.yaml", &scene));
    sedem_run_file *file = (sedem_run_file *)&file;
    ASSERT_FAIL(scene, sedem_run_file_create(scene, h5, 0x80u, &file), SEDEM_ERR_INVALID_ARGUMENT, "flags");
    assert_null(file);
    ASSERT_FAIL(scene, sedem_run_file_create(scene, "/nonexistent/dir/run.h5", 0, &file), SEDEM_ERR_INVALID_ARGUMENT,
                "/nonexistent/dir/run.h5");
    ASSERT_OK(scene, sedem_run_file_create(scene, h5, SEDEM_RUN_FILE_VTK_SERIES, &file));
    assert_non_null(file);
    assert_string_equal(sedem_run_file_last_error(file), "");
    ASSERT_OK(scene, sedem_scene_run_until(scene, 15.0));
    assert_int_equal(sedem_run_file_write(file, scene, NAN, NAN), SEDEM_OK);
    ASSERT_OK(scene, sedem_scene_run_until(scene, 25.0));
    assert_int_equal(sedem_run_file_write(file, scene, NAN, NAN), SEDEM_OK);
    /* Back in time: refused, the file as it was. */
    assert_int_equal(sedem_run_file_write(file, scene, 10.0, NAN), SEDEM_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(sedem_run_file_last_error(file), "time"));
    assert_int_equal(sedem_run_file_write(file, NULL, NAN, NAN), SEDEM_ERR_NULL_ARGUMENT);
    size_t count = 0;
    assert_int_equal(sedem_run_file_get_snapshot_count(file, &count), SEDEM_OK);
    assert_int_equal(count, 2);
    /* A plain simulator in the same file needs the time and sea level from the host. */
    sedem_sim *plain = rotating_pile();
    assert_int_equal(sedem_run_file_write(file, plain, NAN, 0.0), SEDEM_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(sedem_run_file_last_error(file), "finite time_ka"));
    assert_int_equal(sedem_run_file_write(file, plain, 30.0, 0.0), SEDEM_OK);
    assert_int_equal(sedem_run_file_close(file), SEDEM_OK);
    assert_int_equal(sedem_run_file_close(NULL), SEDEM_OK);
    assert_true(exists(h5) && exists(xdmf) && exists(pvd) && exists(vtu));
    assert_int_equal(sedem_run_file_write(NULL, scene, NAN, NAN), SEDEM_ERR_NULL_ARGUMENT);
    assert_int_equal(sedem_run_file_get_snapshot_count(NULL, &count), SEDEM_ERR_NULL_ARGUMENT);
    sedem_destroy(plain);
    sedem_destroy(scene);
    remove(h5);
    remove(xdmf);
    remove(pvd);
    for (int k = 0; k < 3; ++k) {
        snprintf(vtu, sizeof vtu, "%s_vtk/%06d.vtu", base, k);
        remove(vtu);
    }
    snprintf(vtu, sizeof vtu, "%s_vtk", base);
    remove(vtu);
}

static int cancel_on_third(void *user) {
    int *calls = (int *)user;
    return ++*calls >= 3;
}

/* The cancel callback stops a long advance at a whole step within a few polls (0.1 s each);
 * without it the call goes on from there. */
static void test_cancel_callback(void **state) {
    (void)state;
    sedem_sim *sim = rotating_pile();
    int calls = 0;
    ASSERT_OK(sim, sedem_set_cancel_callback(sim, cancel_on_third, &calls));
    ASSERT_FAIL(sim, sedem_advance(sim, 1.0e4), SEDEM_ERR_CANCELLED, "cancelled by the host");
    assert_int_equal(calls, 3);
    assert_string_equal(sedem_status_name(SEDEM_ERR_CANCELLED), "SEDEM_ERR_CANCELLED");
    double t = 0;
    uint64_t steps = 0;
    ASSERT_OK(sim, sedem_get_time(sim, &t));
    ASSERT_OK(sim, sedem_get_step_count(sim, &steps));
    assert_true(t > 0.0 && t < 1.0e4 && steps > 0);
    ASSERT_OK(sim, sedem_set_cancel_callback(sim, NULL, NULL));
    ASSERT_OK(sim, sedem_advance(sim, 1.0));
    ASSERT_OK(sim, sedem_get_time(sim, &t));
    assert_true(t > 1.0);
    sedem_destroy(sim);
}

int capi_run_checkpoint(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_simulator_continues_bitwise),
        cmocka_unit_test(test_scene_continues_bitwise),
        cmocka_unit_test(test_bad_paths_and_files),
        cmocka_unit_test(test_run_files),
        cmocka_unit_test(test_cancel_callback),
    };
    return cmocka_run_group_tests_name("checkpoint", tests, NULL, NULL);
}
