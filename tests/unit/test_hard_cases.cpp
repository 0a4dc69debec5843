// Hard cases (issue 7): each asserts a finite state, bounded kinetic energy, overlaps under a
// stated fraction of the radius, the disc count conserved except for explicit removal, and no
// disc through a boundary - or, where the case is meant to fail, a clear refusal.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "core/error.hpp"
#include "core/fp_mode.hpp"
#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
// Finite positions and velocities, every disc above floor_z (nothing through the floor).
void expect_sane(const Simulation &s, double floor_z, double max_overlap_ratio, double max_kinetic) {
    const ParticleStore &p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_TRUE(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]))
            << "disc " << p.id[i];
        EXPECT_GT(p.y[i], floor_z) << "disc " << p.id[i] << " went through the floor";
    }
    const Diagnostics d = s.diagnostics();
    EXPECT_LT(d.max_overlap_ratio, max_overlap_ratio);
    EXPECT_LT(d.kinetic, max_kinetic);
}

// A box 0..w wide with a floor at z = 0 and walls to z = h.
int box(Simulation &s, double w, double h) {
    const int b = s.add_body(0.5);
    const double xy[] = {0, h, 0, 0, w, 0, w, h};
    s.add_polyline(b, xy, 4, false);
    return b;
}
}  // namespace

// A column of 1,000 m of discs (r = 10 m, K_n = 1e10 N/m: the paper's stiffness), the overburden
// near the largest the paper's deltas build: it settles without an overlap above 2% of a radius.
TEST(HardCases, ThousandMetreColumnUnderOverburden) {
    SimulationOptions o = options(0, -9.81, 1e5);
    o.effects = effect::viscous_damping;
    o.domain_min[0] = -100; o.domain_min[1] = -100;
    o.domain_max[0] = 200; o.domain_max[1] = 1300;
    Simulation s(o);
    s.add_material(material(1e10, 2.857e9, 0.3));
    box(s, 100, 1200);
    for (int k = 0; k < 50; ++k)  // 5 columns x 50 rows of touching discs, 1,000 m high
        for (int c = 0; c < 5; ++c) add_disc(s, 10 + 20 * c, 10 + 20 * k, 10.0);
    s.advance(60.0);
    expect_sane(s, 0.0, 0.02, 1e9);
    EXPECT_EQ(s.disc_count(), 250u);
    // The bottom overlap carries the column's weight: about m g (rows above) / K_n.
    const double load = disc_mass(10) * 9.81 * 50;
    EXPECT_GT(s.diagnostics().max_overlap_ratio, 0.5 * load / 1e10 / 10);
}

// Discs resting on a floor for 10^6 steps: no energy creeps in (drift bounded).
TEST(HardCases, AtRestForAMillionSteps) {
    SimulationOptions o = options(effect::rotation, -9.81, 0.0);
    Simulation s(o);
    s.add_material(material(1e8, 2e7, 0.5, 0.0));
    box(s, 200, 50);
    for (int c = 0; c < 10; ++c) add_disc(s, 10 + 20 * c, 10.0 - disc_mass(10) * 9.81 / 1e8, 10.0);
    s.step(1000);
    const double e0 = mechanical_energy(s);
    s.step(1000000);
    const double e1 = mechanical_energy(s);
    expect_sane(s, 0.0, 0.01, 1e-3 * std::fabs(e0));
    EXPECT_LT(std::fabs(e1 - e0), 1e-6 * std::fabs(e0));
    EXPECT_EQ(s.disc_count(), 10u);
}

// Every disc leaves the domain (no floor): all are removed and counted, and the simulator goes on
// stepping with none.
TEST(HardCases, AllDiscsLeaveTheDomain) {
    SimulationOptions o = options(0, -9.81);
    o.domain_min[0] = o.domain_min[1] = -100;
    o.domain_max[0] = o.domain_max[1] = 100;
    Simulation s(o);
    s.add_material(material(1e8, 2e7, 0.5));
    for (int k = 0; k < 20; ++k) add_disc(s, -90 + 9 * k, 50, 2.0);
    s.advance(10.0);  // falls 490 m: out of the box
    EXPECT_EQ(s.disc_count(), 0u);
    EXPECT_EQ(s.lost_count(), 20u);
    s.set_time_step(1e-3);
    s.step(10);  // time still passes with no discs
    EXPECT_GT(s.time(), 10.0);
}

// Zero discs: steps need an explicit time step (clear error otherwise); diagnostics are zero.
TEST(HardCases, ZeroDiscs) {
    Simulation s(options(0));
    s.add_material(material(1e8, 2e7, 0.5));
    try {
        s.step(5);
        FAIL() << "stepping with no discs and no time step was accepted";
    } catch (const Error &e) {
        EXPECT_EQ(e.status, SEDEM_ERR_WRONG_ORDER);
        EXPECT_NE(std::string(e.what()).find("no discs"), std::string::npos);
    }
    s.set_time_step(0.01);
    s.step(5);
    EXPECT_EQ(s.step_count(), 5u);
    const Diagnostics d = s.diagnostics();
    EXPECT_EQ(d.kinetic, 0.0);
    EXPECT_EQ(d.contacts, 0u);
}

// A very long, thin domain (100 km x 50 m, aspect 2000): the cell grid stays bounded, and a row
// of discs poured along it settles.
TEST(HardCases, VeryLongThinDomain) {
    SimulationOptions o = options(0, -9.81, 2e5);
    o.effects = effect::viscous_damping;
    o.domain_min[0] = -10; o.domain_min[1] = -10;
    o.domain_max[0] = 100010; o.domain_max[1] = 40;
    Simulation s(o);
    s.add_material(material(1e8, 2e7, 0.5));
    box(s, 100000, 30);
    for (int k = 0; k < 2000; ++k) add_disc(s, 25 + 50 * k, 5 + (k % 3), 4.0);
    s.advance(20.0);
    expect_sane(s, 0.0, 0.01, 1e-3 * 2000 * disc_mass(4.0) * 9.81 * 3.0);  // KE < 1e-3 of the drop
    EXPECT_EQ(s.disc_count(), 2000u);
    EXPECT_LT(s.diagnostics().memory_bytes, 4000000u);  // not a 100 km x 50 m grid of fine cells
}

// A run forced past the stability limit is stopped by the guard: SEDEM_ERR_INSTABILITY naming the
// cause, and the simulator back at the last good (finite) state - no NaN, nothing lost.
TEST(HardCases, GuardStopsAForcedInstability) {
    // A disc squeezed between two parallel segments (omega^2 = 2 K / m, as in test_stability),
    // stepped at omega dt = 3 (2.1 for the contact with one wall): every contact amplifies the
    // motion and it runs away until the guard stops it.
    Simulation s(options(0, 0.0));
    const double kn = 1e7, r = 1.0, d0 = 0.01;
    s.add_material(material(kn, 0.0, 0.0));
    const int b = s.add_body(0.0);
    add_segment(s, b, -(r - d0), -10, -(r - d0), 10);
    add_segment(s, b, r - d0, -10, r - d0, 10);
    add_disc(s, 1e-4, 0.0, r);
    const double omega = std::sqrt(2 * kn / disc_mass(r));
    try {
        s.step_unchecked(100000, 3.0 / omega);
        FAIL() << "the forced unstable run was not stopped";
    } catch (const Error &e) {
        EXPECT_EQ(e.status, SEDEM_ERR_INSTABILITY);
        EXPECT_NE(std::string(e.what()).find("the last check that passed"), std::string::npos) << e.what();
    }
    const Instability &f = s.instability();
    EXPECT_NE(f.cause, 0);
    EXPECT_EQ(f.step, f.restored_step + 100);  // caught within one guard interval
    EXPECT_EQ(s.step_count(), f.restored_step);
    ASSERT_EQ(s.disc_count(), 1u);
    EXPECT_TRUE(std::isfinite(s.particles().x[0]) && std::isfinite(s.particles().vx[0]));
    EXPECT_LT(std::fabs(s.particles().x[0]), r);  // still between the walls
}

// The guard goes back to the state of its last check that passed, whole: after the first check
// of a run it copies only what a step changes while nothing was rebuilt (save_checkpoint), so a
// stale copy of any of it would show here. A triangular pile of 11 discs (rotation, friction,
// damping) is let go touching in a box, its contacts just closed, and compresses under gravity at a
// small time step; with an overlap limit of 1% of a radius (its rest overlap is ~2%) the guard
// stops it some checks later, without a rebuild in between. The state it is back at equals,
// bitwise, that of the same pile stepped to that step with the default limit.
TEST(HardCases, GuardRestoresTheWholeStateOfItsLastPassingCheck) {
    auto pile = [](double overlap_limit) {
        SimulationOptions o = options(effect::rotation | effect::viscous_damping, -9.81, 0.05);
        o.guard_max_overlap_ratio = overlap_limit;
        auto s = std::make_unique<Simulation>(o);
        s->add_material(material(1e7, 5e6, 0.5));
        box(*s, 8, 10);
        const double h = std::sqrt(3.0);
        for (double x : {1.0, 3.0, 5.0, 7.0}) add_disc(*s, x, 1.0, 1.0);
        for (double x : {2.0, 4.0, 6.0}) add_disc(*s, x, 1.0 + h, 1.0);
        for (double x : {1.0, 3.0, 5.0, 7.0}) add_disc(*s, x, 1.0 + 2 * h, 1.0);
        s->set_time_step(2 * M_PI * std::sqrt(disc_mass(1.0) / 1e7) / 2000);  // 2,000 steps a contact period
        return s;
    };
    auto b = pile(0.01);
    try {
        b->step(5000);
        FAIL() << "the overlap limit was never reached";
    } catch (const Error &e) {
        ASSERT_EQ(e.status, SEDEM_ERR_INSTABILITY) << e.what();
    }
    const Instability f = b->instability();
    EXPECT_EQ(f.cause, SEDEM_INSTABILITY_OVERLAP);
    ASSERT_GE(f.restored_step, 300u);  // several checks passed (partial copies) before it
    ASSERT_EQ(b->step_count(), f.restored_step);
    auto a = pile(2.0);
    a->step(f.restored_step);
    EXPECT_EQ(a->rebuild_count(), 1u);  // only the first build: every later copy was a partial one
    EXPECT_EQ(b->rebuild_count(), 1u);
    const ParticleStore &pa = a->particles(), &pb = b->particles();
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
        EXPECT_EQ(pa.id[i], pb.id[i]);
        EXPECT_EQ(pa.x[i], pb.x[i]); EXPECT_EQ(pa.y[i], pb.y[i]);
        EXPECT_EQ(pa.vx[i], pb.vx[i]); EXPECT_EQ(pa.vy[i], pb.vy[i]);
        EXPECT_EQ(pa.fx[i], pb.fx[i]); EXPECT_EQ(pa.fy[i], pb.fy[i]);
        EXPECT_EQ(pa.omega[i], pb.omega[i]); EXPECT_EQ(pa.angle[i], pb.angle[i]); EXPECT_EQ(pa.torque[i], pb.torque[i]);
    }
    EXPECT_EQ(a->time(), b->time());
    // The contacts' tangential springs (in the elastic energy) came back too: they are loaded.
    const Diagnostics da = a->diagnostics(), db = b->diagnostics();
    EXPECT_EQ(da.elastic, db.elastic);
    EXPECT_GT(da.contacts, 10u);
    EXPECT_GT(da.boundary_contacts, 4u);
}

// The guard's overlap limit is a ratio to the smaller radius, exact at the limit: two discs (radii
// 1 and 2 m, limit 0.5) placed 1e-9 m on either side of the distance 2.5 m where their overlap is
// half the smaller radius. The start is refused just inside it, naming the pair, and accepted
// just outside. (The check tests squared distances first; this pins that shortcut to the ratio.)
TEST(HardCases, GuardOverlapLimitIsExact) {
    for (double off : {-1e-9, 1e-9}) {
        SimulationOptions o = options(0, 0.0);
        o.guard_max_overlap_ratio = 0.5;
        Simulation s(o);
        s.add_material(material(1e7, 0.0, 0.0));
        const std::uint64_t a = add_disc(s, 0.0, 0.0, 1.0), b = add_disc(s, 2.5 + off, 0.0, 2.0);
        if (off < 0) {
            try {
                s.step(1);
                FAIL() << "an overlap of more than half the smaller radius was accepted";
            } catch (const Error &e) {
                EXPECT_EQ(e.status, SEDEM_ERR_INSTABILITY);
                const Instability &f = s.instability();
                EXPECT_EQ(f.cause, SEDEM_INSTABILITY_OVERLAP);
                EXPECT_EQ(f.disc_id, std::min(a, b));
                EXPECT_EQ(f.other_id, std::max(a, b));
                EXPECT_GT(f.value, 0.5);
                EXPECT_LT(f.value, 0.5 + 1e-8);
            }
        } else {
            EXPECT_NO_THROW(s.step(1));
        }
    }
}

// A disc left alone on a flat wall loses its sideways velocity to viscous damping exponentially,
// with nothing to stop the decay, until the velocity is subnormal; on x86 each operation on a
// subnormal takes a microcode assist of ~100 cycles, and in the paper-scale Exp 1 some 15 such
// discs on the landward footwall made its first 200 ka 7% slower. The stepping loop flushes
// subnormals to zero (core/fp_mode.hpp). Here two discs, one in each thread's half of the rows,
// decay from 1e-300 m/s by a factor of about 0.6 a step: after 40 steps in one run (inside the
// passes, not in the drift that opens a run) they would be subnormal (1.8e-308 m/s with the
// pass's flush removed, which fails this test) and are exactly at rest; a third, given a
// subnormal speed, is at rest too. The floating-point mode of the calling thread and of OpenMP's
// pooled threads stays as the host had it (off here, and on where the host set it).
TEST(HardCases, SubnormalVelocitiesAreFlushedAndTheHostModeKept) {
    if (!FlushSubnormals::supported) GTEST_SKIP() << "this target has no flush-to-zero mode";
    auto pool_active = [] {  // threads of OpenMP's pool with the mode on
        int on = 0;
#pragma omp parallel num_threads(2) reduction(+ : on)
        on += FlushSubnormals::active() ? 1 : 0;
        return on;
    };
    ASSERT_FALSE(FlushSubnormals::active());
    ASSERT_EQ(pool_active(), 0);
    const Material mat = material(1e7, 0.0, 0.0);
    double dt = 0.0;
    {
        Simulation probe(options(0, 0.0));
        probe.add_material(mat);
        dt = probe.time_step_for_mass(disc_mass(1.0));
    }
    ASSERT_GT(dt, 0.0);
    for (int threads : {1, 2}) {
        // nu dt / m = 1/2 (with the predicted end-of-step velocity the factor a step is ~0.6).
        SimulationOptions o = options(effect::viscous_damping, 0.0, 0.5 * disc_mass(1.0) / dt);
        o.threads = threads;
        o.guard_interval_steps = 0;  // one run of 40 steps
        Simulation s(o);
        s.add_material(mat);
        // 3,000 discs 3 radii apart, none touching: rows enough for two threads.
        std::uint64_t decaying[2] = {0, 0}, given = 0;
        for (int k = 0; k < 3000; ++k) {
            const double vx = k == 123 ? 1e-300 : k == 1500 ? 4e-310 : 0.0, vy = k == 2877 ? -1e-300 : 0.0;
            const std::uint64_t id = add_disc(s, 3.0 * (k % 60), 3.0 * (k / 60), 1.0, 0, vx, vy);
            if (k == 123) decaying[0] = id;
            if (k == 2877) decaying[1] = id;
            if (k == 1500) given = id;
        }
        ASSERT_DOUBLE_EQ(s.time_step(), dt);
        s.step(40);
        const ParticleStore &p = s.particles();
        int seen = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.id[i] == decaying[0] || p.id[i] == given) { EXPECT_EQ(p.vx[i], 0.0) << "disc " << p.id[i] << ", " << threads << " threads"; ++seen; }
            if (p.id[i] == decaying[1]) { EXPECT_EQ(p.vy[i], 0.0) << "disc " << p.id[i] << ", " << threads << " threads"; ++seen; }
        }
        EXPECT_EQ(seen, 3);
        EXPECT_FALSE(FlushSubnormals::active()) << "the calling thread's mode changed";
        EXPECT_EQ(pool_active(), 0) << "a pooled thread's mode changed";
    }
    {
        const FlushSubnormals host;  // a host that runs with the mode on keeps it
        Simulation s(options(0, 0.0));
        s.add_material(mat);
        add_disc(s, 0.0, 0.0, 1.0, 0, 4e-310, 0.0);
        s.step(1);
        EXPECT_TRUE(FlushSubnormals::active());
    }
    EXPECT_FALSE(FlushSubnormals::active());
}

// A 2,000-disc deposit on a frictionless base tilted 17 degrees (the paper's Exp 3 hanging wall at
// the end of its tilt), 600 m long, closed by a 200 m end wall: the deposit slides down, piles
// against the wall and comes to rest without a disc lost through the base, the wall or the
// corner between them. Nothing holds the deposit but the wall, so the row along the base carries
// a large share of its downslope weight W sin 17 = 1.6e8 N/m into the wall: with K_n = 1e8 N/m
// that row rests at overlaps of 0.36 of a radius (a force chain, not an error); at K_n = 1e9 N/m,
// used here, the largest overlap is 0.042 (bound: 0.1).
TEST(HardCases, FrictionlessSeventeenDegreeBase) {
    SimulationOptions o = options(effect::viscous_damping, -9.81, 2e4);
    o.domain_min[0] = -100; o.domain_min[1] = -400;
    o.domain_max[0] = 800; o.domain_max[1] = 400;
    Simulation s(o);
    s.add_material(material(1e9, 2.857e8, 0.5));
    const double a = 17.0 * M_PI / 180.0, L = 600.0;
    const double cx = L * std::cos(a), cz = -L * std::sin(a);
    const int base = s.add_body(0.0);  // frictionless
    const double line[] = {0, 0, cx, cz, cx, cz + 200};
    s.add_polyline(base, line, 3, false);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ur(1.5, 2.5);
    int placed = 0;
    for (int row = 0; placed < 2000; ++row)
        for (int col = 0; col < 100 && placed < 2000; ++col, ++placed) {
            const double x = 60 + 5.0 * col;
            add_disc(s, x, -x * std::tan(a) + 3.0 + 5.0 * row, ur(rng));
        }
    // When the last rearrangement ends is chaotic: runs that differ only in the rounding of the
    // force sums (summation order, or how the 50 s are cut into advance calls) came to rest
    // (kinetic energy < 1 J/m) between 40 and 120 s. So the run goes on in 10 s steps until it
    // rests, within 200 s.
    double t = 0.0;
    for (; t < 200.0 && (t < 40.0 || s.diagnostics().kinetic >= 1.0); t += 10.0) s.advance(10.0);
    std::printf("at rest (kinetic energy < 1 J/m) after %.0f s\n", t);
    const ParticleStore &p = s.particles();
    EXPECT_EQ(s.disc_count(), 2000u);
    EXPECT_EQ(s.lost_count(), 0u);
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_TRUE(std::isfinite(p.x[i]) && std::isfinite(p.y[i])) << "disc " << p.id[i];
        // Above the base line and landward of the end wall (by less than a radius of overlap).
        const double above = (p.y[i] + p.x[i] * std::tan(a)) * std::cos(a);
        EXPECT_GT(above, 0.5 * p.radius[i]) << "disc " << p.id[i] << " through the base at (" << p.x[i] << ", " << p.y[i] << ")";
        EXPECT_LT(p.x[i], cx - 0.5 * p.radius[i]) << "disc " << p.id[i] << " through the end wall";
    }
    const Diagnostics d = s.diagnostics();
    EXPECT_LT(d.max_overlap_ratio, 0.1);
    EXPECT_LT(d.kinetic, 1.0);  // J/m: at rest
}
