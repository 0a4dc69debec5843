// Free fall, a disc at rest on a floor, energy conservation without damping, second-order
// convergence of velocity Verlet, and the dissipated-energy balance.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <random>

#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

// Velocity Verlet integrates a constant force exactly: y = y0 + v0 t - g t^2 / 2.
TEST(Analytic, FreeFallMatchesExactSolution) {
    Simulation s(options(0));
    s.add_material(material(1e8, 1e8 * 2 / 7, 0.5));
    const double y0 = 100.0, v0 = 7.5, g = 9.81;
    add_disc(s, 0.0, y0, 1.0, 0, 0.0, v0);
    s.set_time_step(1e-3);
    for (int block = 0; block < 5; ++block) {
        s.step(1000);
        const double t = s.time();
        const double exact_y = y0 + v0 * t - 0.5 * g * t * t;
        const double exact_v = v0 - g * t;
        // Tolerance: rounding only (1e-12 relative to the height scale).
        EXPECT_NEAR(s.particles().y[0], exact_y, 1e-12 * y0 * (block + 1));
        EXPECT_NEAR(s.particles().vy[0], exact_v, 1e-12 * std::fabs(v0) * (block + 1) * 10);
        EXPECT_DOUBLE_EQ(s.particles().x[0], 0.0);
    }
}

// At rest on a floor the normal spring carries the weight: overlap = m g / K_n.
TEST(Analytic, RestingDiscOverlapIsWeightOverStiffness) {
    Simulation s(options(effect::normal_dashpot));
    const double kn = 1e7, r = 1.0;
    s.add_material(material(kn, kn * 2 / 7, 0.5, 0.7));
    const int floor = s.add_body(0.5);
    add_segment(s, floor, -10, 0, 10, 0);
    add_disc(s, 0.0, r, r);  // just touching
    s.step(20000);
    const double expected = disc_mass(r) * 9.81 / kn;
    const double overlap = r - s.particles().y[0];
    EXPECT_NEAR(overlap, expected, 1e-6 * expected);
    EXPECT_NEAR(s.diagnostics().max_overlap_ratio, expected / r, 1e-6 * expected / r);
    EXPECT_EQ(s.diagnostics().boundary_contacts, 1u);
}

// A frictionless, undamped gas of discs bouncing in a box under gravity: velocity Verlet is
// symplectic, so total energy fluctuates at O(dt^2) but does not drift, over 1e5 steps.
namespace {
struct EnergyRun {
    double fluctuation, drift;
};
EnergyRun undamped_gas(double safety, std::uint64_t steps, unsigned seed) {
    SimulationOptions o = options(0);
    o.time_step_safety = safety;
    Simulation s(o);
    s.add_material(material(1e7, 0.0, 0.0));
    const int box = s.add_body(0.0);
    const double walls[] = {0, 60, 0, 0, 40, 0, 40, 60, 0, 60};
    s.add_polyline(box, walls, 5, false);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 24; ++k) add_disc(s, 5 + 5 * (k % 6), 5 + 6 * (k / 6), 1.0 + 0.3 * u(rng), 0, 5 * u(rng), 5 * u(rng));
    const double e0 = mechanical_energy(s);
    double emin = e0, emax = e0, first = 0, last = 0;
    const int blocks = 100;
    for (int b = 0; b < blocks; ++b) {
        s.step(steps / blocks);
        const double e = mechanical_energy(s);
        emin = std::min(emin, e);
        emax = std::max(emax, e);
        if (b < 10) first += e / 10;
        if (b >= blocks - 10) last += e / 10;
    }
    EXPECT_EQ(s.disc_count(), 24u);
    EXPECT_GT(s.diagnostics().rebuilds, 10u);  // the lists really were rebuilt during the run
    return {(emax - emin) / std::fabs(e0), std::fabs(last - first) / std::fabs(e0)};
}
}  // namespace

TEST(Analytic, UndampedEnergyDriftBounded) {
    // The gas is chaotic, so one gas's figures are one draw: the largest energy excursion depends
    // on whether a sample falls inside a collision, and a change in the rounding of the force sums
    // alone moved one gas's fluctuation between 2.6e-3 and 6.9e-3. The claims are therefore made
    // on the mean over four gases (seeds 3-6).
    // Stated tolerances at the default dt: mean fluctuation < 6e-3 of E0 and the mean drift (mean
    // of the last 10% minus the first 10%) stays inside it; halving dt shrinks the mean
    // fluctuation at least 2.5-fold (O(dt^2) gives 4, first order 2) and the drift with it, so
    // the drift is integration error, not a secular leak.
    EnergyRun a{0, 0}, b{0, 0};
    const unsigned seeds[] = {3, 4, 5, 6};
    for (unsigned seed : seeds) {
        const EnergyRun ra = undamped_gas(0.1, 100000, seed), rb = undamped_gas(0.05, 200000, seed);
        std::printf("undamped gas %u: fluctuation %.3g (dt) %.3g (dt/2), drift %.3g, %.3g of E0\n", seed,
                    ra.fluctuation, rb.fluctuation, ra.drift, rb.drift);
        a.fluctuation += ra.fluctuation / 4; a.drift += ra.drift / 4;
        b.fluctuation += rb.fluctuation / 4; b.drift += rb.drift / 4;
    }
    std::printf("mean: fluctuation %.3g (dt) %.3g (dt/2), drift %.3g, %.3g\n", a.fluctuation, b.fluctuation,
                a.drift, b.drift);
    EXPECT_LT(a.fluctuation, 6e-3);
    EXPECT_LT(a.drift, a.fluctuation);
    EXPECT_LT(b.fluctuation, a.fluctuation / 2.5);
    EXPECT_LT(b.drift, a.fluctuation / 2.5);
}

namespace {
// Disc pressed into a floor, released from rest: y(t) = y_eq + A cos(omega t) while in contact.
double oscillator_error(double dt, double t_end) {
    Simulation s(options(0));
    const double kn = 1e7, r = 1.0, m = disc_mass(r), g = 9.81;
    s.add_material(material(kn, 0.0, 0.0));
    const int floor = s.add_body(0.0);
    add_segment(s, floor, -10, 0, 10, 0);
    const double y_eq = r - m * g / kn, A = -0.5 * m * g / kn;  // stays in contact
    add_disc(s, 0.0, y_eq + A, r);
    s.set_time_step(dt);
    s.advance(t_end);
    const double omega = std::sqrt(kn / m);
    return std::fabs(s.particles().y[0] - (y_eq + A * std::cos(omega * t_end)));
}
}  // namespace

TEST(Analytic, VelocityVerletConvergesAtSecondOrder) {
    const double m = disc_mass(1.0), omega = std::sqrt(1e7 / m), period = 2 * M_PI / omega;
    const double t_end = 3.3 * period;
    const double e1 = oscillator_error(period / 40, t_end);
    const double e2 = oscillator_error(period / 80, t_end);
    const double e3 = oscillator_error(period / 160, t_end);
    // Halving dt divides the error by 4 for a second-order method (stated band 3.6-4.4).
    EXPECT_GT(e1 / e2, 3.6);
    EXPECT_LT(e1 / e2, 4.4);
    EXPECT_GT(e2 / e3, 3.6);
    EXPECT_LT(e2 / e3, 4.4);
}

// With dissipation tracking on, kinetic + elastic + gravitational + dissipated energy is
// constant (no moving boundaries do work) while a frictional, damped pile settles.
TEST(Analytic, DissipatedEnergyClosesTheBalance) {
    Simulation s(options(effect::normal_dashpot | effect::viscous_damping | effect::energy_tracking | effect::rotation,
                         -9.81, 500.0));
    s.add_material(material(1e7, 1e7 * 2 / 7, 0.5, 0.3));
    const int box = s.add_body(0.4);
    const double walls[] = {0, 200, 0, 0, 40, 0, 40, 200};
    s.add_polyline(box, walls, 4, false);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 150; ++k) add_disc(s, 3 + 3.4 * (k % 10) + u(rng), 3 + 3.4 * (k / 10), 0.8 + 0.6 * u(rng));
    const double e0 = mechanical_energy(s);
    s.advance(20.0);
    const Diagnostics d = s.diagnostics();
    ASSERT_TRUE(d.dissipation_tracked);
    const double released = e0 - (d.kinetic + d.elastic + d.gravitational);
    ASSERT_GT(released, 0.0);
    // Stated tolerance: the balance closes to 1% of the energy released.
    EXPECT_NEAR(d.dissipated, released, 0.01 * released);
}

// step(0) advances nothing but evaluates the forces of the current state.
TEST(Analytic, ZeroStepsEvaluatesCurrentForces) {
    Simulation s(options(0));
    const double kn = 1e7, r = 1.0, delta = 0.01;
    s.add_material(material(kn, 2e6, 0.5));
    const int floor = s.add_body(0.5);
    add_segment(s, floor, -10, 0, 10, 0);
    add_disc(s, 0.0, r - delta, r);
    EXPECT_EQ(s.particles().fy[0], 0.0);                  // forces not evaluated yet
    EXPECT_EQ(s.diagnostics().boundary_contacts, 1u);   // but diagnostics see the contact
    s.step(0);
    EXPECT_EQ(s.time(), 0.0);
    EXPECT_EQ(s.step_count(), 0u);
    EXPECT_EQ(s.diagnostics().boundary_contacts, 1u);
    EXPECT_NEAR(s.particles().fy[0], kn * delta - disc_mass(r) * 9.81, 1e-9 * kn * delta);
    EXPECT_EQ(s.particles().y[0], r - delta);
}
