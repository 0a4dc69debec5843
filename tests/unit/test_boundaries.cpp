// Rigid boundaries: no tunnelling through a thin segment, shared polyline vertices felt once,
// motion transmitted through contacts, rotation about a pivot, and the mixing rule.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

// A fast disc hits a thin segment so hard that its centre crosses the segment line (overlap
// v / omega > r). The contact keeps the side it began on, so the disc bounces back.
TEST(Boundaries, FastImpactDoesNotTunnel) {
    // The last case uses a tiny skin, so the lists are rebuilt every step while the centre is
    // beyond the candidate range: the live contact must survive those rebuilds.
    for (double v : {100.0, 200.0, 300.0, 301.0}) {
        SimulationOptions o = options(0, 0.0);
        if (v == 301.0) o.neighbour_skin = 0.02;
        Simulation s(o);
        const double kn = 1e8, r = 1.0;
        s.add_material(material(kn, 0.0, 0.0));
        const int b = s.add_body(0.0);
        add_segment(s, b, -50, 0, 50, 0);
        add_disc(s, 0.0, 3.0, r, 0, 0.0, -v);
        const double max_overlap = v / std::sqrt(kn / disc_mass(r));
        s.advance(0.2);
        ASSERT_EQ(s.disc_count(), 1u);
        EXPECT_GT(s.particles().y[0], r) << "v " << v << " m/s, peak overlap " << max_overlap << " m";
        EXPECT_GT(s.particles().vy[0], 0.99 * v) << "v " << v;  // elastic bounce
        if (v >= 200.0) EXPECT_GT(max_overlap, r);  // the centre really crossed the line
    }
}

// A disc resting on the vertex shared by two segments of one polyline feels one contact:
// overlap m g / K_n, not half of it.
TEST(Boundaries, SharedVertexFeltOnce) {
    for (double apex : {0.0, 30.0}) {  // collinear pair, and a roof with 30 degree flanks
        Simulation s(options(effect::normal_dashpot));
        const double kn = 1e7, r = 1.0;
        s.add_material(material(kn, 2e6, 0.5, 0.7));
        const int b = s.add_body(0.5);
        const double t = apex * M_PI / 180;
        const double xy[] = {-10 * std::cos(t), -10 * std::sin(t), 0, 0, 10 * std::cos(t), -10 * std::sin(t)};
        s.add_polyline(b, xy, 3, false);
        add_disc(s, 0.0, r, r);
        s.advance(3.0);
        const double overlap = r - s.particles().y[0];
        const double expected = disc_mass(r) * 9.81 / kn;
        EXPECT_NEAR(overlap, expected, 1e-3 * expected) << "apex " << apex;
        EXPECT_EQ(s.diagnostics().boundary_contacts, 1u) << "apex " << apex;
    }
}

// The same when the two segments are separate polylines of one body joined head to tail, in
// either order of adding them.
TEST(Boundaries, PolylinesJoinedHeadToTailShareTheirVertex) {
    for (int order : {0, 1}) {
        Simulation s(options(effect::normal_dashpot));
        const double kn = 1e7, r = 1.0;
        s.add_material(material(kn, 2e6, 0.5, 0.7));
        const int b = s.add_body(0.5);
        const double left[] = {-10, 0, 0, 0}, right[] = {0, 0, 10, 0};
        s.add_polyline(b, order == 0 ? left : right, 2, false);
        s.add_polyline(b, order == 0 ? right : left, 2, false);
        add_disc(s, 0.0, r, r);
        s.advance(3.0);
        const double overlap = r - s.particles().y[0];
        const double expected = disc_mass(r) * 9.81 / kn;
        EXPECT_NEAR(overlap, expected, 1e-3 * expected) << "order " << order;
        EXPECT_EQ(s.diagnostics().boundary_contacts, 1u) << "order " << order;
    }
}

// A disc in a concave corner touches both segments.
TEST(Boundaries, ConcaveCornerTouchesBoth) {
    Simulation s(options(effect::normal_dashpot));
    s.add_material(material(1e7, 2e6, 0.5, 0.7));
    const int b = s.add_body(0.5);
    const double xy[] = {-10, 10, 0, 0, 10, 10};  // a V
    s.add_polyline(b, xy, 3, false);
    add_disc(s, 0.0, std::sqrt(2.0) + 0.5, 1.0);
    s.advance(3.0);
    EXPECT_EQ(s.diagnostics().boundary_contacts, 2u);
    EXPECT_NEAR(s.particles().x[0], 0.0, 1e-9);
}

// Motion is transmitted by contacts only: a frictional floor translating at V drags a resting
// disc up to V; a frictionless one does not move it.
TEST(Boundaries, MovingFloorDragsThroughFriction) {
    for (double mu : {0.5, 0.0}) {
        Simulation s(options(effect::body_motion | effect::normal_dashpot));
        s.add_material(material(1e7, 2e6, 0.5, 0.7));
        const int b = s.add_body(mu);
        add_segment(s, b, -1000, 0, 1000, 0);
        add_disc(s, 0.0, 1.0 - disc_mass(1.0) * 9.81 / 1e7, 1.0);
        s.advance(1.0);
        const double V = 0.5, v[2] = {V, 0.0}, pivot[2] = {0.0, 0.0};
        s.set_body_motion(b, v[0], v[1], 0.0, pivot[0], pivot[1]);
        s.advance(5.0);
        const double x1 = s.particles().x[0];
        s.advance(10.0);
        // Mean velocity over 10 s (the undamped tangential spring keeps a small oscillation).
        const double mean_v = (s.particles().x[0] - x1) / 10.0;
        if (mu > 0) {
            EXPECT_NEAR(mean_v, V, 1e-2 * V);
        } else {
            // Only rounding moves it: the contact point on the 2 km floor is exact to ~eps L
            // (4e-13 m), which tilts the normal by ~4e-13 rad, a sideways acceleration of at most
            // ~g 4e-13 = 4e-12 m/s^2: over 15 s well under 1e-10 m/s.
            EXPECT_NEAR(mean_v, 0.0, 1e-10);
        }
        EXPECT_NEAR(s.segments().ax[0], -1000 + V * 15.0, 1e-9 * 1000);
    }
}

// Rotation about a pivot places segments exactly (no accumulated drift).
TEST(Boundaries, RotationAboutPivot) {
    Simulation s(options(effect::body_motion, 0.0));
    s.add_material(material(1e7, 2e6, 0.5));
    const int b = s.add_body(0.5);
    add_segment(s, b, 100, 0, 200, 0);
    add_disc(s, -500, -500, 1.0);  // a disc so the time step is defined
    const double omega = 0.01;
    s.set_body_motion(b, 0.0, 0.0, omega, 100.0, 0.0);
    s.advance(30.0);
    const double a = omega * 30.0;
    EXPECT_NEAR(s.body(b).angle, a, 1e-12);
    EXPECT_NEAR(s.segments().ax[0], 100.0, 1e-9);
    EXPECT_NEAR(s.segments().ay[0], 0.0, 1e-9);
    EXPECT_NEAR(s.segments().bx[0], 100 + 100 * std::cos(a), 1e-9);
    EXPECT_NEAR(s.segments().by[0], 100 * std::sin(a), 1e-9);
}

// Mixing rule (sedem.h): stiffness harmonic mean, friction minimum, damping ratio mean.
TEST(Materials, MixingRule) {
    const Material a = material(1e7, 2e6, 0.6, 0.2), b = material(3e7, 6e6, 0.3, 0.4);
    const ContactParams c = mix(a, b);
    EXPECT_DOUBLE_EQ(c.kn, 2 * 1e7 * 3e7 / 4e7);
    EXPECT_DOUBLE_EQ(c.ks, 2 * 2e6 * 6e6 / 8e6);
    EXPECT_DOUBLE_EQ(c.mu, 0.3);
    EXPECT_DOUBLE_EQ(c.zeta, 0.3);
    const ContactParams same = mix(a, a);
    EXPECT_DOUBLE_EQ(same.kn, a.normal_stiffness);
    EXPECT_DOUBLE_EQ(same.mu, a.friction);
}
