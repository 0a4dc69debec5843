// Stability of velocity Verlet on a single linear contact: stable at omega dt = 1.9, refused
// above the limit 2 / omega_max, and really unstable there when forced.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
// A disc squeezed between two frictionless parallel segments, both overlapping by d0: for
// |x| < d0 the restoring force is -2 K x, omega^2 = 2 K / m, exactly sedem's omega_max.
struct Sandwich {
    Simulation sim{options(0, 0.0)};
    const double kn = 1e7, r = 1.0, d0 = 0.01, x0 = 1e-4;
    double omega;
    Sandwich() {
        sim.add_material(material(kn, 0.0, 0.0));
        const int b = sim.add_body(0.0);
        add_segment(sim, b, -(r - d0), -10, -(r - d0), 10);
        add_segment(sim, b, r - d0, -10, r - d0, 10);
        add_disc(sim, x0, 0.0, r);
        omega = std::sqrt(2 * kn / disc_mass(r));
    }
    double max_amplitude(std::uint64_t steps) {
        double amp = 0;
        for (std::uint64_t k = 0; k < steps; ++k) {
            sim.step(1);
            const double x = sim.particles().size() ? sim.particles().x[0] : INFINITY;
            amp = std::max(amp, std::isfinite(x) ? std::fabs(x) : INFINITY);
            if (amp > 10 * d0) break;
        }
        return amp;
    }
};
}  // namespace

TEST(Stability, LimitIsTwoOverOmegaMax) {
    Sandwich s;
    EXPECT_NEAR(s.sim.time_step_limit(), 2.0 / s.omega, 1e-12 * 2.0 / s.omega);
}

TEST(Stability, StableAtOmegaDt1p9) {
    Sandwich s;
    ASSERT_NO_THROW(s.sim.set_time_step(1.9 / s.omega));
    // Released from rest, Verlet's positions are x0 cos(n theta), cos theta = 1 - (omega dt)^2/2:
    // the amplitude stays x0 (only the velocities are distorted).
    EXPECT_LT(s.max_amplitude(100000), 1.01 * s.x0);
}

TEST(Stability, RefusedAboveTwo) {
    Sandwich s;
    try {
        s.sim.set_time_step(2.05 / s.omega);
        FAIL() << "time step above the limit was accepted";
    } catch (const Error &e) {
        EXPECT_EQ(e.status, SEDEM_ERR_UNSTABLE_TIME_STEP);
        EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
    }
    EXPECT_EQ(s.sim.time_step(), 0.1 * std::sqrt(disc_mass(1.0) / 1e7));  // unchanged: automatic
}

TEST(Stability, ReallyUnstableAboveTwoWhenForced) {
    Sandwich s;
    double amp = 0;
    for (int k = 0; k < 400 && amp < 10 * s.x0; ++k) {
        s.sim.step_unchecked(1, 2.05 / s.omega);
        amp = std::max(amp, std::fabs(s.sim.particles().x[0]));
    }
    EXPECT_GT(amp, 10 * s.x0);
}
