// 5,000 polydisperse discs poured onto a floor come to rest, and the result is bitwise the same
// on 1 and 2 threads (sedem's documented determinism).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "helpers.hpp"

using namespace sedem;
using namespace sedem::test;

namespace {
struct PourResult {
    std::vector<double> x, y;
    std::uint64_t lost;
    std::size_t count;
    double released, kinetic, max_overlap;
};

PourResult pour(int threads) {
    SimulationOptions o = options(effect::normal_dashpot | effect::viscous_damping, -9.81, 2000.0);
    o.threads = threads;
    o.domain_min[0] = -20; o.domain_min[1] = -20;
    o.domain_max[0] = 320; o.domain_max[1] = 200;
    o.time_step_safety = 0.2;
    Simulation s(o);
    s.add_material(material(1e8, 1e8 * 2 / 7, 0.5, 0.3));
    const int box = s.add_body(0.5);
    const double walls[] = {0, 180, 0, 0, 300, 0, 300, 180};
    s.add_polyline(box, walls, 4, false);
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> xy, r;
    std::vector<std::int32_t> m;
    for (int k = 0; k < 5000; ++k) {  // 140 columns x 36 rows on a 2.1 m lattice, jittered
        xy.push_back(1.2 + 2.1 * (k % 140) + 0.05 * u(rng));
        xy.push_back(1.2 + 2.1 * (k / 140));
        r.push_back(0.5 + 0.5 * u(rng));  // radius 0.5-1.0 m
        m.push_back(0);
    }
    s.add_discs(5000, xy.data(), r.data(), m.data(), nullptr, nullptr);
    const double e0 = mechanical_energy(s);
    s.advance(25.0);
    const Diagnostics d = s.diagnostics();
    PourResult out;
    const auto &order = s.id_order();
    for (auto row : order) { out.x.push_back(s.particles().x[row]); out.y.push_back(s.particles().y[row]); }
    out.lost = s.lost_count();
    out.count = s.disc_count();
    out.released = e0 - (d.kinetic + d.elastic + d.gravitational);
    out.kinetic = d.kinetic;
    out.max_overlap = d.max_overlap_ratio;
    return out;
}
}  // namespace

TEST(Pour, FiveThousandDiscsComeToRestIdenticallyOnOneAndTwoThreads) {
    const PourResult a = pour(1);
    std::printf("pour: KE/released %.3e, max overlap/r %.4f, lost %llu\n", a.kinetic / a.released, a.max_overlap,
                static_cast<unsigned long long>(a.lost));
    // Stated criteria: kinetic energy below 1e-6 of the potential energy released, max overlap
    // below 5% of the smaller radius, no disc lost.
    EXPECT_EQ(a.count, 5000u);
    EXPECT_EQ(a.lost, 0u);
    EXPECT_GT(a.released, 0.0);
    EXPECT_LT(a.kinetic, 1e-6 * a.released);
    EXPECT_LT(a.max_overlap, 0.05);
    const PourResult b = pour(2);
    ASSERT_EQ(b.x.size(), a.x.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.x.size(); ++k) differ += (a.x[k] != b.x[k]) || (a.y[k] != b.y[k]);
    EXPECT_EQ(differ, 0u) << "discs whose position differs between 1 and 2 threads";
}
