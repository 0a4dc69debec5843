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

// A disc of radius 1 m touching a 4 km segment tilted by theta (rad) 50 m up it, on a body of
// friction body_mu (and rolling friction body_mu_r), in a simulator of the given effects and one
// material.
struct Slope {
    Simulation sim;
    double theta;
    double r = 1.0;
    Slope(double theta_rad, std::uint32_t effects, const Material &m, double body_mu, double body_mu_r = 0.0)
        : sim(options(effects)), theta(theta_rad) {
        sim.add_material(m);
        const int b = sim.add_body(body_mu);
        if (body_mu_r > 0) sim.set_body_rolling_friction(b, body_mu_r);
        const double L = 4000.0;
        add_segment(sim, b, 0, 0, L * std::cos(theta), L * std::sin(theta));
        // Touching the slope 50 m up it: centre = contact point + r n, n = (-sin, cos).
        const double s0 = 50.0;
        add_disc(sim, s0 * std::cos(theta) - r * std::sin(theta), s0 * std::sin(theta) + r * std::cos(theta), r);
    }
    // Velocity down the slope (m/s).
    double v_down() const {
        const auto &p = sim.particles();
        return -(p.vx[0] * std::cos(theta) + p.vy[0] * std::sin(theta));
    }
    double s_up() const {
        const auto &p = sim.particles();
        return p.x[0] * std::cos(theta) + p.y[0] * std::sin(theta);
    }
    // Mean acceleration down the slope over [t, t + T], after a settling transient.
    double acceleration(double t_settle, double T) {
        sim.advance(t_settle);
        const double v1 = v_down();
        sim.advance(T);
        return (v_down() - v1) / T;
    }
};

// Total mechanical energy: kinetic + elastic + gravitational (J/m).
inline double mechanical_energy(const Simulation &s) {
    const Diagnostics d = s.diagnostics();
    return d.kinetic + d.elastic + d.gravitational;
}

}  // namespace sedem::test
