// Rolling resistance (physics/rolling_resistance.hpp) against the statics and dynamics of one disc
// on a rigid boundary, where the rolling radius is the disc's r and the torque cap mu_r r F_n:
//  - on a slope of friction mu >= tan(theta) a disc stays put while tan(theta) <= mu_r (the
//    friction force m g sin(theta) at lever arm r needs a rolling torque of m g sin(theta) r) and
//    above it rolls at a = 2/3 g (sin(theta) - mu_r cos(theta)) (the cap's torque is constant);
//  - launched sliding at v0 on a flat floor, it slides until v = omega r at
//    t1 = v0 / (g (3 mu - 2 mu_r)), then rolls at a deceleration 2/3 mu_r g, and stops after
//    d = v0 t1 - mu g t1^2 / 2 + 3 v1^2 / (4 mu_r g), v1 = v0 - mu g t1.
// Contacts between discs are checked by what the law conserves: a free pair's angular momentum.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/error.hpp"
#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
constexpr std::uint32_t kRolling = effect::rotation | effect::rolling_resistance | effect::normal_dashpot;

Material rolling_material(double mu, double mu_r, double kn = 1e9) {
    Material m = material(kn, kn * 2 / 7, mu, 0.7);
    m.rolling_friction = mu_r;
    return m;
}

// Disc and body with the same friction and rolling friction.
struct RollingSlope : Slope {
    RollingSlope(double theta_rad, double mu, double mu_r)
        : Slope(theta_rad, kRolling, rolling_material(mu, mu_r), mu, mu_r) {}
};
}  // namespace

TEST(Rolling, EffectNeedsRotation) {
    EXPECT_THROW(Simulation(options(effect::rolling_resistance)), Error);
    Simulation plain(options(effect::rotation));
    EXPECT_THROW(plain.add_material(rolling_material(0.5, 0.1)), Error);  // rolling friction needs the effect
    const int b = plain.add_body(0.5);
    EXPECT_THROW(plain.set_body_rolling_friction(b, 0.1), Error);
    Simulation s(options(kRolling));
    EXPECT_THROW(s.add_material(rolling_material(0.5, -0.1)), Error);
    Material bad = rolling_material(0.5, 0.1);
    bad.rolling_damping_ratio = 1.0;
    EXPECT_THROW(s.add_material(bad), Error);
    const int b2 = s.add_body(0.5);
    EXPECT_THROW(s.set_body_rolling_friction(b2, NAN), Error);
    EXPECT_THROW(s.set_body_rolling_friction(b2 + 1, 0.1), Error);
}

TEST(Rolling, DiscStaysPutBelowTheRollingFrictionAngle) {
    const double mu_r = 0.2;
    RollingSlope sl(std::atan(0.85 * mu_r), 0.8, mu_r);
    sl.sim.advance(1.0);  // the springs load
    const double s0 = sl.s_up();
    for (int k = 0; k < 10; ++k) {
        sl.sim.advance(1.0);
        // Held by the springs: no creep beyond their elastic range (the tangential spring's
        // F / K_s ~ 3e-5 m and the rolling spring's M / k_r times r ~ 1e-3 m at this stiffness).
        EXPECT_LT(std::fabs(sl.s_up() - s0), 2e-3) << "after " << k + 2 << " s";
    }
    EXPECT_LT(std::fabs(sl.v_down()), 1e-3);
    std::printf("tan(theta) = 0.85 mu_r: moved %.2e m in 10 s\n", std::fabs(sl.s_up() - s0));
}

TEST(Rolling, DiscRollsAboveTheRollingFrictionAngleAtTheAnalyticRate) {
    const double mu_r = 0.2;
    for (const double ratio : {1.25, 2.0}) {
        RollingSlope sl(std::atan(ratio * mu_r), 0.8, mu_r);
        sl.sim.advance(0.5);
        const double v1 = sl.v_down();
        const double T = 4.0;
        sl.sim.advance(T);
        const double a = (sl.v_down() - v1) / T;
        const double expected = 2.0 / 3.0 * 9.81 * (std::sin(sl.theta) - mu_r * std::cos(sl.theta));
        std::printf("tan(theta) = %.2f mu_r: a = %.6f m/s^2, analytic %.6f\n", ratio, a, expected);
        EXPECT_NEAR(a, expected, 5e-3 * expected) << "tan(theta) = " << ratio << " mu_r";  // 0.5%
        // It rolls without slip: omega r = v.
        EXPECT_NEAR(sl.sim.particles().omega[0] * sl.r, sl.v_down(), 5e-3 * sl.v_down());
    }
}

TEST(Rolling, DiscLaunchedOnAFloorStopsAtTheAnalyticDistance) {
    const double mu = 0.5, g = 9.81, v0 = 2.0, r = 1.0;
    for (const double mu_r : {0.05, 0.1, 0.2}) {
        Simulation sim(options(kRolling));
        sim.add_material(rolling_material(mu, mu_r));
        const int b = sim.add_body(mu);
        sim.set_body_rolling_friction(b, mu_r);
        add_segment(sim, b, -100, 0, 100, 0);
        // Resting on the floor at its static overlap m g / K_n, so it does not bounce.
        const double overlap = disc_mass(r) * g / 1e9;
        add_disc(sim, 0.0, r - overlap, r, 0, v0, 0.0);
        const double t1 = v0 / (g * (3 * mu - 2 * mu_r)), v1 = v0 - mu * g * t1;
        const double d = v0 * t1 - 0.5 * mu * g * t1 * t1 + 3 * v1 * v1 / (4 * mu_r * g);
        const double t_stop = t1 + v1 / (2.0 / 3.0 * mu_r * g);
        sim.advance(t_stop + 2.0);
        const auto &p = sim.particles();
        std::printf("mu_r %.2f: stopped at %.5f m, analytic %.5f m\n", mu_r, p.x[0], d);
        // 2%: once sliding stops, the tangential spring (undamped) rings at the step from mu F_n
        // to the rolling friction force and slips at its peaks, which takes a little more energy
        // than the analysis (0.2-0.8% here).
        EXPECT_NEAR(p.x[0], d, 2e-2 * d) << "mu_r " << mu_r;
        EXPECT_LT(std::fabs(p.vx[0]), 1e-3 * v0) << "mu_r " << mu_r;
    }
}

TEST(Rolling, PairContactsConserveAngularMomentumAndAccountForTheirWork) {
    // In zero gravity a disc thrown off-centre at two touching discs sets them spinning against
    // each other: the rolling torques act in equal and opposite pairs, so the discs' angular
    // momentum (orbital + spin) stays where it was, and with energy tracking the work of every
    // contact (slip, dashpots, rolling at the cap and the rolling dashpot) closes the energy
    // balance.
    Simulation sim(options(kRolling | effect::energy_tracking, 0.0));
    sim.add_material(rolling_material(0.5, 0.3));
    const double r = 1.0;
    add_disc(sim, 0.0, 0.0, r);
    add_disc(sim, 2 * r, 0.0, r);
    add_disc(sim, -3 * r, 0.9 * r, r, 0, 5.0, 0.0);
    auto L = [&] {
        const auto &p = sim.particles();
        double l = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            l += p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) + p.omega[i] / p.inv_inertia[i];
        return l;
    };
    const double L0 = L();
    const Diagnostics d0 = sim.diagnostics();
    sim.advance(5.0);
    const Diagnostics d1 = sim.diagnostics();
    const double scale = disc_mass(r) * 5.0 * 3 * r;  // momentum x lever of the thrown disc
    std::printf("angular momentum change %.2e of %.2e; dissipated %.3e of kinetic %.3e; balance %.2e\n", L() - L0, scale,
                d1.dissipated, d0.kinetic, (d1.kinetic + d1.elastic + d1.dissipated) / (d0.kinetic + d0.elastic) - 1);
    EXPECT_NEAR(L(), L0, 1e-10 * scale);
    EXPECT_GT(d1.dissipated, 0.05 * d0.kinetic);  // the collision did work in the contacts
    const double e0 = d0.kinetic + d0.elastic, e1 = d1.kinetic + d1.elastic + d1.dissipated;
    EXPECT_NEAR(e1, e0, 1e-2 * e0);
    // Something spins: the rolling springs were loaded.
    double spin = 0;
    for (double w : sim.particles().omega) spin += std::fabs(w);
    EXPECT_GT(spin, 0.0);
}
