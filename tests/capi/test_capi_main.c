/* C API contract tests: runs every group. Links only the shared library (libsedem). */
#include "capi_test.h"

#include <stdio.h>

int main(void) {
    /* Unbuffered, so a run killed by ctest's timeout still shows the test it was in. */
    setvbuf(stdout, NULL, _IONBF, 0);
    int failed = 0;
    failed += capi_run_basics();
    failed += capi_run_setup();
    failed += capi_run_discs();
    failed += capi_run_time();
    failed += capi_run_diagnostics();
    failed += capi_run_contact_state();
    failed += capi_run_scene();
    failed += capi_run_analysis();
    failed += capi_run_guard();
    failed += capi_run_calibration();
    failed += capi_run_bonds();
    failed += capi_run_checkpoint();
    return failed == 0 ? 0 : 1;
}
