/* A C BMI host outside the sedem tree: only the installed headers and libsedem_bmi. Runs the scene
 * given as argv[1] through one update and reads the sea-bottom profile. */
#include <sedem/bmi_sedem.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv) {
    if (argc != 2) return 2;
    Bmi model;
    register_bmi_sedem(&model);
    if (model.initialize(&model, argv[1]) != BMI_SUCCESS) {
        fprintf(stderr, "%s\n", sedem_bmi_last_error(&model));
        return 3;
    }
    if (model.update(&model) != BMI_SUCCESS) return 4;
    int nbytes = 0;
    if (model.get_var_nbytes(&model, "sea_bottom_surface__elevation", &nbytes) != BMI_SUCCESS || nbytes <= 0) return 5;
    double *z = malloc((size_t)nbytes);
    if (!z || model.get_value(&model, "sea_bottom_surface__elevation", z) != BMI_SUCCESS) return 6;
    double t = 0.0;
    if (model.get_current_time(&model, &t) != BMI_SUCCESS || !(t > 0.0)) return 7;
    printf("bmi host ok: t = %g, %d profile values, z[0] = %g m\n", t, nbytes / (int)sizeof(double), z[0]);
    free(z);
    return model.finalize(&model) == BMI_SUCCESS ? 0 : 8;
}
