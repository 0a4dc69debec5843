// Failure depth (lib/analysis/failure) of a wedge of discs whose surface is known exactly: a deep
// scoop-shaped band, a skin-deep avalanche band, a cluster too small to be a band, a band landward
// of the zone, both directions, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/failure.hpp"
#include "core/error.hpp"

using namespace sedem::analysis;

namespace {

constexpr double kR = 5.0;  // disc radius (m); square lattice of spacing 2 kR
const double kTan = std::tan(30.0 * M_PI / 180.0);
constexpr double kBrink = 1000.0, kHeight = 300.0;
const double kToe = kBrink + kHeight / kTan;  // 1519.6 m

// Flat top z = 0 to x = 1000, a 30 degree front down to z = -300, a floor beyond.
double surface(double x) { return x <= kBrink ? 0.0 : std::max(-kHeight, -(x - kBrink) * kTan); }

struct Wedge {
    std::vector<double> xz, r, strain;
    std::vector<double> px, pz;
    double mirror = 1.0;

    // Discs on a lattice whose tops lie under the surface; profile every 1 m; background strain.
    explicit Wedge(double m = 1.0) : mirror(m) {
        for (double x = kR; x < 2000.0; x += 2 * kR)
            for (double z = -kHeight - 200.0 + kR; z + kR <= surface(x); z += 2 * kR) {
                xz.push_back(m * x);
                xz.push_back(z);
                r.push_back(kR);
                strain.push_back(0.001);
            }
        for (int k = 0; k <= 2000; ++k) {
            const int j = m > 0 ? k : 2000 - k;
            px.push_back(m * j);
            pz.push_back(surface(j));
        }
    }
    std::size_t n() const { return r.size(); }
    double x(std::size_t i) const { return mirror * xz[2 * i]; }  // unmirrored
    double z(std::size_t i) const { return xz[2 * i + 1]; }

    // Marks discs within kR * 1.1 of a curve given by samples (unmirrored coordinates).
    void mark(const std::vector<std::pair<double, double>> &curve, double value) {
        for (std::size_t i = 0; i < n(); ++i)
            for (const auto &[cx, cz] : curve)
                if (std::hypot(x(i) - cx, z(i) - cz) <= 1.1 * kR) {
                    strain[i] = value;
                    break;
                }
    }
    Failure measure(const FailureOptions &o, double brink = kBrink, double toe = kToe) const {
        FailureInput in;
        in.n_discs = n();
        in.disc_xz = xz.data();
        in.radii = r.data();
        in.shear_strain = strain.data();
        in.n_profile = px.size();
        in.profile_x = px.data();
        in.profile_z = pz.data();
        in.brink_x_m = mirror * brink;
        in.toe_x_m = mirror * toe;
        in.front_height_m = kHeight;
        return measure_failure_depth(in, o);
    }
};

// A circular scoop from the topset behind the brink to the foreset: centre (xc, zc), radius R,
// the part of the circle below the surface. Its greatest depth below the surface, sampled finely.
struct Scoop {
    std::vector<std::pair<double, double>> curve;
    double max_depth = 0;
    Scoop(double xc, double zc, double R) {
        for (double a = -M_PI; a <= 0; a += 0.002) {
            const double x = xc + R * std::cos(a), z = zc + R * std::sin(a);
            if (z > surface(x)) continue;
            curve.emplace_back(x, z);
            max_depth = std::max(max_depth, surface(x) - z);
        }
    }
};

TEST(Failure, DeepScoopIsMeasuredToWithinADisc) {
    Wedge w;
    const Scoop s(1150.0, 120.0, 330.0);  // from x ~ 870 on the topset to the mid foreset
    ASSERT_GT(s.max_depth, 100.0);
    w.mark(s.curve, 0.2);
    const Failure f = w.measure(FailureOptions{});
    ASSERT_TRUE(f.flags & failure_flag::front);
    ASSERT_TRUE(f.flags & failure_flag::band);
    EXPECT_NEAR(f.depth_m, s.max_depth, 1.5 * kR);
    EXPECT_NEAR(f.depth_fraction, f.depth_m / kHeight, 1e-12);
    EXPECT_EQ(f.bands, 1u);
    EXPECT_GT(f.band_discs, 30u);
    EXPECT_NEAR(f.min_band_extent_used_m, 10 * kR, 1e-9);
    EXPECT_GE(f.deepest_x_m, f.band_x_min_m);
    EXPECT_LE(f.deepest_x_m, f.band_x_max_m);
    EXPECT_NEAR(surface(f.deepest_x_m) - f.deepest_z_m, f.depth_m, 1e-9);
}

TEST(Failure, AvalancheBandIsSkinDeep) {
    Wedge w;
    std::vector<std::pair<double, double>> skin;  // one disc under the foreset surface
    for (double x = kBrink + 20; x < kToe - 20; x += 1.0) skin.emplace_back(x, surface(x) - 2 * kR);
    w.mark(skin, 0.5);
    const Failure f = w.measure(FailureOptions{});
    ASSERT_TRUE(f.flags & failure_flag::band);
    EXPECT_LT(f.depth_m, 4 * kR);
    EXPECT_LT(f.depth_fraction, 0.07);
}

TEST(Failure, DeepestOfSeveralBandsAndSmallClustersIgnored) {
    Wedge w;
    std::vector<std::pair<double, double>> skin;
    for (double x = kBrink + 20; x < kToe - 20; x += 1.0) skin.emplace_back(x, surface(x) - 2 * kR);
    w.mark(skin, 0.5);
    // a cluster of a few discs deep inside the front: spans less than 10 radii, so no band
    w.mark({{1305.0, -245.0}, {1315.0, -245.0}}, 0.5);  // two lattice discs
    const Failure shallow = w.measure(FailureOptions{});
    EXPECT_EQ(shallow.bands, 1u);
    EXPECT_LT(shallow.depth_m, 4 * kR);
    // the same cluster is a band once the minimum extent is one disc
    FailureOptions o;
    o.min_band_extent_m = kR;
    const Failure any = w.measure(o);
    EXPECT_EQ(any.bands, 2u);
    EXPECT_GT(any.depth_m, 60.0);
    // a second, deep scoop wins over the skin band
    const Scoop s(1150.0, 120.0, 330.0);
    w.mark(s.curve, 0.2);
    const Failure deep = w.measure(FailureOptions{});
    EXPECT_NEAR(deep.depth_m, s.max_depth, 1.5 * kR);
}

TEST(Failure, ThresholdAndZoneDecide) {
    Wedge w;
    const Scoop s(1150.0, 120.0, 330.0);
    w.mark(s.curve, 0.2);
    FailureOptions o;
    o.band_strain = 0.3;  // above the band's strain: nothing localised
    Failure f = w.measure(o);
    EXPECT_EQ(f.localised_discs, 0u);
    EXPECT_FALSE(f.flags & failure_flag::band);
    EXPECT_TRUE(std::isnan(f.depth_m));
    o.band_strain = 0.0005;  // below the background: the whole wedge is one band
    f = w.measure(o);
    EXPECT_EQ(f.localised_discs, w.n());
    EXPECT_EQ(f.bands, 1u);
    // A band wholly landward of the zone (a fault under the topset) does not count.
    Wedge v;
    std::vector<std::pair<double, double>> fault;
    for (double z = -400; z < 0; z += 1.0) fault.emplace_back(400.0 + 0.3 * z, z);
    v.mark(fault, 0.3);
    f = v.measure(FailureOptions{});
    EXPECT_GT(f.localised_discs, 30u);
    EXPECT_EQ(f.bands, 0u);
    EXPECT_FALSE(f.flags & failure_flag::band);
    // ... until the zone reaches it
    FailureOptions wide;
    wide.landward_margin_fraction = 3.0;
    f = v.measure(wide);
    EXPECT_EQ(f.bands, 1u);
    EXPECT_GT(f.depth_m, 300.0);
    // No front: no zone, flags 0.
    f = w.measure(FailureOptions{}, NAN, kToe);
    EXPECT_EQ(f.flags, 0u);
}

TEST(Failure, MirroredDeltaGivesTheSameDepth) {
    Wedge a, b(-1.0);
    const Scoop s(1150.0, 120.0, 330.0);
    a.mark(s.curve, 0.2);
    b.mark(s.curve, 0.2);
    FailureOptions o;
    const Failure fa = a.measure(o);
    o.direction = -1;
    const Failure fb = b.measure(o);
    ASSERT_TRUE(fb.flags & failure_flag::band);
    EXPECT_DOUBLE_EQ(fa.depth_m, fb.depth_m);
    EXPECT_EQ(fa.band_discs, fb.band_discs);
    EXPECT_DOUBLE_EQ(fa.deepest_x_m, -fb.deepest_x_m);
}

TEST(Failure, BadInputIsRefused) {
    Wedge w;
    auto status_of = [&](auto &&change, FailureOptions o = {}) {
        Wedge v = w;
        FailureInput in;
        in.n_discs = v.n();
        in.disc_xz = v.xz.data();
        in.radii = v.r.data();
        in.shear_strain = v.strain.data();
        in.n_profile = v.px.size();
        in.profile_x = v.px.data();
        in.profile_z = v.pz.data();
        in.brink_x_m = kBrink;
        in.toe_x_m = kToe;
        in.front_height_m = kHeight;
        change(v, in, o);
        try {
            measure_failure_depth(in, o);
        } catch (const sedem::Error &e) {
            return e.status;
        }
        return SEDEM_OK;
    };
    auto opt = [](auto set) { return [set](Wedge &, FailureInput &, FailureOptions &o) { set(o); }; };
    EXPECT_EQ(status_of([](Wedge &, FailureInput &, FailureOptions &) {}), SEDEM_OK);
    EXPECT_EQ(status_of(opt([](FailureOptions &o) { o.direction = 0; })), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of(opt([](FailureOptions &o) { o.band_strain = 0; })), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of(opt([](FailureOptions &o) { o.band_strain = NAN; })), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of(opt([](FailureOptions &o) { o.link_factor = 0.9; })), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of(opt([](FailureOptions &o) { o.min_band_extent_m = -1; })), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of(opt([](FailureOptions &o) { o.landward_margin_fraction = INFINITY; })),
              SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) { v.xz[3] = NAN; }), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) { v.r[2] = 0; }), SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) { v.strain[2] = INFINITY; }),
              SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) { v.px[5] = v.px[4]; }),
              SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) { v.pz[5] = -INFINITY; }),
              SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &, FailureInput &in, FailureOptions &) { in.toe_x_m = INFINITY; }),
              SEDEM_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &, FailureInput &in, FailureOptions &) { in.radii = nullptr; }),
              SEDEM_ERR_NULL_ARGUMENT);
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) {
                  for (double &s : v.strain) s = 1.0;
                  v.xz[0] = 1e20;
              }),
              SEDEM_ERR_INVALID_ARGUMENT);
    // NaN strain and NaN profile samples are data, not errors.
    EXPECT_EQ(status_of([](Wedge &v, FailureInput &, FailureOptions &) {
                  v.strain[7] = NAN;
                  v.pz[9] = NAN;
              }),
              SEDEM_OK);
}

}  // namespace
