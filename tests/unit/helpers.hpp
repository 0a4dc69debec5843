// Small builders shared by the C++ tests.
#pragma once
#include <cmath>
#include <vector>

#include "core/simulation.hpp"

namespace sedem::test {

inline SimulationOptions options(std::uint32_t effects, double gy = -9.81, double nu = 0.0) {
    SimulationOptions o;
    o.effects = effects;
    o.gravity[0] = 0.0;
    o.gravity[1] = gy;
    o.viscous_damping = nu;
    o.threads = 1;
    return o;
}

inline Material material(double kn, double ks, double mu, double zeta = 0.0, double density = 2200.0) {
    Material m;
    m.density = density;
    m.normal_stiffness = kn;
    m.shear_stiffness = ks;
    m.friction = mu;
    m.normal_damping_ratio = zeta;
    return m;
}

inline std::uint64_t add_disc(Simulation &s, double x, double y, double r, int mat = 0, double vx = 0.0,
                              double vy = 0.0) {
    const double xy[2] = {x, y}, v[2] = {vx, vy};
    const std::int32_t m = mat;
    std::uint64_t id;
    s.add_discs(1, xy, &r, &m, v, &id);
    return id;
}

inline int add_segment(Simulation &s, int body, double x0, double y0, double x1, double y1) {
    const double xy[4] = {x0, y0, x1, y1};
    return s.add_polyline(body, xy, 2, false);
}

inline double disc_mass(double r, double density = 2200.0) { return density * M_PI * r * r; }

// Total mechanical energy: kinetic + elastic + gravitational (J/m).
inline double mechanical_energy(const Simulation &s) {
    const Diagnostics d = s.diagnostics();
    return d.kinetic + d.elastic + d.gravitational;
}

}  // namespace sedem::test
