// Neighbour search (cells + Verlet skin) against brute force for a 1:10 size ratio, discs added
// and removed mid-run, discs leaving the domain, history carried across rebuilds, and the memory
// of effects that are off.
#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
std::uint64_t brute_force_contacts(const ParticleStore &p) {
    std::uint64_t c = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], R = p.radius[i] + p.radius[j];
            if (dx * dx + dy * dy < R * R) ++c;
        }
    return c;
}
}  // namespace

// A dense, agitated 1:10 polydisperse gas: at every step the contacts sedem sees are exactly the
// brute-force ones (no pair missed between rebuilds).
TEST(Neighbours, SizeRatioOneToTenMatchesBruteForce) {
    SimulationOptions o = options(effect::rotation, 0.0);
    o.domain_min[0] = o.domain_min[1] = -10;
    o.domain_max[0] = o.domain_max[1] = 70;
    Simulation s(o);
    s.add_material(material(1e6, 2e5, 0.3));
    const int box = s.add_body(0.3);
    const double walls[] = {0, 0, 60, 0, 60, 60, 0, 60};
    s.add_polyline(box, walls, 4, true);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> px, py, pr;
    while (px.size() < 400) {  // random, non-overlapping placement
        const bool big = px.size() % 20 == 0;
        const double r = big ? 2.0 : 0.2 + 0.1 * u(rng);  // 1:10
        const double x = 3 + 54 * u(rng), y = 3 + 54 * u(rng);
        bool free = true;
        for (std::size_t k = 0; k < px.size() && free; ++k) free = std::hypot(px[k] - x, py[k] - y) > pr[k] + r;
        if (!free) continue;
        px.push_back(x); py.push_back(y); pr.push_back(r);
        add_disc(s, x, y, r, 0, 8 * (u(rng) - 0.5), 8 * (u(rng) - 0.5));
    }
    std::uint64_t seen = 0;
    for (int k = 0; k < 3000; ++k) {
        s.step(1);
        const auto c = s.diagnostics().contacts;
        ASSERT_EQ(c, brute_force_contacts(s.particles())) << "step " << k;
        seen += c;
    }
    EXPECT_GT(seen, 1000u);                       // contacts really happened
    EXPECT_GT(s.diagnostics().rebuilds, 5u);      // and lists were rebuilt
    EXPECT_EQ(s.disc_count(), 400u);
}

// Discs added and removed at any step: ids stay unique and increasing, contacts stay exact.
TEST(Neighbours, AddAndRemoveMidRun) {
    Simulation s(options(effect::viscous_damping, -9.81, 100.0));
    s.add_material(material(1e7, 2e6, 0.5));
    const int floor = s.add_body(0.5);
    add_segment(s, floor, -100, 0, 100, 0);
    std::vector<std::uint64_t> ids;
    for (int k = 0; k < 30; ++k) ids.push_back(add_disc(s, -60 + 4.0 * k, 1.0 + (k % 3), 1.0));
    s.step(500);
    ids.push_back(add_disc(s, 0, 20, 1.5));
    EXPECT_EQ(ids.back(), 30u);
    s.step(1);
    const std::uint64_t rm[] = {ids[3], ids[17]};
    s.remove_discs(2, rm);
    EXPECT_EQ(s.disc_count(), 29u);
    s.step(500);
    EXPECT_EQ(s.diagnostics().contacts, brute_force_contacts(s.particles()));
    const auto &order = s.id_order();
    for (std::size_t k = 1; k < order.size(); ++k) EXPECT_LT(s.particles().id[order[k - 1]], s.particles().id[order[k]]);
    // Removing an id that is gone is an error and changes nothing.
    EXPECT_THROW(s.remove_discs(1, &rm[0]), Error);
    EXPECT_EQ(s.disc_count(), 29u);
}

// A disc sticking on a slope keeps its tangential spring across a rebuild forced by adding a
// far-away disc: its trajectory is the same as without the rebuild. (Dropping the history would
// leave m g sin(theta) unbalanced for a step and jolt it.)
TEST(Neighbours, ContactHistorySurvivesRebuild) {
    auto run = [](bool add_far_disc) {
        Simulation s(options(effect::normal_dashpot));
        s.add_material(material(1e8, 1e8 * 2 / 7, 0.5, 0.7));
        s.set_time_step(1e-4);
        const double th = 20 * M_PI / 180;
        const int b = s.add_body(0.5);
        add_segment(s, b, 0, 0, 200 * std::cos(th), 200 * std::sin(th));
        add_disc(s, 50 * std::cos(th) - std::sin(th), 50 * std::sin(th) + std::cos(th), 1.0);
        s.advance(2.0);
        const auto before = s.diagnostics().rebuilds;
        if (add_far_disc) add_disc(s, -5000, 5000, 1.0);
        s.advance(0.5);
        if (add_far_disc) EXPECT_GT(s.diagnostics().rebuilds, before);
        const auto &p = s.particles();
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.id[i] == 0) return std::make_pair(p.x[i], p.y[i]);
        return std::make_pair(double(NAN), double(NAN));
    };
    const auto plain = run(false), rebuilt = run(true);
    EXPECT_NEAR(rebuilt.first, plain.first, 1e-12);
    EXPECT_NEAR(rebuilt.second, plain.second, 1e-12);
}

namespace sedem {
// The private rebuild paths: by rows (the lists still match the rows; the stepper's rebuilds) and
// by disc ids (taken as if discs had been added or removed).
struct RebuildProbe {
    static void by_rows(Simulation &s) { s.rebuild(); }
    static void by_ids(Simulation &s) {
        s.snapshot_history();
        s.rebuild();
    }
    static void move(Simulation &s, std::size_t row, double x) { s.p_.x[row] = x; }
    static bool lists_match_rows(const Simulation &s) { return s.lists_valid_; }
    static const PairList &pairs(const Simulation &s) { return s.pairs_; }
    static const WallList &walls(const Simulation &s) { return s.walls_; }
};
}  // namespace sedem

namespace {
// 6,000 discs of radius 1 m, 200 to a row 2 m apart (rows row_step apart, every other one shifted
// by stagger), on a floor 400 m long, with `posts` vertical segments 2 m apart from x = 1 m: six
// blocks of the force pass.
std::unique_ptr<Simulation> layer_on_floor(std::uint32_t effects, int threads, int posts, double stagger, double row_step) {
    SimulationOptions o = options(effects, -9.81, 1e3);
    o.threads = threads;
    o.domain_min[0] = -10; o.domain_max[0] = 410;
    o.domain_min[1] = -10; o.domain_max[1] = 100;
    auto s = std::make_unique<Simulation>(o);
    s->add_material(material(1e7, 2e6, 0.5));
    const int b = s->add_body(0.4);
    add_segment(*s, b, -2, -1, 402, -1);
    for (int k = 0; k < posts; ++k) add_segment(*s, b, 1.0 + 2.0 * k, -1, 1.0 + 2.0 * k, 70);
    for (int k = 0; k < 6000; ++k) add_disc(*s, 2.0 * (k % 200) + stagger * (k / 200 % 2), row_step * (k / 200), 1.0);
    return s;
}
}  // namespace

// The force pass's blocks are cut at equal estimated cost (contacts.hpp), not at equal rows: a
// layer of 6,000 discs whose left tenth stands between vertical posts (two wall candidates a disc
// there) gets shorter blocks on the left, every block's cost within one 8-row step of the
// share, and the same state on 1 and 2 threads with these uneven blocks.
TEST(Neighbours, BlocksAreCutAtEqualCost) {
    auto make = [](int threads) { return layer_on_floor(effect::viscous_damping, threads, 20, 0.0, 2.0); };
    auto a = make(1);
    a->step(1);
    const PairList &pl = RebuildProbe::pairs(*a);
    const WallList &wl = RebuildProbe::walls(*a);
    const std::size_t n = a->disc_count();
    const std::vector<std::uint32_t> &bs = pl.block_start;
    ASSERT_EQ(bs.size(), PairList::block_count_for(n) + 1);
    ASSERT_EQ(bs.size(), 7u);
    EXPECT_EQ(bs.front(), 0u);
    EXPECT_EQ(bs.back(), n);
    auto cost = [&](std::size_t r0, std::size_t r1) {
        return PairList::row_cost * double(r1 - r0) + PairList::pair_cost * double(pl.start[r1] - pl.start[r0]) +
               PairList::wall_candidate_cost * double(wl.start[r1] - wl.start[r0]);
    };
    // A block's cost with its late rows (the layout's own: every block but the first has some).
    auto block_cost = [&](std::size_t b) {
        return cost(bs[b], bs[b + 1]) + PairList::late_row_cost * double(pl.block_late[b + 1] - pl.block_late[b]);
    };
    double step = 0.0;  // the largest cost of 8 consecutive rows: how finely a cut can fall
    for (std::size_t r = 0; r + 8 <= n; r += 8) step = std::max(step, cost(r, r + 8));
    double total = 0.0;
    for (std::size_t b = 0; b + 1 < bs.size(); ++b) total += block_cost(b);
    const double share = total / double(bs.size() - 1);
    ASSERT_EQ(pl.block_late.size(), bs.size());
    EXPECT_EQ(pl.block_late[1], 0u) << "the first block has no late rows";
    for (std::size_t b = 1; b + 1 < bs.size(); ++b) EXPECT_GT(pl.block_late[b + 1], pl.block_late[b]) << "block " << b;
    for (std::size_t b = 0; b + 1 < bs.size(); ++b) {
        if (b > 0) EXPECT_EQ(bs[b] % 8, 0u) << "block " << b;
        EXPECT_LT(bs[b], bs[b + 1]);
        // The cut is made with the late rows of a first cut without them; a cut that moves by up
        // to 8 rows changes which rows are late by up to a row of discs (16 here).
        EXPECT_NEAR(block_cost(b), share, step + 16 * PairList::late_row_cost) << "block " << b;
    }
    // The first block, which has no late rows, takes more of the other work than the rest: with
    // the late rows left out of the cut it would get too little.
    double others = 0.0;
    for (std::size_t b = 1; b + 1 < bs.size(); ++b) others += cost(bs[b], bs[b + 1]) / double(bs.size() - 2);
    EXPECT_GT(cost(bs[0], bs[1]), others + step) << "the late rows are not in the cut";
    EXPECT_GT(wl.start[bs[1]], 400u);  // the first block holds many of the posts' candidates
    EXPECT_LT(bs[1] - bs[0], (bs[4] - bs[3]) * 3 / 4) << "the block with the posts is not shorter";
    auto b2 = make(2);
    a->step(400);
    b2->step(401);
    EXPECT_EQ(a->particles().x, b2->particles().x);
    EXPECT_EQ(a->particles().vy, b2->particles().vy);
}

// A thread whose run of blocks is used up takes unclaimed blocks from another's run
// (stepper.hpp, PassSync); a block's sums do not depend on who sweeps it. Eight threads on the
// six blocks of 6,000 discs give two of them no run of their own, so they take blocks every pass
// they get to first (on a machine with fewer cores too, where the others wait their turn): the
// state after 300 steps is bitwise that of one thread, and blocks were taken over.
TEST(Neighbours, BlocksTakenOverByOtherThreadsGiveTheSameState) {
    auto make = [](int threads) { return layer_on_floor(effect::viscous_damping | effect::rotation, threads, 0, 0.1, 1.95); };
    auto one = make(1), eight = make(8);
    one->step(300);
    eight->step(300);
    ASSERT_EQ(RebuildProbe::pairs(*eight).block_start.size(), 7u);  // six blocks
    EXPECT_EQ(one->blocks_taken_over(), 0u);
    EXPECT_GT(eight->blocks_taken_over(), 0u) << "no thread took a block over: the test does not test it";
    EXPECT_EQ(one->particles().x, eight->particles().x);
    EXPECT_EQ(one->particles().y, eight->particles().y);
    EXPECT_EQ(one->particles().vx, eight->particles().vx);
    EXPECT_EQ(one->particles().omega, eight->particles().omega);
}

// A rebuild carries every live spring's history by the old rows of the discs, or (after discs
// were added or removed) by their ids. Both must give exactly the same lists, with discs leaving
// the domain in that very rebuild, walls in contact and loaded frictional springs; and the run
// goes on identically.
TEST(Neighbours, RebuildByRowsEqualsRebuildByIds) {
    auto make = [] {
        SimulationOptions o = options(effect::rotation);
        o.domain_min[0] = -60; o.domain_max[0] = 60;
        o.domain_min[1] = -10; o.domain_max[1] = 200;
        auto s = std::make_unique<Simulation>(o);
        s->add_material(material(1e7, 2e6, 0.5));
        const int b = s->add_body(0.4);
        const double floor[8] = {-40, 30, -40, 0, 40, 0, 40, 30};  // a box open at the top
        s->add_polyline(b, floor, 4, false);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> ur(0.8, 1.2), uj(-0.1, 0.1);
        for (int k = 0; k < 600; ++k) add_disc(*s, -36 + 2.6 * (k % 28) + uj(rng), 1.3 + 2.6 * (k / 28), ur(rng));
        s->step(3000);  // a settled pile, its springs loaded
        return s;
    };
    auto a = make(), b = make();
    // Two discs moved out of the box, as a drift that carries them out leaves them for the next
    // rebuild (the stepper's own check then runs it; here the probe does).
    const std::uint64_t lost_before = a->lost_count();
    for (Simulation *s : {a.get(), b.get()}) {
        RebuildProbe::move(*s, 17, -70.0);
        RebuildProbe::move(*s, 301, 75.0);
    }
    ASSERT_TRUE(RebuildProbe::lists_match_rows(*a));  // so this rebuild takes the row path
    RebuildProbe::by_rows(*a);
    RebuildProbe::by_ids(*b);
    EXPECT_EQ(a->lost_count(), lost_before + 2);  // removed in this very rebuild
    EXPECT_EQ(a->lost_count(), b->lost_count());
    const PairList &pa = RebuildProbe::pairs(*a), &pb = RebuildProbe::pairs(*b);
    ASSERT_EQ(pa.i, pb.i);
    ASSERT_EQ(pa.j, pb.j);
    std::size_t live = 0;
    ASSERT_EQ(pa.history_size, pb.history_size);
    ASSERT_EQ(pa.hist.size(), pa.size() * pa.history_size);
    for (std::size_t k = 0; k < pa.hist.size(); ++k) {
        EXPECT_EQ(pa.hist[k], pb.hist[k]) << "history value " << k;
        live += pa.hist[k] != 0.0;
    }
    EXPECT_GT(live, 500u);  // the comparison covers loaded springs
    const WallList &wa = RebuildProbe::walls(*a), &wb = RebuildProbe::walls(*b);
    ASSERT_EQ(wa.start, wb.start);
    ASSERT_EQ(wa.segment, wb.segment);
    EXPECT_EQ(wa.hist, wb.hist);
    EXPECT_EQ(wa.side, wb.side);
    std::size_t wall_live = 0;
    for (std::int8_t sd : wa.side) wall_live += sd != 0;
    EXPECT_GT(wall_live, 20u);
    a->step(500);
    b->step(500);
    EXPECT_EQ(a->particles().x, b->particles().x);
    EXPECT_EQ(a->particles().omega, b->particles().omega);
}

// A run of n steps equals n runs of one step, bitwise: a run starts with a drift of its own
// (stepper.hpp), which must do the arithmetic of the drift inside a pass, and the neighbour lists
// must be rebuilt at the same steps. A gas of discs in a closed box rebuilding every few dozen
// steps, stepped 8,000 times one at a time and in one call. (A host stepping one step per BMI
// update gets the state of a host asking for many.)
TEST(Neighbours, RunOfNStepsEqualsNRunsOfOneStep) {
    for (std::uint32_t eff : {0u, effect::rotation | effect::viscous_damping}) {
        auto make = [eff] {
            SimulationOptions o = options(eff, 0.0, (eff & effect::viscous_damping) ? 5.0 : 0.0);
            o.guard_interval_steps = 0;  // one run of 8,000 steps (the guard would cut it into runs of 100)
            auto s = std::make_unique<Simulation>(o);
            s->add_material(material(1e7, 2e6, 0.5));
            const int b = s->add_body(0.4);
            const double box[8] = {-30, 0, 30, 0, 30, 60, -30, 60};
            s->add_polyline(b, box, 4, true);
            std::mt19937 rng(9);
            std::uniform_real_distribution<double> ur(0.8, 1.2), uv(-1.0, 1.0);
            for (int k = 0; k < 300; ++k) {
                const double x = -27 + 2.7 * (k % 20), y = 2 + 3.5 * (k / 20);
                add_disc(*s, x, y, ur(rng), 0, uv(rng), uv(rng));
            }
            return s;
        };
        auto single = make(), run = make();
        const int steps = 8000;
        for (int k = 0; k < steps; ++k) single->step(1);
        run->step(steps);
        // ~0.2 m to travel before a rebuild at up to ~1.4 m/s and dt ~2.6 ms: dozens of steps each
        EXPECT_GT(single->rebuild_count(), 40u);
        EXPECT_EQ(run->rebuild_count(), single->rebuild_count());
        EXPECT_EQ(run->particles().x, single->particles().x);
        EXPECT_EQ(run->particles().vy, single->particles().vy);
        if (eff & effect::rotation) EXPECT_EQ(run->particles().omega, single->particles().omega);
    }
}

// The same with moving walls, on two threads: the passes between two rebuilds share one parallel
// region, whose thread 0 moves the bodies for the next step inside the pass, and every thread
// decides from the same figures when to leave it for a rebuild (stepper.hpp). A gas of 2,200 discs
// (two threads' worth) in a closed box that slides and turns faster than they move (so that the
// walls call for most rebuilds), stepped 3,000 times one at a time and in one call on two threads,
// and in one call on one thread: the same state, bitwise, the same rebuilds and the same walls.
// (Fails if the region's rebuild test leaves out the walls' displacement, or thread 0 does not
// move them: checked.)
TEST(Neighbours, RunOfNStepsEqualsNRunsOfOneStepWithMovingWallsOnTwoThreads) {
    auto make = [](int threads) {
        SimulationOptions o = options(effect::body_motion | effect::viscous_damping, 0.0, 1.0);
        o.guard_interval_steps = 0;
        o.threads = threads;
        o.domain_min[0] = o.domain_min[1] = -400;
        o.domain_max[0] = o.domain_max[1] = 400;
        auto s = std::make_unique<Simulation>(o);
        s->add_material(material(1e7, 2e6, 0.5));
        const int b = s->add_body(0.4);
        const double box[8] = {-80, 0, 80, 0, 80, 150, -80, 150};
        s->add_polyline(b, box, 4, true);
        s->set_body_motion(b, 2.0, -0.5, 0.003, 0.0, 75.0);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> ur(0.8, 1.2), uv(-0.1, 0.1);
        for (int k = 0; k < 2200; ++k) {
            const double x = -77 + 2.8 * (k % 55), y = 2 + 3.5 * (k / 55);
            add_disc(*s, x, y, ur(rng), 0, uv(rng), uv(rng));
        }
        return s;
    };
    auto single = make(2), run = make(2), one = make(1);
    const int steps = 3000;
    for (int k = 0; k < steps; ++k) single->step(1);
    run->step(steps);
    one->step(steps);
    EXPECT_GT(run->rebuild_count(), 20u);
    for (const Simulation *s : {run.get(), one.get()}) {
        EXPECT_EQ(s->rebuild_count(), single->rebuild_count());
        EXPECT_EQ(s->step_count(), single->step_count());
        EXPECT_EQ(s->time(), single->time());
        EXPECT_EQ(s->particles().x, single->particles().x);
        EXPECT_EQ(s->particles().vy, single->particles().vy);
        EXPECT_EQ(s->particles().fx, single->particles().fx);
        EXPECT_EQ(s->segments().ax, single->segments().ax);
        EXPECT_EQ(s->segments().by, single->segments().by);
    }
}

// Discs that leave the domain box are removed and counted, never left as NaN.
TEST(Neighbours, DiscsLeavingTheDomainAreRemovedAndCounted) {
    SimulationOptions o = options(0);
    o.domain_min[0] = o.domain_min[1] = -100;
    o.domain_max[0] = o.domain_max[1] = 100;
    Simulation s(o);
    s.add_material(material(1e7, 2e6, 0.5));
    const int floor = s.add_body(0.5);
    add_segment(s, floor, -20, 0, 20, 0);
    add_disc(s, 0, 1, 1.0);                  // rests on the floor
    add_disc(s, 50, 10, 1.0);                // falls past the floor's end, out of the box
    add_disc(s, -10, 50, 1.0, 0, -300, 0);   // flies out sideways
    s.advance(10.0);
    EXPECT_EQ(s.disc_count(), 1u);
    EXPECT_EQ(s.lost_count(), 2u);
    EXPECT_TRUE(std::isfinite(s.particles().y[0]));
    EXPECT_EQ(s.particles().id[0], 0u);
}

// An effect that is off allocates nothing: rotation arrays and per-pair torques exist only with
// rotation on, dissipation arrays only with energy tracking.
TEST(Effects, OffEffectsHoldNoMemory) {
    auto build = [](std::uint32_t eff) {
        auto s = std::make_unique<Simulation>(options(eff));
        s->add_material(material(1e7, 2e6, 0.5));
        for (int k = 0; k < 500; ++k) add_disc(*s, 2.1 * (k % 25), 2.1 * (k / 25), 1.0);
        s->step(1);
        return s;
    };
    const auto plain = build(0), rot = build(effect::rotation), energy = build(effect::energy_tracking);
    EXPECT_EQ(plain->particles().angle.capacity(), 0u);
    EXPECT_EQ(plain->particles().omega.capacity(), 0u);
    EXPECT_EQ(plain->particles().dissipated.capacity(), 0u);
    EXPECT_EQ(rot->particles().omega.size(), 500u);
    const std::size_t m0 = plain->diagnostics().memory_bytes;
    // Rotation: 4 doubles per disc (angle, omega, torque, 1/I) plus 2 per neighbour pair.
    EXPECT_GE(rot->diagnostics().memory_bytes, m0 + 4 * 8 * 500);
    EXPECT_GE(energy->diagnostics().memory_bytes, m0 + 8 * 500);
    EXPECT_TRUE(std::isnan(plain->diagnostics().dissipated));
}

TEST(Effects, EachCombinationRunsItsOwnLoop) {
    // Every combination that can run steps a small pile without error and stays finite; the others
    // (rolling resistance without rotation) are refused at creation.
    int valid = 0;
    for (std::uint32_t eff = 0; eff <= effect::all; ++eff) {
        if (!effect::valid(eff)) {
            EXPECT_THROW(Simulation(options(eff)), Error) << "effects " << eff;
            continue;
        }
        ++valid;
        Simulation s(options(eff, -9.81, (eff & effect::viscous_damping) ? 50.0 : 0.0));
        Material m = material(1e7, 2e6, 0.5, (eff & effect::normal_dashpot) ? 0.3 : 0.0);
        if (eff & effect::rolling_resistance) m.rolling_friction = 0.2;
        s.add_material(m);
        const int b = s.add_body(0.5);
        add_segment(s, b, -20, 0, 20, 0);
        if (eff & effect::body_motion) {
            s.set_body_motion(b, 0.1, 0.0, 0.0, 0.0, 0.0);
        } else {
            EXPECT_THROW(s.set_body_motion(b, 0.1, 0.0, 0.0, 0.0, 0.0), Error);
        }
        for (int k = 0; k < 20; ++k) add_disc(s, -10 + 2.05 * (k % 10), 1 + 2.05 * (k / 10), 1.0);
        s.step(2000);
        for (double y : s.particles().y) ASSERT_TRUE(std::isfinite(y)) << "effects " << eff;
        EXPECT_EQ(s.disc_count(), 20u) << "effects " << eff;
    }
    EXPECT_EQ(valid, 96);  // rolling resistance needs rotation: 3/4 of 2^7
}
