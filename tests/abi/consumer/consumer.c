/* A program outside the sedem tree: only the installed header and library. */
#include <sedem/sedem.h>
#include <stdio.h>
#include <string.h>

int main(void) {
    sedem_sim *sim = NULL;
    if (sedem_abi_version() != SEDEM_ABI_VERSION) return 1;
    if (strcmp(sedem_version_string(), "0.1.0") != 0) return 2;
    if (sedem_create(NULL, &sim) != SEDEM_OK) return 3;
    sedem_material m;
    sedem_material_init(&m);
    int32_t id;
    if (sedem_add_material(sim, &m, &id) != SEDEM_OK) return 4;
    const double xy[2] = {0.0, 0.0}, r = 10.0;
    if (sedem_add_discs(sim, 1, xy, &r, &id, NULL, NULL) != SEDEM_OK) return 5;
    if (sedem_step(sim, 100) != SEDEM_OK) return 6;
    double pos[2];
    size_t need;
    if (sedem_get_field(sim, SEDEM_FIELD_POSITION, pos, 2, &need) != SEDEM_OK || !(pos[1] < 0.0)) return 7;
    sedem_destroy(sim);
    printf("consumer ok: disc fell to y = %g m\n", pos[1]);
    return 0;
}
