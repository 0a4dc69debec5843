// Head-on collisions against the analytic linear spring-dashpot solution, and conservation of
// linear and angular momentum.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
struct Outcome {
    double restitution, duration;
};

// Two equal discs approach head-on at relative speed 2 v. The contact ends when the overlap is
// back to zero (the rule sedem implements); contact start and end are located by linear
// interpolation of the gap between steps.
Outcome collide(double zeta, double steps_per_period) {
    Simulation s(options(effect::normal_dashpot, 0.0));
    const double kn = 1e7, r = 1.0, v = 2.0;
    s.add_material(material(kn, 0.0, 0.0, zeta));
    add_disc(s, -1.5, 0.0, r, 0, v, 0.0);
    add_disc(s, 1.5, 0.0, r, 0, -v, 0.0);
    const double m_eff = disc_mass(r) / 2, omega0 = std::sqrt(kn / m_eff);
    s.set_time_step(2 * M_PI / omega0 / steps_per_period);
    auto gap = [&] {
        const auto &p = s.particles();
        const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
        return (p.x[b] - p.x[a]) - 2 * r;
    };
    double t_start = -1, t_end = -1, prev_gap = gap(), prev_t = 0;
    while (t_end < 0 && s.time() < 10.0) {
        s.step(1);
        const double g = gap(), t = s.time();
        if (t_start < 0 && g < 0) t_start = prev_t + (t - prev_t) * prev_gap / (prev_gap - g);
        if (t_start >= 0 && g >= 0 && prev_gap < 0) t_end = prev_t + (t - prev_t) * (-prev_gap) / (g - prev_gap);
        prev_gap = g;
        prev_t = t;
    }
    s.step(5);  // well apart: velocities are final
    const auto &p = s.particles();
    const double rel = std::fabs(p.vx[0] - p.vx[1]);
    return {rel / (2 * v), t_end - t_start};
}

double analytic_restitution(double z) { return std::exp(-z * M_PI / std::sqrt(1 - z * z)); }
double analytic_duration(double z) {
    const double omega0 = std::sqrt(1e7 / (disc_mass(1.0) / 2));
    return M_PI / (omega0 * std::sqrt(1 - z * z));
}
}  // namespace

class Restitution : public ::testing::TestWithParam<double> {};

// Without a dashpot the normal force is continuous and the restitution error falls at second
// order. With one, the dashpot force jumps at contact start (c v0) and end (c v_end), and those
// instants fall inside a step, so the error is first order with a phase that depends on dt:
// the test holds it to the bound |e - e_exact| <= zeta omega0 dt (1 + e) + (omega0 dt)^2, which
// falls with dt, and to 0.2% absolute at 400 steps per period. The contact duration (crossings
// located by interpolating the gap) is held to one time step.
TEST_P(Restitution, MatchesLinearSpringDashpotWithinADtBound) {
    const double z = GetParam();
    const double e_exact = analytic_restitution(z), t_exact = analytic_duration(z);
    const double omega0 = std::sqrt(1e7 / (disc_mass(1.0) / 2));
    double prev = INFINITY;
    for (double spp : {25.0, 50.0, 100.0, 200.0, 400.0}) {
        const double dt = 2 * M_PI / omega0 / spp, wdt = omega0 * dt;
        const Outcome o = collide(z, spp);
        const double e_err = std::fabs(o.restitution - e_exact);
        const double bound = z * wdt * (1 + e_exact) + wdt * wdt;
        EXPECT_LT(e_err, bound) << "zeta " << z << " steps/period " << spp;
        EXPECT_LT(std::fabs(o.duration - t_exact), dt) << "zeta " << z << " steps/period " << spp;
        if (z == 0.0) {  // continuous force: monotone, fast convergence
            EXPECT_LT(e_err, prev) << "steps/period " << spp;
            prev = e_err;
        }
        if (spp == 400.0) EXPECT_LT(e_err, 2e-3) << "zeta " << z;
    }
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, Restitution, ::testing::Values(0.0, 0.05, 0.2, 0.5, 0.8));

// Pair forces are equal and opposite and torques are balanced about the contact line, so linear
// and angular momentum (orbital + spin) are conserved to rounding in frictional, rotating
// oblique collisions.
TEST(Collision, MomentumAndAngularMomentumConserved) {
    Simulation s(options(effect::rotation | effect::normal_dashpot, 0.0));
    s.add_material(material(1e7, 1e7 * 2 / 7, 0.6, 0.2));
    s.add_material(material(3e7, 1e7, 0.3, 0.1, 2600));
    add_disc(s, -2.0, 0.3, 1.0, 0, 3.0, 0.5);
    add_disc(s, 2.0, -0.4, 1.6, 1, -2.0, 0.0);
    add_disc(s, 0.0, 3.5, 0.7, 0, 0.0, -3.0);
    auto totals = [&](double &px, double &py, double &L) {
        const auto &p = s.particles();
        px = py = L = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            px += p.mass[i] * p.vx[i];
            py += p.mass[i] * p.vy[i];
            L += p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) + p.omega[i] / p.inv_inertia[i];
        }
    };
    double px0, py0, L0;
    totals(px0, py0, L0);
    s.step(20000);
    const Diagnostics d = s.diagnostics();
    (void)d;
    double px, py, L;
    totals(px, py, L);
    const double pscale = disc_mass(1.6) * 3.0;
    EXPECT_NEAR(px, px0, 1e-12 * pscale);
    EXPECT_NEAR(py, py0, 1e-12 * pscale);
    EXPECT_NEAR(L, L0, 1e-11 * pscale * 4.0);
    // The collisions did happen and spun the discs up.
    double spin = 0;
    for (double w : s.particles().omega) spin += std::fabs(w);
    EXPECT_GT(spin, 0.05);
}
