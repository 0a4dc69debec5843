// The block layout of the force pass (lib/core/stepper.hpp): pair forces computed per block, the
// reactions scattered within a block, and the "late" rows that pairs from an earlier block act on,
// finished after every block. Checked against a brute-force sum over all pairs on a scene of three
// blocks, on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <vector>

#include "core/contacts.hpp"
#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
struct Disc {
    double x, y, r;
};

// Discs scattered in a 600 x 300 m box, overlapping their neighbours, a floor under them.
std::vector<Disc> scattered(std::size_t n) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(0.0, 600.0), uy(0.5, 300.0), ur(2.0, 3.0);
    std::vector<Disc> d(n);
    for (auto &q : d) q = {ux(rng), uy(rng), ur(rng)};
    return d;
}

// Discs on a jittered 5.4 m grid (100 x 60), nearly touching: they settle and pile up on the floor.
std::vector<Disc> falling(std::size_t n) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> uj(-0.2, 0.2), ur(2.0, 2.6);
    std::vector<Disc> d(n);
    for (std::size_t k = 0; k < n; ++k) d[k] = {5.4 * (k % 100) + uj(rng), 3.0 + 5.4 * (k / 100) + uj(rng), ur(rng)};
    return d;
}

// Adds to fx, fy the normal spring force K_n (R - d) of every overlapping pair, by brute force
// (every tangential spring is unstretched at the first evaluation).
void add_pair_forces(const std::vector<Disc> &d, double kn, std::vector<double> &fx, std::vector<double> &fy) {
    for (std::size_t a = 0; a < d.size(); ++a)
        for (std::size_t b = a + 1; b < d.size(); ++b) {
            const double dx = d[b].x - d[a].x, dy = d[b].y - d[a].y;
            const double R = d[a].r + d[b].r, d2 = dx * dx + dy * dy;
            if (d2 >= R * R) continue;
            const double dist = std::sqrt(d2), f = kn * (R - dist);
            fx[a] -= f * dx / dist; fy[a] -= f * dy / dist;
            fx[b] += f * dx / dist; fy[b] += f * dy / dist;
        }
}

double largest_force(const std::vector<double> &fx, const std::vector<double> &fy) {
    double fmax = 0.0;
    for (std::size_t a = 0; a < fx.size(); ++a) fmax = std::max(fmax, std::hypot(fx[a], fy[a]));
    return fmax;
}

// The largest difference between the simulator's force on each disc (found by its id) and fx, fy.
double worst_force_error(const Simulation &s, const std::vector<std::uint64_t> &ids, const std::vector<double> &fx,
                         const std::vector<double> &fy) {
    std::unordered_map<std::uint64_t, std::size_t> row;
    const ParticleStore &p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i) row[p.id[i]] = i;
    double worst = 0.0;
    for (std::size_t a = 0; a < ids.size(); ++a) {
        const std::size_t i = row.at(ids[a]);
        worst = std::max(worst, std::hypot(p.fx[i] - fx[a], p.fy[i] - fy[a]));
    }
    return worst;
}
}  // namespace

// At the first evaluation every tangential spring is unstretched, so each disc's force is gravity
// plus K_n times the overlap of every disc it overlaps (along the line of centres) plus the floor's
// K_n (r - y). The pass must give exactly that sum for every disc, wherever the blocks cut, to
// within rounding (1e-9 of the largest force).
TEST(ForcePass, MatchesABruteForceSumAcrossBlocks) {
    const std::size_t n = 6000;  // six blocks of 1,000 rows
    ASSERT_GT(PairList::block_count_for(n), 2u);
    const std::vector<Disc> discs = scattered(n);
    const double kn = 1e7, g = -9.81;
    for (int threads : {1, 2}) {
        SimulationOptions o = options(effect::viscous_damping, g);
        o.threads = threads;
        Simulation s(o);
        s.add_material(material(kn, 0.3 * kn, 0.5));
        const int floor = s.add_body(0.5);
        add_segment(s, floor, -50, 0, 650, 0);
        std::vector<std::uint64_t> ids;
        for (const Disc &q : discs) ids.push_back(add_disc(s, q.x, q.y, q.r));
        s.step(0);  // builds the lists and evaluates the forces of the starting state

        std::vector<double> fx(n, 0.0), fy(n, 0.0);
        for (std::size_t a = 0; a < n; ++a) {
            fy[a] += disc_mass(discs[a].r) * g;
            if (discs[a].y < discs[a].r) fy[a] += kn * (discs[a].r - discs[a].y);
        }
        add_pair_forces(discs, kn, fx, fy);
        const double fmax = largest_force(fx, fy);
        const double worst = worst_force_error(s, ids, fx, fy);
        EXPECT_LT(worst, 1e-9 * fmax) << threads << " thread(s), largest force " << fmax << " N/m";
        EXPECT_GT(s.diagnostics().contacts, n);  // the scene really is packed
    }
}

// The pass evaluates a block's disc-segment candidates in one vectorised loop and adds each to
// its disc. On a 6,000-disc lattice (six blocks) cut by a zigzag polyline (shared vertices) and
// by a free segment of another body, every disc's force at the first evaluation must equal gravity
// plus K_n (r - d) along the normal for every segment it touches, found here by brute force over
// all segments with the rules written out plainly (boundaries/wall_contact.hpp): the closest
// point, a zero-radius cap at a free end, a shared vertex felt once (the segment ending there
// leaves it to the next, which leaves it to its predecessor's interior when the disc lies beside
// it). Besides a jittered lattice, one disc sits just outside every vertex and free end, where the
// vertex is the closest point; the discs' own contacts are summed by brute force too.
TEST(ForcePass, WallForcesMatchABruteForceSumOverEverySegment) {
    const std::size_t cols = 300, rows = 20;
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> uj(-0.25, 0.25);
    std::vector<Disc> discs;
    for (std::size_t k = 0; k < cols * rows; ++k) discs.push_back({2.6 * (k % cols) + uj(rng), 2.6 * (k / cols) + uj(rng), 1.0});
    std::vector<double> zigzag;  // vertices every 26 m, alternating between y = 6 and y = 40
    for (int v = 0; v <= 30; ++v) {
        zigzag.push_back(26.0 * v - 1.0);
        zigzag.push_back(v % 2 == 0 ? 6.0 : 40.0);
        discs.push_back({26.0 * v - 1.0 + uj(rng), v % 2 == 0 ? 5.3 : 40.7, 1.0});  // outside the vertex
    }
    discs.push_back({99.4, -3.3, 1.0});  // beyond the free segment's ends
    discs.push_back({500.5, 52.4, 1.0});
    const std::size_t n = discs.size();
    ASSERT_GT(PairList::block_count_for(n), 2u);
    struct Seg {
        double ax, ay, bx, by;
        int prev, next;
    };
    std::vector<Seg> segs;
    for (int v = 0; v < 30; ++v)
        segs.push_back({zigzag[2 * v], zigzag[2 * v + 1], zigzag[2 * v + 2], zigzag[2 * v + 3], v - 1, v + 1 < 30 ? v + 1 : -1});
    segs.push_back({100.0, -3.0, 500.0, 52.0, -1, -1});
    const double kn = 1e7, g = -9.81;
    // The reference: the force of segment t on disc q, by the rules above.
    auto closest = [](const Seg &t, double px, double py, double &u) {
        const double ex = t.bx - t.ax, ey = t.by - t.ay;
        u = ((px - t.ax) * ex + (py - t.ay) * ey) / (ex * ex + ey * ey);
        const double uc = std::min(1.0, std::max(0.0, u));
        return std::pair<double, double>{t.ax + uc * ex, t.ay + uc * ey};
    };
    std::vector<double> fx(n, 0.0), fy(n, 0.0);
    add_pair_forces(discs, kn, fx, fy);
    std::size_t touching = 0, at_vertex = 0;
    for (std::size_t a = 0; a < n; ++a) {
        const Disc &q = discs[a];
        fy[a] += disc_mass(q.r) * g;
        for (const Seg &t : segs) {
            double u;
            const auto [cx, cy] = closest(t, q.x, q.y, u);
            const double dx = q.x - cx, dy = q.y - cy, d = std::hypot(dx, dy);
            if (d >= q.r) continue;
            if (u >= 1.0 && t.next >= 0) continue;  // the next segment's vertex
            if (u <= 0.0 && t.prev >= 0) {
                double uq;
                closest(segs[t.prev], q.x, q.y, uq);
                if (uq > 0.0 && uq < 1.0) continue;  // beside the predecessor's interior
            }
            fx[a] += kn * (q.r - d) * dx / d;
            fy[a] += kn * (q.r - d) * dy / d;
            ++touching;
            if (u <= 0.0 || u >= 1.0) ++at_vertex;
        }
    }
    ASSERT_GT(touching, 500u);  // the scene really exercises the walls, their ends and vertices
    ASSERT_GT(at_vertex, 30u);
    const double fmax = largest_force(fx, fy);
    for (int threads : {1, 2}) {
        SimulationOptions o = options(effect::viscous_damping, g);
        o.threads = threads;
        Simulation s(o);
        s.add_material(material(kn, 0.3 * kn, 0.5));
        s.add_polyline(s.add_body(0.5), zigzag.data(), zigzag.size() / 2, false);
        add_segment(s, s.add_body(0.3), segs.back().ax, segs.back().ay, segs.back().bx, segs.back().by);
        std::vector<std::uint64_t> ids;
        for (const Disc &q : discs) ids.push_back(add_disc(s, q.x, q.y, q.r));
        s.step(0);
        const double worst = worst_force_error(s, ids, fx, fy);
        EXPECT_LT(worst, 1e-9 * fmax) << threads << " thread(s), largest force " << fmax << " N/m";
        EXPECT_EQ(s.diagnostics().boundary_contacts, touching);
    }
}

// The late rows are exercised only if pairs cross block boundaries; and stepping the same scene on
// 1 and 2 threads gives bitwise the same state (friction, walls and rebuilds included).
TEST(ForcePass, SameStateOnOneAndTwoThreadsWithCrossBlockPairs) {
    const std::vector<Disc> discs = falling(6000);
    std::vector<std::vector<double>> state;
    for (int threads : {1, 2}) {
        SimulationOptions o = options(effect::viscous_damping | effect::rotation, -9.81, 1e3);
        o.threads = threads;
        Simulation s(o);
        s.add_material(material(1e8, 0.3e8, 0.5));
        const int floor = s.add_body(0.5);
        add_segment(s, floor, -50, 0, 650, 0);
        for (const Disc &q : discs) add_disc(s, q.x, q.y, q.r);
        s.step(3000);
        EXPECT_GT(s.diagnostics().contacts, 3000u);
        EXPECT_GT(s.diagnostics().rebuilds, 1u);
        const ParticleStore &p = s.particles();
        std::vector<double> v;
        for (std::uint32_t i : s.id_order()) v.insert(v.end(), {p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i]});
        state.push_back(v);
    }
    ASSERT_EQ(state[0].size(), state[1].size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < state[0].size(); ++k) differ += state[0][k] != state[1][k];
    EXPECT_EQ(differ, 0u);
}

// With rotation, every pair's forces and torques are equal and opposite about any point: for
// lever arms that sum to the centre distance, sum_i (tau_i + (x_i - c) x F_i) = 0 and
// sum_i F_i = 0 exactly, up to rounding. A cross-block pair whose force or torque the late rows
// lost or counted twice breaks both by far more than rounding. Discs thrown at each other (random
// velocities, no gravity, no walls, no damping) so that the tangential springs are stretched and
// slipping when the forces are compared.
TEST(ForcePass, ForcesAndTorquesBalanceAcrossBlocks) {
    const std::size_t n = 6000;
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> ur(2.0, 2.6);
    std::normal_distribution<double> uv(0.0, 2.0);
    std::vector<Disc> discs(n);  // a 100 x 60 grid of 4.8 m: neighbours overlap by up to 0.4 m
    for (std::size_t k = 0; k < n; ++k) discs[k] = {4.8 * (k % 100), 4.8 * (k / 100), ur(rng)};
    for (int threads : {1, 2}) {
        SimulationOptions o = options(effect::rotation, 0.0);
        o.threads = threads;
        Simulation s(o);
        s.add_material(material(1e8, 0.3e8, 0.5));
        for (const Disc &q : discs) add_disc(s, q.x, q.y, q.r, 0, uv(rng), uv(rng));
        s.step(50);
        ASSERT_GT(s.diagnostics().contacts, n / 4);
        const ParticleStore &p = s.particles();
        const double cx = 240.0, cy = 144.0;  // the middle of the grid
        double fx = 0.0, fy = 0.0, moment = 0.0, fscale = 0.0, mscale = 0.0, tmax = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double arm = (p.x[i] - cx) * p.fy[i] - (p.y[i] - cy) * p.fx[i];
            fx += p.fx[i];
            fy += p.fy[i];
            moment += p.torque[i] + arm;
            fscale += std::hypot(p.fx[i], p.fy[i]);
            mscale += std::fabs(p.torque[i]) + std::fabs(arm);
            tmax = std::max(tmax, std::fabs(p.torque[i]));
        }
        ASSERT_GT(tmax, 0.0) << "no tangential force: the test would not see a lost torque";
        EXPECT_LT(std::hypot(fx, fy), 1e-12 * fscale) << threads << " thread(s)";
        EXPECT_LT(std::fabs(moment), 1e-12 * mscale) << threads << " thread(s)";
    }
}
