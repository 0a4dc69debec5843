// A disc on an inclined segment: Coulomb stick/slip without rotation, and the rolling/sliding
// transition with rotation (I = m r^2/2: rolls without slip for tan(theta) < 3 mu).
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
// The slope of this file: a normal dashpot (zeta 0.7), K_n 1e8, the body's friction the disc's.
struct InclineSlope : Slope {
    InclineSlope(double theta_deg, double mu, bool rotation)
        : Slope(theta_deg * M_PI / 180, effect::normal_dashpot | (rotation ? effect::rotation : 0u),
                material(1e8, 1e8 * 2 / 7, mu, 0.7), mu) {}
};
}  // namespace

TEST(Incline, NonRotatingDiscSticksBelowFrictionAngle) {
    InclineSlope sl(20.0, 0.5, false);  // tan 20 = 0.36 < 0.5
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
    InclineSlope sl(35.0, mu, false);  // tan 35 = 0.70 > 0.5
    const double a = sl.acceleration(0.5, 4.0);
    const double expected = 9.81 * (std::sin(sl.theta) - mu * std::cos(sl.theta));
    EXPECT_NEAR(a, expected, 5e-3 * expected);  // stated tolerance 0.5%
}

TEST(Incline, RotatingDiscRollsWithoutSlipBelowThreeMu) {
    const double mu = 0.3;
    InclineSlope sl(35.0, mu, true);  // tan 35 = 0.70 < 3 mu = 0.9: rolls
    const double a = sl.acceleration(0.5, 4.0);
    const double expected = 2.0 / 3.0 * 9.81 * std::sin(sl.theta);
    EXPECT_NEAR(a, expected, 5e-3 * expected);
    // Rolling: the contact point is at rest, omega r = v.
    EXPECT_NEAR(sl.sim.particles().omega[0] * sl.r, sl.v_down(), 5e-3 * sl.v_down());
}

TEST(Incline, RotatingDiscSlidesAboveThreeMu) {
    const double mu = 0.2;
    InclineSlope sl(35.0, mu, true);  // tan 35 = 0.70 > 3 mu = 0.6: slips while rolling
    sl.sim.advance(0.5);
    const double v1 = sl.v_down(), w1 = sl.sim.particles().omega[0];
    const double T = 4.0;
    sl.sim.advance(T);
    const double a = (sl.v_down() - v1) / T, alpha = (sl.sim.particles().omega[0] - w1) / T;
    const double g = 9.81, c = std::cos(sl.theta);
    EXPECT_NEAR(a, g * (std::sin(sl.theta) - mu * c), 5e-3 * g * (std::sin(sl.theta) - mu * c));
    EXPECT_NEAR(alpha, 2 * mu * g * c / sl.r, 5e-3 * 2 * mu * g * c / sl.r);
}
