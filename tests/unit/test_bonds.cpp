// Bonds (physics/bond.hpp, core/bonds.hpp) against analytic mechanics:
//  - two bonded discs at R = r_a + r_b flying apart at relative speed v, with no gravity or
//    damping, stretch their bond to a peak tension sqrt(K_bn m_red) v (energy: m_red v^2 / 2 =
//    F^2 / (2 K_bn)); a bond whose strength is just above that peak holds, one just below breaks
//    at its strength;
//  - a chain of discs hanging from an anchor disc in a notch, placed at its static equilibrium
//    (each link stretched by the weight below it over K_bn), holds with tensions equal to statics
//    when every strength exceeds its link's tension, and breaks at the first evaluation exactly at
//    the links whose static tension reaches their strength.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
bond::Params strength(double tensile, double shear = 1e300) {
    bond::Params p;
    p.tensile = tensile;
    p.shear = shear;
    return p;
}

// Two discs of radius 1 touching at x = -1, 1, moving apart at v/2 each, bonded.
struct FlyingPair {
    Simulation sim;
    double kn = 1e8, m = disc_mass(1.0), m_red = 0.5 * disc_mass(1.0);
    FlyingPair(double v, double tensile) : sim(options(effect::bonds, 0.0)) {
        sim.add_material(material(kn, kn * 2 / 7, 0.5));
        const std::uint64_t a = add_disc(sim, -1.0, 0.0, 1.0, 0, -0.5 * v, 0.0);
        const std::uint64_t b = add_disc(sim, 1.0, 0.0, 1.0, 0, 0.5 * v, 0.0);
        const bond::Params p = strength(tensile);
        sim.add_bonds(1, &a, &b, p);
        sim.set_time_step(1e-5 / std::sqrt(kn / m_red));  // omega dt = 1e-5: Verlet's peak within 1e-10
    }
    double peak(double v) const { return std::sqrt(kn * m_red) * v; }
    // Steps over the first quarter period and a little more (the peak, then the way back).
    void run() {
        const double quarter = 0.5 * M_PI / std::sqrt(kn / m_red);
        sim.advance(1.2 * quarter);
    }
};
}  // namespace

TEST(Bonds, LawHoldsBelowItsStrengthsAndBreaksAtThem) {
    const bond::Params p{1e8, 3e7, 2e5, 5e4};
    // At the breaking separation r_0 = R + T / K_bn, stretched 1e-10 short of it and beyond.
    const double R = 2.0, s0 = p.tensile / p.kn;
    double us = 0.0, fn, fs, t, sh;
    EXPECT_EQ(bond::evaluate(R + s0 * (1 - 1e-10), R, us, 0.0, p, fn, fs, t, sh), bond::intact);
    EXPECT_NEAR(fn, p.tensile, 1e-9 * p.tensile);
    EXPECT_EQ(bond::evaluate(R + s0 * (1 + 1e-10), R, us, 0.0, p, fn, fs, t, sh), bond::tension);
    EXPECT_EQ(fn, 0.0);
    EXPECT_NEAR(t, p.tensile, 1e-9 * p.tensile);
    // Compression is the contact's: an intact bond pushes nothing.
    EXPECT_EQ(bond::evaluate(0.99 * R, R, us, 0.0, p, fn, fs, t, sh), bond::intact);
    EXPECT_EQ(fn, 0.0);
    // Shear: K_bs u_s up to S, in either direction.
    us = 0.0;
    EXPECT_EQ(bond::evaluate(R, R, us, -0.999 * p.shear / p.ks, p, fn, fs, t, sh), bond::intact);
    EXPECT_NEAR(fs, -0.999 * p.shear, 1e-9 * p.shear);
    EXPECT_EQ(bond::evaluate(R, R, us, -0.002 * p.shear / p.ks, p, fn, fs, t, sh), bond::shear);
    EXPECT_EQ(fs, 0.0);
}

TEST(Bonds, PairFlyingApartHoldsBelowItsStrengthAndBreaksAtIt) {
    const double v = 0.3;
    {
        FlyingPair hold(v, 0.0 + FlyingPair(v, 1.0).peak(v) * (1 + 2e-9));
        hold.run();
        EXPECT_EQ(hold.sim.bonds().size(), 1u);
        EXPECT_TRUE(hold.sim.bond_breaks().empty());
        // Past the peak the pair comes back together.
        const auto &p = hold.sim.particles();
        EXPECT_LT(std::fabs(p.vx[0]), 0.5 * v);
    }
    {
        FlyingPair brk(v, 1.0);
        const double T = brk.peak(v) * (1 - 2e-9);
        FlyingPair pair(v, T);
        pair.run();
        ASSERT_EQ(pair.sim.bond_breaks().size(), 1u);
        EXPECT_EQ(pair.sim.bonds().size(), 0u);
        const BondBreak &b = pair.sim.bond_breaks()[0];
        EXPECT_EQ(b.mode, bond::tension);
        EXPECT_GE(b.force, T);
        EXPECT_LE(b.force, T * (1 + 1e-9)) << "broke at " << b.force / T - 1 << " above its strength";
        // It broke near the peak, a quarter period in, midway between the discs.
        EXPECT_NEAR(b.time, 0.5 * M_PI / std::sqrt(pair.kn / pair.m_red), 1e-3);
        EXPECT_NEAR(b.x, 0.0, 1e-12);
        // Free afterwards: the discs fly apart at what speed is left (energy F^2/(2 K) was lost).
        pair.sim.advance(0.01);
        const auto &p = pair.sim.particles();
        EXPECT_GT(p.x[1] - p.x[0], 2.0 + T / pair.kn);
    }
}

namespace {
// A chain of n discs of radius r hanging under an anchor disc of radius R0 that sits in a notch
// between the end caps of two floor segments at x = -c and c, everything at static equilibrium.
struct HangingChain {
    Simulation sim;
    double kn = 1e8, r = 0.5, R0 = 2.0, c = 1.2, g = 9.81;
    int n;
    std::vector<std::uint64_t> ids;  // anchor first
    std::vector<double> tension;     // static tension of link k (anchor-disc 1 is link 0)
    HangingChain(int n_chain, const std::vector<double> &strengths) : sim(options(effect::bonds, -9.81)), n(n_chain) {
        sim.add_material(material(kn, kn * 2 / 7, 0.5));
        const int body = sim.add_body(0.5);
        add_segment(sim, body, -50.0, 0.0, -c, 0.0);
        add_segment(sim, body, c, 0.0, 50.0, 0.0);
        const double mc = disc_mass(r), W = (disc_mass(R0) + n * mc) * g;
        // Anchor height h: the two caps carry W, 2 K_n (R0 - d) h / d = W with d = sqrt(c^2 + h^2).
        double lo = 0.0, hi = std::sqrt(R0 * R0 - c * c);
        for (int it = 0; it < 200; ++it) {
            const double h = 0.5 * (lo + hi), d = std::hypot(c, h);
            (2 * kn * (R0 - d) * h / d > W ? lo : hi) = h;
        }
        double y = 0.5 * (lo + hi);
        ids.push_back(add_disc(sim, 0.0, y, R0));
        double above = R0;
        for (int k = 0; k < n; ++k) {
            tension.push_back((n - k) * mc * g);
            y -= above + r + tension.back() / kn;
            ids.push_back(add_disc(sim, 0.0, y, r));
            above = r;
        }
        for (int k = 0; k < n; ++k) {
            const bond::Params p = strength(strengths[static_cast<std::size_t>(k)]);
            sim.add_bonds(1, &ids[static_cast<std::size_t>(k)], &ids[static_cast<std::size_t>(k) + 1], p);
        }
    }
};
}  // namespace

TEST(Bonds, HangingChainHoldsAtItsStaticTensions) {
    const int n = 10;
    const double top = n * disc_mass(0.5) * 9.81;
    HangingChain chain(n, std::vector<double>(n, top * (1 + 1e-6)));
    chain.sim.step(20000);
    EXPECT_TRUE(chain.sim.bond_breaks().empty());
    const BondStore &b = chain.sim.bonds();
    ASSERT_EQ(b.size(), static_cast<std::size_t>(n));
    std::vector<double> tension, shear;
    chain.sim.bond_forces(tension, shear);
    for (int k = 0; k < n; ++k) {
        const std::size_t e = b.find(chain.ids[k], chain.ids[k + 1]);
        ASSERT_LT(e, b.size());
        // At equilibrium from the start: the tension stays the static one (rounding only).
        EXPECT_NEAR(tension[e], chain.tension[static_cast<std::size_t>(k)], 1e-6 * top) << "link " << k;
    }
}

TEST(Bonds, HangingChainBreaksWhereStaticsSays) {
    const int n = 10;
    const double w = disc_mass(0.5) * 9.81;
    // Uniform strength 7.5 w: links 0-2 (tensions 10 w, 9 w, 8 w) exceed it.
    {
        HangingChain chain(n, std::vector<double>(n, 7.5 * w));
        chain.sim.step(1);
        std::vector<std::size_t> broke;
        for (const BondBreak &e : chain.sim.bond_breaks())
            for (int k = 0; k < n; ++k)
                if (e.a == chain.ids[k] && e.b == chain.ids[k + 1]) broke.push_back(static_cast<std::size_t>(k));
        EXPECT_EQ(broke, (std::vector<std::size_t>{0, 1, 2}));
    }
    // A weak link in the middle: strengths 1.5 x tension except link 6 at 0.99 x.
    {
        std::vector<double> s;
        for (int k = 0; k < n; ++k) s.push_back((k == 6 ? 0.99 : 1.5) * (n - k) * w);
        HangingChain chain(n, s);
        chain.sim.step(1);
        ASSERT_EQ(chain.sim.bond_breaks().size(), 1u);
        EXPECT_EQ(chain.sim.bond_breaks()[0].a, chain.ids[6]);
        EXPECT_EQ(chain.sim.bond_breaks()[0].b, chain.ids[7]);
        EXPECT_NEAR(chain.sim.bond_breaks()[0].force, (n - 6) * w, 1e-9 * n * w);
    }
}

namespace {
// A block of bonded discs on a hexagonal lattice dropped onto a floor: bonds at the impact break.
struct DroppedBlock {
    Simulation sim;
    explicit DroppedBlock(int threads, std::uint32_t extra = 0) : sim([&] {
        SimulationOptions o = options(effect::bonds | effect::viscous_damping | extra, -9.81, 50.0);
        o.threads = threads;
        return o;
    }()) {
        sim.add_material(material(1e8, 1e8 * 2 / 7, 0.5));
        const int body = sim.add_body(0.5);
        add_segment(sim, body, -200.0, 0.0, 200.0, 0.0);
        std::vector<double> xy, r;
        for (int row = 0; row < 40; ++row)
            for (int col = 0; col < 60; ++col) {
                // Neighbours 2 (1 - 1e-9) apart: touching whatever the rounding, at a force of 0.2 N/m.
                const double s = 1.0 - 1e-9;
                xy.push_back(s * (col * 2.0 + (row % 2) * 1.0) - 60.0);
                xy.push_back(10.0 + s * row * std::sqrt(3.0));
                r.push_back(1.0);
            }
        std::vector<std::int32_t> mat(r.size(), 0);
        std::vector<std::uint64_t> ids(r.size());
        sim.add_discs(r.size(), xy.data(), r.data(), mat.data(), nullptr, ids.data());
        const bond::Params p = strength(5e4, 5e4);
        made = sim.bond_touching(ids.size(), ids.data(), -1, 0.0, p);
    }
    std::uint64_t made = 0;
};
}  // namespace

TEST(Bonds, BondTouchingBondsLatticeNeighbours) {
    DroppedBlock b(1);
    // 40 rows of 60: 59 per row, 2 x 60 - 1 between rows, less the lattice's ragged edge.
    EXPECT_EQ(b.made, 40u * 59u + 39u * 119u);
    EXPECT_EQ(b.sim.bonds().size(), b.made);
    // Made once: a second call finds every pair bonded.
    std::vector<std::uint64_t> all(b.sim.particles().id.begin(), b.sim.particles().id.end());
    const bond::Params p = strength(5e4, 5e4);
    EXPECT_EQ(b.sim.bond_touching(all.size(), all.data(), -1, 0.0, p), 0u);
    EXPECT_THROW(b.sim.add_bonds(1, &all[0], &all[1], p), Error);  // already bonded
}

TEST(Bonds, SameResultForAnyThreadCount) {
    DroppedBlock one(1), two(2);
    one.sim.advance(3.0);
    two.sim.advance(3.0);
    ASSERT_GT(one.sim.bond_breaks().size(), 10u) << "the impact should break bonds";
    ASSERT_EQ(one.sim.bond_breaks().size(), two.sim.bond_breaks().size());
    for (std::size_t k = 0; k < one.sim.bond_breaks().size(); ++k) {
        const BondBreak &a = one.sim.bond_breaks()[k], &b = two.sim.bond_breaks()[k];
        EXPECT_EQ(a.a, b.a);
        EXPECT_EQ(a.b, b.b);
        EXPECT_EQ(a.time, b.time);
        EXPECT_EQ(a.force, b.force);
    }
    const auto &o1 = one.sim.id_order(), &o2 = two.sim.id_order();
    ASSERT_EQ(o1.size(), o2.size());
    for (std::size_t k = 0; k < o1.size(); ++k) {
        EXPECT_EQ(one.sim.particles().x[o1[k]], two.sim.particles().x[o2[k]]);
        EXPECT_EQ(one.sim.particles().y[o1[k]], two.sim.particles().y[o2[k]]);
    }
}

TEST(Bonds, EnergyOfBrokenBondsCountsAsDissipated) {
    // No damping: kinetic + elastic + gravitational + dissipated stays the starting total, the
    // energy a bond held when it broke moving to dissipated.
    SimulationOptions o = options(effect::bonds | effect::energy_tracking, 0.0);
    Simulation sim(o);
    sim.add_material(material(1e8, 1e8 * 2 / 7, 0.0));
    const double v = 0.3, m_red = 0.5 * disc_mass(1.0);
    const std::uint64_t a = add_disc(sim, -1.0, 0.0, 1.0, 0, -0.5 * v, 0.0);
    const std::uint64_t b = add_disc(sim, 1.0, 0.0, 1.0, 0, 0.5 * v, 0.0);
    const double T = 0.6 * std::sqrt(1e8 * m_red) * v;  // breaks at 0.36 of the kinetic energy
    sim.add_bonds(1, &a, &b, strength(T));
    const double e0 = 0.5 * m_red * v * v;
    // omega dt = 1e-4: the break is found within a step of reaching T, whose force then grows by
    // 1e-4 T / 0.6 a step (first order in dt: the bond is evaluated at steps).
    const double omega = std::sqrt(1e8 / m_red);
    sim.set_time_step(1e-4 / omega);
    sim.advance(1.2 * std::asin(0.6) / omega);
    ASSERT_EQ(sim.bond_breaks().size(), 1u);
    const Diagnostics d = sim.diagnostics();
    EXPECT_NEAR(d.kinetic + d.elastic + d.dissipated, e0, 2e-4 * e0);
    EXPECT_NEAR(d.dissipated, sim.bond_breaks()[0].energy, 1e-12 * e0);
    EXPECT_NEAR(d.dissipated, T * T / (2 * 1e8), 1e-3 * T * T / 2e8);
}

TEST(Bonds, RemovedDiscTakesItsBondsAndRowsFollowRebuilds) {
    DroppedBlock b(1);
    const std::size_t made = b.sim.bonds().size();
    // Reordering rows (every rebuild sorts them by cell) keeps bonds on their discs: the block,
    // falling freely, keeps every bond at no tension.
    b.sim.advance(0.5);
    ASSERT_GT(b.sim.rebuild_count(), 1u);
    EXPECT_EQ(b.sim.bonds().size(), made);
    double worst = 0;
    std::vector<double> tension, shear;
    b.sim.bond_forces(tension, shear);
    for (double t : tension) worst = std::max(worst, t);
    EXPECT_LT(worst, 1.0);  // N/m, against a weight of ~7e4 per disc
    const std::uint64_t id = b.sim.particles().id[b.sim.id_order()[100]];
    std::size_t with = 0;
    for (std::size_t k = 0; k < made; ++k) with += b.sim.bonds().id_a[k] == id || b.sim.bonds().id_b[k] == id;
    EXPECT_EQ(with, 6u);
    b.sim.remove_discs(1, &id);
    EXPECT_EQ(b.sim.bonds().size(), made - with);
    EXPECT_EQ(b.sim.bonds_dropped(), with);
    b.sim.step(10);
    EXPECT_EQ(b.sim.bonds().size(), made - with);
}

TEST(Bonds, OffAllocatesNothingAndIsRefused) {
    Simulation sim(options(effect::viscous_damping, -9.81, 1.0));
    sim.add_material(material(1e8, 1e8 * 2 / 7, 0.5));
    const std::uint64_t a = add_disc(sim, 0, 0, 1), b = add_disc(sim, 2, 0, 1);
    try {
        sim.add_bonds(1, &a, &b, strength(1.0));
        FAIL();
    } catch (const Error &e) {
        EXPECT_EQ(e.status, SEDEM_ERR_EFFECT_OFF);
    }
    sim.step(10);
    EXPECT_EQ(sim.bonds().memory_bytes(), 0u);
}

TEST(Bonds, BadBondsAreRefusedWhole) {
    Simulation sim(options(effect::bonds));
    sim.add_material(material(1e8, 1e8 * 2 / 7, 0.5));
    const std::uint64_t a = add_disc(sim, 0, 0, 1), b = add_disc(sim, 2, 0, 1), c = add_disc(sim, 4, 0, 1);
    const std::uint64_t as[2] = {a, b}, bs[2] = {b, b};
    EXPECT_THROW(sim.add_bonds(2, as, bs, strength(1.0)), Error);  // b with itself
    const std::uint64_t bs2[2] = {b, 99};
    EXPECT_THROW(sim.add_bonds(2, as, bs2, strength(1.0)), Error);  // unknown disc
    const std::uint64_t as3[2] = {a, b}, bs3[2] = {b, a};
    EXPECT_THROW(sim.add_bonds(2, as3, bs3, strength(1.0)), Error);  // the same pair twice
    EXPECT_THROW(sim.add_bonds(1, &a, &b, strength(0.0)), Error);    // no strength
    bond::Params p = strength(1.0);
    p.kn = -1;
    EXPECT_THROW(sim.add_bonds(1, &a, &b, p), Error);
    EXPECT_EQ(sim.bonds().size(), 0u);
    sim.add_bonds(1, &b, &c, strength(1.0));
    EXPECT_EQ(sim.bonds().size(), 1u);
    EXPECT_EQ(sim.bonds().kn[0], 1e8);  // the contact's stiffness by default
}

TEST(Bonds, StiffBondsLowerTheAutomaticTimeStep) {
    Simulation sim(options(effect::bonds));
    sim.add_material(material(1e8, 1e8 * 2 / 7, 0.5));
    const std::uint64_t a = add_disc(sim, 0, 0, 1), b = add_disc(sim, 2, 0, 1);
    const double dt0 = sim.time_step();
    bond::Params p = strength(1.0);
    p.kn = 4e8;
    sim.add_bonds(1, &a, &b, p);
    EXPECT_NEAR(sim.time_step(), 0.5 * dt0, 1e-12 * dt0);
}

namespace {
// A bonded block: a triangular lattice of equal discs of radius r, `cols` discs wide (rows of
// odd index one fewer, set in by r, so the sides are straight), `rows` high, every neighbour pair
// bonded (tensile and shear strength T), standing on a frictionless floor.
struct BondedBlock {
    Simulation sim;
    double r = 1.0, kn = 1e8, T;
    int cols, rows;
    double width() const { return 2.0 * r * cols; }
    BondedBlock(int c, int n_rows, double tensile, double gy, double nu, bool plate)
        : sim([&] {
              SimulationOptions o = options(effect::bonds | effect::viscous_damping | (plate ? effect::body_motion : 0u), gy, nu);
              o.domain_min[0] = o.domain_min[1] = -50.0;
              o.domain_max[0] = 200.0;
              o.domain_max[1] = 400.0;
              return o;
          }()),
          T(tensile), cols(c), rows(n_rows) {
        sim.add_material(material(kn, kn * 2 / 7, 0.5));
        add_segment(sim, sim.add_body(0.0), -40.0, 0.0, 190.0, 0.0);
        std::vector<double> xy, rad;
        const double s = 1.0 - 1e-9;  // touching whatever the rounding
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < cols - (j % 2); ++i) {
                xy.push_back(s * (2.0 * r * i + r + (j % 2) * r));
                xy.push_back(r + s * j * std::sqrt(3.0) * r);
                rad.push_back(r);
            }
        std::vector<std::int32_t> mat(rad.size(), 0);
        std::vector<std::uint64_t> ids(rad.size());
        sim.add_discs(rad.size(), xy.data(), rad.data(), mat.data(), nullptr, ids.data());
        if (plate) {
            plate_body = sim.add_body(0.0);
            const double top = r + s * (rows - 1) * std::sqrt(3.0) * r + r;
            add_segment(sim, plate_body, -40.0, top, 190.0, top);
        }
        bond::Params p;
        p.tensile = p.shear = T;
        sim.bond_touching(ids.size(), ids.data(), -1, 1e-6, p);
    }
    int plate_body = -1;
    double top() const {
        double z = -INFINITY;
        for (std::size_t i = 0; i < sim.particles().size(); ++i) z = std::max(z, sim.particles().y[i] + r);
        return z;
    }
    double weight() const {
        double m = 0;
        for (double v : sim.particles().mass) m += v;
        return m * 9.81;
    }
    // Force (N/m) of the discs on the plate: K_n x overlap of those touching it.
    double plate_force() const {
        const double zp = sim.segments().ay[1];
        double f = 0;
        for (std::size_t i = 0; i < sim.particles().size(); ++i) {
            const double ov = sim.particles().y[i] + r - zp;
            if (ov > 0) f += kn * ov;
        }
        return f;
    }
};

// Unconfined compressive strength (Pa = N/m per m of width) of the bonded lattice: frictionless
// plates close at a strain rate slow against the sample's wave time; q_u is the peak plate stress.
double unconfined_strength(double T) {
    // nu: 10% of the critical damping of one contact, so the sample's ringing dies out.
    const double m = disc_mass(1.0), w0 = std::sqrt(1e8 / m);
    BondedBlock s(12, 24, T, 0.0, 0.2 * m * w0, true);
    const double h = s.top();
    const double v = 2e-4 * h * w0 / 24.0;  // strain rate 2e-4 per wave time over the sample's rows
    s.sim.set_body_motion(s.plate_body, 0.0, -v, 0.0, 0.0, 0.0);
    double peak = 0.0;
    for (int k = 0; k < 4000; ++k) {
        s.sim.step(20);
        const double q = s.plate_force() / s.width();
        peak = std::max(peak, q);
        if (q < 0.5 * peak && s.sim.bond_breaks().size() > 20) break;  // past the peak: the sample has failed
    }
    return peak;
}
}  // namespace

// A cohesive column (a vertical cut on both sides) of a Mohr-Coulomb material stands while the
// stress at its base, its weight over its width, is below the unconfined compressive strength
// q_u = 2 c tan(45 deg + phi / 2): its critical height is H_c = q_u / gamma (gamma its unit
// weight), the lower-bound stress field (uniaxial, vertical) being the column's own. Here q_u is
// measured on the same bonded lattice by unconfined compression, and columns built at their
// unstressed, loaded by gravity with damping near critical for their slowest mode (so without
// dynamic overshoot), stand at 0.8 H_c and collapse at 1.25 H_c: the tolerance is the DEM's
// emergent scatter around the plasticity solution, +-25% (measured with SEDEM_COLUMN_SCAN=1:
// 0.61 and 0.81 H_c stand, the top settling 0.2-0.3% of the height; from 1.0 H_c the column
// collapses, 60-93% of its bonds breaking).
TEST(Bonds, CohesiveColumnStandsBelowItsCriticalHeightAndFailsAbove) {
    const double T = 2e5;  // N/m: about 3 disc weights
    const double qu = unconfined_strength(T);
    ASSERT_GT(qu, 0.0);
    const double m = disc_mass(1.0), w0 = std::sqrt(1e8 / m);
    const int cols = 6;
    // Rows for a base stress of f q_u: weight / width = f q_u (about cols - 1/2 discs a row).
    auto rows_for = [&](double f) {
        const double per_row = (cols - 0.5) * m * 9.81;
        return static_cast<int>(std::lround(f * qu * 2.0 * cols / per_row));
    };
    const char *scan = std::getenv("SEDEM_COLUMN_SCAN");
    std::vector<double> fs{0.8, 1.25};
    if (scan) fs = {0.6, 0.8, 1.0, 1.1, 1.25, 1.5, 2.0};
    for (const double f : fs) {
        const int rows = rows_for(f);
        ASSERT_GT(rows, 8) << "q_u " << qu;
        ASSERT_LT(rows, 200) << "q_u " << qu;
        // Damping near critical for the column's slowest (axial) mode, whose frequency is about
        // w0 / rows: loaded without overshoot, yet free to collapse (a heavier damping caps the
        // speed of any collapse at g m / nu).
        BondedBlock col(cols, rows, T, -9.81, 2.0 * m * w0 / rows, false);
        const double h0 = col.top();
        const double base = col.weight() / col.width();
        col.sim.advance(3000.0 / w0 * rows / 20.0);
        const double drop = h0 - col.top();
        const std::size_t broken = col.sim.bond_breaks().size();
        if (scan) std::printf("q_u %g f %g rows %d drop %g of %g broken %zu of %zu\n", qu, base / qu, rows, drop, h0, broken, broken + col.sim.bonds().size());
        const double share = static_cast<double>(broken) / static_cast<double>(broken + col.sim.bonds().size());
        if (f < 1.0) {  // stands: settles elastically, a few bonds at the foot at most
            EXPECT_LT(drop, 0.01 * h0) << "base stress " << base / qu << " q_u";
            EXPECT_LT(share, 0.15) << "base stress " << base / qu << " q_u";
        } else {  // collapses: most bonds break and the column slumps
            EXPECT_GT(drop, 0.2 * h0) << "base stress " << base / qu << " q_u";
            EXPECT_GT(share, 0.5) << "base stress " << base / qu << " q_u";
        }
    }
}
