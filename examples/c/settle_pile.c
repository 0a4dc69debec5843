/* settle_pile: build and settle a small pile of discs in a box through the C API, then write
 * the discs to a CSV snapshot (id,x,y,radius,vx,vy).
 *
 *   settle_pile [output.csv] [n_discs]
 *
 * Everything is SI and per metre of thickness. A real caller checks every status; this example
 * does too, through CHECK, and prints sedem_last_error on failure. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sedem/sedem.h"

#define CHECK(call)                                                                        \
    do {                                                                                   \
        sedem_status st_ = (call);                                                         \
        if (st_ != SEDEM_OK) {                                                             \
            fprintf(stderr, "%s failed: %s: %s\n", #call, sedem_status_name(st_),          \
                    sedem_last_error(sim));                                                \
            exit(1);                                                                       \
        }                                                                                  \
    } while (0)

int main(int argc, char **argv) {
    const char *out_path = argc > 1 ? argv[1] : "pile.csv";
    const size_t n = argc > 2 ? (size_t)atol(argv[2]) : 600;
    sedem_sim *sim = NULL;

    sedem_options opt;
    sedem_options_init(&opt);
    opt.effects = SEDEM_EFFECT_VISCOUS_DAMPING | SEDEM_EFFECT_NORMAL_DASHPOT;
    opt.domain_min[0] = -50.0; opt.domain_min[1] = -50.0;
    opt.domain_max[0] = 450.0; opt.domain_max[1] = 2500.0;
    opt.viscous_damping = 2.0e5; /* kg/s per m: settles in tens of model seconds */
    if (sedem_create(&opt, &sim) != SEDEM_OK) {
        fprintf(stderr, "sedem_create: %s\n", sedem_last_error(NULL));
        return 1;
    }

    /* The paper's sediment: 2200 kg/m^3, radii 6.25-15.625 m. */
    sedem_material sand;
    sedem_material_init(&sand);
    sand.normal_stiffness = 1e10;
    sand.shear_stiffness = 2.0 / 7.0 * 1e10;
    sand.friction = 0.5;
    sand.normal_damping_ratio = 0.3;
    int32_t mat;
    CHECK(sedem_add_material(sim, &sand, &mat));

    /* An open box: floor and two walls as one polyline. */
    int32_t box;
    CHECK(sedem_add_body(sim, 0.5, &box));
    const double walls[] = {0.0, 2400.0, 0.0, 0.0, 400.0, 0.0, 400.0, 2400.0};
    CHECK(sedem_add_polyline(sim, box, walls, 4, 0, NULL));

    /* Discs on a loose lattice above the floor. */
    double *xy = malloc(2 * n * sizeof *xy), *r = malloc(n * sizeof *r);
    int32_t *m = malloc(n * sizeof *m);
    unsigned seed = 12345u;
    for (size_t k = 0; k < n; ++k) {
        seed = seed * 1103515245u + 12345u;
        double u = (double)((seed >> 8) & 0xFFFF) / 65535.0;
        r[k] = 6.25 + u * (15.625 - 6.25);
        seed = seed * 1103515245u + 12345u;
        double jitter = ((double)((seed >> 8) & 0xFFFF) / 65535.0 - 0.5) * 8.0; /* break symmetry */
        xy[2 * k] = 20.0 + 33.0 * (double)(k % 11) + jitter;
        xy[2 * k + 1] = 20.0 + 33.0 * (double)(k / 11);
        m[k] = mat;
    }
    CHECK(sedem_add_discs(sim, n, xy, r, m, NULL, NULL));

    double dt;
    CHECK(sedem_get_time_step(sim, &dt));
    printf("sedem %s: %zu discs, dt = %.4g s\n", sedem_version_string(), n, dt);

    sedem_diagnostics d;
    sedem_diagnostics_init(&d);
    for (int block = 1; block <= 12; ++block) {
        CHECK(sedem_advance(sim, 10.0)); /* 10 model seconds per block */
        CHECK(sedem_get_diagnostics(sim, &d));
        double t;
        CHECK(sedem_get_time(sim, &t));
        printf("t = %6.1f s  KE = %.3e J/m  contacts = %llu  max overlap/r = %.4f\n", t,
               d.kinetic_energy, (unsigned long long)(d.contact_count + d.boundary_contact_count),
               d.max_overlap_ratio);
    }

    size_t count, need;
    CHECK(sedem_get_disc_count(sim, &count));
    double *pos = malloc(2 * count * sizeof *pos), *vel = malloc(2 * count * sizeof *vel);
    double *rad = malloc(count * sizeof *rad);
    uint64_t *ids = malloc(count * sizeof *ids);
    CHECK(sedem_get_field(sim, SEDEM_FIELD_POSITION, pos, 2 * count, &need));
    CHECK(sedem_get_field(sim, SEDEM_FIELD_VELOCITY, vel, 2 * count, &need));
    CHECK(sedem_get_field(sim, SEDEM_FIELD_RADIUS, rad, count, &need));
    CHECK(sedem_get_ids(sim, ids, count, &need));

    FILE *f = fopen(out_path, "w");
    if (!f) { perror(out_path); return 1; }
    fprintf(f, "id,x_m,y_m,radius_m,vx_m_per_s,vy_m_per_s\n");
    for (size_t k = 0; k < count; ++k)
        fprintf(f, "%llu,%.6f,%.6f,%.6f,%.6e,%.6e\n", (unsigned long long)ids[k], pos[2 * k],
                pos[2 * k + 1], rad[k], vel[2 * k], vel[2 * k + 1]);
    fclose(f);
    printf("wrote %zu discs to %s\n", count, out_path);

    free(xy); free(r); free(m); free(pos); free(vel); free(rad); free(ids);
    sedem_destroy(sim);
    return 0;
}
