// A disc on an inclined segment: Coulomb stick/slip without rotation, and the rolling/sliding
// transition with rotation (I = m r^2/2: rolls without slip for tan(theta) < 3 mu).
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
struct Slope {
    Simulation sim;
    double theta;
    double r = 1.0;
    Slope(double theta_deg, double mu, bool rotation)
        : sim(options(effect::normal_dashpot | (rotation ? effect::rotation : 0u))), theta(theta_deg * M_PI / 180) {
        sim.add_material(material(1e8, 1e8 * 2 / 7, mu, 0.7));
        const int b = sim.add_body(mu);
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
}  // namespace

TEST(Incline, NonRotatingDiscSticksBelowFrictionAngle) {
    Slope sl(20.0, 0.5, false);  // tan 20 = 0.36 < 0.5
    const double s0 = sl.s_up();
    // Only elastic creep of the tangential spring, F_t / K_s = m g sin(theta) / K_s, which
    // oscillates (no tangential damping) but never accumulates.
    const double creep = disc_mass(1.0) * 9.81 * std::sin(sl.theta) / (1e8 * 2 / 7);
    for (int k = 0; k < 10; ++k) {
        sl.sim.advance(1.0);
        EXPECT_LT(std::fabs(sl.s_up() - s0), 2.5 * creep) << "after " << k + 1 << " s";
    }
}

TEST(Incline, NonRotatingDiscSlidesAboveFrictionAngle) {
    const double mu = 0.5;
    Slope sl(35.0, mu, false);  // tan 35 = 0.70 > 0.5
    const double a = sl.acceleration(0.5, 4.0);
    const double expected = 9.81 * (std::sin(sl.theta) - mu * std::cos(sl.theta));
    EXPECT_NEAR(a, expected, 5e-3 * expected);  // stated tolerance 0.5%
}

TEST(Incline, RotatingDiscRollsWithoutSlipBelowThreeMu) {
    const double mu = 0.3;
    Slope sl(35.0, mu, true);  // tan 35 = 0.70 < 3 mu = 0.9: rolls
    const double a = sl.acceleration(0.5, 4.0);
    const double expected = 2.0 / 3.0 * 9.81 * std::sin(sl.theta);
    EXPECT_NEAR(a, expected, 5e-3 * expected);
    // Rolling: the contact point is at rest, omega r = v.
    EXPECT_NEAR(sl.sim.particles().omega[0] * sl.r, sl.v_down(), 5e-3 * sl.v_down());
}

TEST(Incline, RotatingDiscSlidesAboveThreeMu) {
    const double mu = 0.2;
    Slope sl(35.0, mu, true);  // tan 35 = 0.70 > 3 mu = 0.6: slips while rolling
    sl.sim.advance(0.5);
    const double v1 = sl.v_down(), w1 = sl.sim.particles().omega[0];
    const double T = 4.0;
    sl.sim.advance(T);
    const double a = (sl.v_down() - v1) / T, alpha = (sl.sim.particles().omega[0] - w1) / T;
    const double g = 9.81, c = std::cos(sl.theta);
    EXPECT_NEAR(a, g * (std::sin(sl.theta) - mu * c), 5e-3 * g * (std::sin(sl.theta) - mu * c));
    EXPECT_NEAR(alpha, 2 * mu * g * c / sl.r, 5e-3 * 2 * mu * g * c / sl.r);
}
