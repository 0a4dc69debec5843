// Angle-of-repose calibration (lib/delta/repose): a small, coarse heap (a few hundred discs of
// radius 0.5-1 m, soft springs for a long time step) stands at a sane angle, and friction matters:
// non-rotating discs with mu 0.8 stand steeper than with mu 0.1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "delta/repose.hpp"
#include "scene/scene_yaml.hpp"

using namespace sedem;
using namespace sedem::delta;

namespace {
ReposeOptions small_heap(double mu) {
    ReposeOptions o;
    o.material.density = 2200.0;
    o.material.normal_stiffness = 2e7;  // K_n / (rho g r_min) ~ 1900: overlaps ~0.2% of r per disc weight
    o.material.shear_stiffness = 2.0 / 7.0 * 2e7;
    o.material.friction = mu;
    o.radius = deposition::RadiusSampler::uniform(0.5, 1.0);
    o.rotation = false;
    o.discs = 300;
    o.discs_per_pour = 10;
    o.seed = 7;
    o.threads = 1;
    o.viscous_damping = 3e3;  // nu m_mean^-1 sqrt(d_mean/g) ~ 0.3, as 1e5 kg/s/m for the paper's discs
    return o;
}

void print(const char *what, const ReposeResult &r) {
    std::printf("%s: angle %.1f deg (bulk %.1f), residual %.3f m, runout %.1f m, height %.1f m, %zu discs, "
                "lost %llu, settled %d (KE ratio %.1e), %.1f s model, %llu steps, %.2f s wall\n",
                what, r.angle_deg, r.bulk_angle_deg, r.fit_residual_m, r.runout_m, r.height_m, r.discs,
                static_cast<unsigned long long>(r.lost), r.settled, r.kinetic_ratio, r.model_time_s,
                static_cast<unsigned long long>(r.steps), r.wall_time_s);
}

void expect_sane(const ReposeResult &r, std::size_t discs) {
    EXPECT_TRUE(std::isfinite(r.angle_deg));
    EXPECT_GT(r.angle_deg, 5.0);
    EXPECT_LT(r.angle_deg, 80.0);
    EXPECT_TRUE(r.settled);
    EXPECT_EQ(r.discs + r.lost, discs);
    EXPECT_GT(r.runout_m, 0.0);
    EXPECT_GT(r.height_m, 0.0);
    EXPECT_GE(r.fit_samples, 10u);
    // The surface is a line to within a few mean radii (a heap, not scattered discs, whose residual
    // would be of the order of the height, 20-40 m). A 300-disc heap at mu 0.8 is lumpy: its
    // residual was 1.96 m and, with only the rounding of the pair loop changed, 2.56 m (3.4 mean
    // radii), so the bound is 5 mean radii.
    EXPECT_LT(r.fit_residual_m, 5.0 * r.mean_radius_m);
    // Soft springs under ~40 discs of overburden: overlaps of several percent at the base, up to
    // 0.22 of a radius for a disc wedged against the floor (runs that differ only in the rounding
    // of the force sums settle into different heaps); far from the guard's 2.0.
    EXPECT_LT(r.max_overlap_ratio, 0.3);
}
}  // namespace

TEST(Repose, FrictionSteepensANonRotatingHeap) {
    const ReposeResult lo = measure_repose(small_heap(0.1));
    print("mu 0.1", lo);
    expect_sane(lo, 300);
    const ReposeResult hi = measure_repose(small_heap(0.8));
    print("mu 0.8", hi);
    expect_sane(hi, 300);
    // Ignoring friction would give the same heap for both; a real effect is several degrees.
    EXPECT_GT(hi.angle_deg, lo.angle_deg + 5.0);
    EXPECT_GT(hi.bulk_angle_deg, lo.bulk_angle_deg);
}

TEST(Repose, BadOptionsAreRefusedBeforeRunning) {
    ReposeOptions o = small_heap(0.5);
    o.discs = 0;
    EXPECT_THROW(measure_repose(o), Error);
    o = small_heap(0.5);
    o.fit_from = 0.9;
    o.fit_to = 0.5;
    EXPECT_THROW(measure_repose(o), Error);
    o = small_heap(0.5);
    o.pour_width = 1.0;  // narrower than the largest disc
    EXPECT_THROW(measure_repose(o), Error);
    o = small_heap(-0.1);
    EXPECT_THROW(measure_repose(o), Error);
}

// The calibration takes the scene's material, radii, damping and numerics (its time-step factor).
TEST(Repose, OptionsComeFromTheScene) {
    sedem::scene::SceneSpec s = sedem::scene::demo_scene();
    s.time.time_step_safety = 0.3;
    s.viscous_damping = 12345.0;
    const sedem::delta::ReposeOptions o = sedem::delta::repose_options_from_scene(s);
    EXPECT_EQ(o.time_step_safety, 0.3);
    EXPECT_EQ(o.viscous_damping, 12345.0);
    EXPECT_EQ(o.material.friction, s.materials[0].friction);
}
