// Package placement (lib/deposition): never overlapping, always touching, beneath sea level,
// landward first, area balance, radius distributions, basinal placement, full basins reported.
#include <gtest/gtest.h>

#include <cmath>

#include "deposition/planner.hpp"

using namespace sedem::deposition;

namespace {
// A box basin: land at z = 20 for x < 0, floor at z = -100 from x = 0 to 1000, far wall.
Obstacles box_basin() {
    Obstacles o;
    o.segments = {-500, 20, 0, 20, 0, 20, 0, -100, 0, -100, 1000, -100, 1000, -100, 1000, 50};
    return o;
}

double segment_distance(double px, double pz, const double *s) {
    const double ex = s[2] - s[0], ez = s[3] - s[1];
    double u = ((px - s[0]) * ex + (pz - s[1]) * ez) / (ex * ex + ez * ez);
    u = std::clamp(u, 0.0, 1.0);
    return std::hypot(px - (s[0] + u * ex), pz - (s[1] + u * ez));
}

// Smallest gap of disc k to everything placed before it and to the segments (m; < 0 = overlap).
double min_gap(const Obstacles &o, const std::vector<Placement> &placed, std::size_t k) {
    double g = INFINITY;
    const Placement &p = placed[k];
    for (std::size_t j = 0; j < k; ++j) g = std::min(g, std::hypot(p.x - placed[j].x, p.z - placed[j].z) - p.r - placed[j].r);
    for (std::size_t s = 0; s + 4 <= o.segments.size(); s += 4) g = std::min(g, segment_distance(p.x, p.z, &o.segments[s]) - p.r);
    return g;
}
}  // namespace

TEST(Deposition, ShorelinePlacementTouchesNeverOverlapsStaysSubmerged) {
    const Obstacles o = box_basin();
    SurfacePlanner planner(o, -500, 1000, 15.625);
    std::mt19937_64 rng(7);
    PackageRequest req;
    req.area = 30000.0;
    req.radius = RadiusSampler::truncated_exponential(6.25, 15.625, 7.71);
    req.sea_level = 0.0;
    const PackageResult res = fill_package(planner, req, rng);
    ASSERT_TRUE(res.complete);
    ASSERT_GT(res.placed.size(), 100u);
    for (std::size_t k = 0; k < res.placed.size(); ++k) {
        const double g = min_gap(o, res.placed, k);
        EXPECT_GE(g, -1e-9) << "disc " << k << " overlaps";   // never overlapping
        EXPECT_LE(g, 1e-9) << "disc " << k << " touches nothing";  // always touching
        EXPECT_LE(res.placed[k].z + res.placed[k].r, req.sea_level + 1e-12) << "disc " << k << " above sea level";
    }
}

TEST(Deposition, FillsLandwardFirst) {
    const Obstacles o = box_basin();
    SurfacePlanner planner(o, -500, 1000, 15.625);
    std::mt19937_64 rng(8);
    PackageRequest req;
    req.area = 40000.0;
    req.radius = RadiusSampler::uniform(10.0, 10.0);
    const PackageResult res = fill_package(planner, req, rng);
    ASSERT_TRUE(res.complete);
    // The first disc rests on the floor against the shoreline (the basin's landward wall at x = 0),
    // within one scan step (a quarter radius) of touching it.
    EXPECT_NEAR(res.placed[0].z, -100 + 10.0, 1e-9);
    EXPECT_GE(res.placed[0].x, 10.0);
    EXPECT_LE(res.placed[0].x, 10.0 + 2.5 + 1e-9);
    // Progradation: no disc lands seaward of an unfilled column landward of it, so the most
    // seaward x reached grows by at most about a disc diameter per disc.
    double front = res.placed[0].x;
    for (std::size_t k = 1; k < res.placed.size(); ++k) {
        EXPECT_LE(res.placed[k].x, front + 2 * 10.0 + 1e-9) << "disc " << k;
        front = std::max(front, res.placed[k].x);
    }
    // 40,000 m^2 fills ~1/3 of the 100 m x 1000 m basin: the fill stays in the landward part.
    EXPECT_LT(front, 700.0);
}

TEST(Deposition, PackageAreaWithinOneDisc) {
    const Obstacles o = box_basin();
    SurfacePlanner planner(o, -500, 1000, 15.625);
    std::mt19937_64 rng(9);
    PackageRequest req;
    req.area = 5000.0;
    req.radius = RadiusSampler::truncated_exponential(6.25, 15.625, 7.71);
    const PackageResult res = fill_package(planner, req, rng);
    EXPECT_GE(res.area_placed, req.area);
    EXPECT_LT(res.area_placed, req.area + M_PI * 15.625 * 15.625);
    double sum = 0;
    for (const auto &p : res.placed) sum += M_PI * p.r * p.r;
    EXPECT_DOUBLE_EQ(sum, res.area_placed);
}

TEST(Deposition, FullBasinIsReported) {
    const Obstacles o = box_basin();
    SurfacePlanner planner(o, -500, 1000, 15.625);
    std::mt19937_64 rng(10);
    PackageRequest req;
    req.area = 1e6;  // ten times what the basin holds
    req.radius = RadiusSampler::uniform(12.0, 15.0);
    const PackageResult res = fill_package(planner, req, rng);
    EXPECT_FALSE(res.complete);
    EXPECT_LT(res.area_placed, 1e5);
    EXPECT_GT(res.area_placed, 3e4);
}

TEST(Deposition, WaveBasePlacementStaysBelowWaveBaseInRange) {
    const Obstacles o = box_basin();
    SurfacePlanner planner(o, -500, 1000, 15.625);
    std::mt19937_64 rng(11);
    PackageRequest req;
    req.area = 8000.0;
    req.radius = RadiusSampler::uniform(6.25, 15.625);
    req.wave_base_rule = true;
    req.wave_base = 30.0;
    req.x0 = 400;
    req.x1 = 900;
    const PackageResult res = fill_package(planner, req, rng);
    ASSERT_TRUE(res.complete);
    for (const auto &p : res.placed) {
        EXPECT_LE(p.z + p.r, -30.0 + 1e-12);
        EXPECT_GE(p.x, 400.0);
        EXPECT_LE(p.x, 900.0);
    }
}

TEST(Deposition, RadiusDistributions) {
    std::mt19937_64 rng(12);
    // The paper's discs: 6.25-15.625 m with mean 7.71 m.
    const RadiusSampler paper = RadiusSampler::truncated_exponential(6.25, 15.625, 7.71);
    EXPECT_NEAR(paper.mean(), 7.71, 1e-9);
    double sum = 0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
        const double r = paper(rng);
        ASSERT_GE(r, 6.25);
        ASSERT_LE(r, 15.625);
        sum += r;
    }
    EXPECT_NEAR(sum / n, 7.71, 0.01);  // 3 standard errors is ~0.01 m
    const RadiusSampler d = RadiusSampler::discrete({5.0, 10.0}, {3.0, 1.0});
    EXPECT_DOUBLE_EQ(d.mean(), 6.25);
    int small = 0;
    for (int k = 0; k < 10000; ++k) small += d(rng) == 5.0;
    EXPECT_NEAR(small / 10000.0, 0.75, 0.015);
}

// Nothing is placed beyond the end of the basement (where a disc would fall out of the model),
// even where the water is deep enough and a disc across a wall offers a rest.
TEST(Deposition, OnlyOverTheBasement) {
    Obstacles o;
    o.segments = {-300, 200, -300, 0, -300, 0, 300, 0};  // a landward wall at x = -300 and a floor
    o.x = {-280};  // a disc against the wall, just inside
    o.z = {20};
    o.r = {20};
    SurfacePlanner planner(o, -400, 300, 20);
    EXPECT_FALSE(planner.over_basement(-350));
    EXPECT_TRUE(planner.over_basement(0));
    EXPECT_NEAR(planner.shoreline(100.0, 1), -300, 20 * 0.25 + 1e-9);
    Placement p;
    ASSERT_TRUE(planner.place_shoreline(15.0, 100.0, 1, p));
    EXPECT_GT(p.x, -300.0);
}
