// The experiments' material meets the paper's calibration at the experiments' own time step, in
// reduced-size versions of the calibration command (docs/calibration.md): the half-resolution
// scene's supply material, radii, contact model, damping and time-step factor, seeds 1-3.
//   angle of repose, 800 discs (the command: 1,600): measured 37.0, 32.9, 35.5 deg, mean 35.1;
//   biaxial peak bulk friction, 600 discs (the command: 1,500): 0.747, 0.616, 0.712, mean 0.692.
// The paper's targets are 35 +- 1.5 deg and 0.70 +- 0.07; the windows below add the spread of a
// three-seed mean at this size (sd / sqrt 3 = 1.2 deg and 0.04), so a build that rounds
// differently (a change of seed in effect) still passes and a change of the interparticle mu by
// 0.05 (about 3-4 deg and 0.05 in mu) fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "delta/biaxial.hpp"
#include "delta/repose.hpp"
#include "scene/scene_yaml.hpp"

using namespace sedem;
using namespace sedem::delta;

namespace {
const std::string kScene = std::string(SEDEM_SCENES_DIR) + "/exp1_half_resolution.yaml";

// Runs f(seed) for seeds 1..3 on three threads (each simulation on one OpenMP thread).
template <class F> std::vector<double> over_seeds(F f) {
    std::vector<double> v(3);
    std::vector<std::thread> t;
    for (int k = 0; k < 3; ++k) t.emplace_back([&, k] { v[k] = f(static_cast<std::uint64_t>(k + 1)); });
    for (auto &th : t) th.join();
    return v;
}

double mean(const std::vector<double> &v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}
}  // namespace

TEST(Calibration, ExperimentMaterialStandsAtThePapersReposeAngle) {
    const scene::SceneSpec spec = scene::parse_scene_file(kScene);
    ReposeOptions o = repose_options_from_scene(spec);
    o.discs = 800;
    o.threads = 1;
    ASSERT_DOUBLE_EQ(o.time_step_safety, spec.time.time_step_safety);  // the scene's own step
    ASSERT_FALSE(o.rotation);
    const auto a = over_seeds([&](std::uint64_t seed) {
        ReposeOptions s = o;
        s.seed = seed;
        const ReposeResult r = measure_repose(s);
        EXPECT_TRUE(r.settled);
        EXPECT_EQ(r.lost, 0u);
        return r.angle_deg;
    });
    std::printf("repose, 800 discs: %.1f %.1f %.1f deg, mean %.2f\n", a[0], a[1], a[2], mean(a));
    EXPECT_NEAR(mean(a), 35.0, 1.5 + 1.5);
}

TEST(Calibration, ExperimentMaterialHasThePapersBulkFriction) {
    const scene::SceneSpec spec = scene::parse_scene_file(kScene);
    BiaxialOptions o = biaxial_options_from_scene(spec);
    o.discs = 600;
    o.threads = 1;
    ASSERT_DOUBLE_EQ(o.time_step_safety, spec.time.time_step_safety);
    const auto mu = over_seeds([&](std::uint64_t seed) {
        BiaxialOptions s = o;
        s.seed = seed;
        return measure_biaxial(s).peak.mu;
    });
    std::printf("biaxial, 600 discs: bulk friction %.3f %.3f %.3f, mean %.3f\n", mu[0], mu[1], mu[2], mean(mu));
    EXPECT_NEAR(mean(mu), 0.70, 0.07 + 0.04);
}

// Rolling resistance makes rotating discs stand steeper: over three seeds of 800-disc heaps of the
// experiment material made to rotate, mu_r 0 / 0.1 / 0.5 measured 18.5 / 24.7 / 31.4 deg (sd 3.0,
// 1.7, 0.5; the angle saturates near 31 deg at this mu of 0.3). Each step must raise the mean by
// more than 2 deg, a third of what it measured, and well beyond a three-seed mean's spread.
TEST(Calibration, ReposeRisesWithRollingFriction) {
    const scene::SceneSpec spec = scene::parse_scene_file(kScene);
    ReposeOptions o = repose_options_from_scene(spec);
    o.discs = 800;
    o.threads = 1;
    o.rotation = true;
    std::vector<double> means;
    for (const double mu_r : {0.0, 0.1, 0.5}) {
        const auto a = over_seeds([&](std::uint64_t seed) {
            ReposeOptions s = o;
            s.seed = seed;
            s.material.rolling_friction = mu_r;
            const ReposeResult r = measure_repose(s);
            EXPECT_TRUE(r.settled);
            return r.angle_deg;
        });
        std::printf("rotating, mu_r %.1f: repose %.1f %.1f %.1f deg, mean %.2f\n", mu_r, a[0], a[1], a[2], mean(a));
        means.push_back(mean(a));
    }
    EXPECT_GT(means[1], means[0] + 2.0);
    EXPECT_GT(means[2], means[1] + 2.0);
}
