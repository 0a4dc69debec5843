// Exp 3's frictionless tilting basement (examples/scenes/exp3_half_resolution.yaml) is built of
// fixed elements, so the sediment stays in a delta at the front; the same basement as a smooth
// frictionless line lets single discs slide down the tilted floor at m g sin(tilt) / nu, far
// beyond the toe (docs/experiments.md, "Rough basement"). Both runs to 60 ka (2 degrees of tilt),
// seed 1, one thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "delta/delta_run.hpp"
#include "scene/scene_yaml.hpp"

using namespace sedem;
using namespace sedem::delta;

namespace {
struct Outcome {
    double toe_x = NAN, front_height = NAN, seaward_edge = -INFINITY;
    std::uint64_t lost = 0;
};

Outcome run_to_60_ka(scene::SceneSpec spec) {
    spec.time.duration_ka = 60.0;
    spec.time.output_ka = {60.0};
    spec.threads = 1;
    DeltaRun run(spec);
    io::SnapshotData s;
    run.run_until(60.0, [&](double) { s = run.snapshot(); });
    Outcome o;
    o.lost = run.simulation().lost_count();
    if (s.front) {
        o.toe_x = s.front->toe_x_m;
        o.front_height = s.front->front_height_m;
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) o.seaward_edge = std::max(o.seaward_edge, s.x[i] + s.radius[i]);
    return o;
}
}  // namespace

TEST(RoughBasement, Exp3SedimentStaysInTheDeltaOnElementsAndRunsAwayOnALine) {
    const scene::SceneSpec spec = scene::parse_scene_file(std::string(SEDEM_SCENES_DIR) + "/exp3_half_resolution.yaml");
    ASSERT_EQ(spec.bodies.front().friction, 0.0);
    ASSERT_GT(spec.bodies.front().element_radius_m, 0.0);
    const double d = 2.0 * 15.42;  // mean diameter (m)
    const Outcome rough = run_to_60_ka(spec);
    scene::SceneSpec line = spec;
    line.bodies.front().element_radius_m = 0.0;
    line.bodies.front().polylines = {{{-2000.0, 40.0}, {-200.0, 0.0}, {0.0, -80.0}, {6000.0, -80.0}, {6000.0, 600.0}}};
    const Outcome smooth = run_to_60_ka(line);
    std::printf("elements: toe %.0f m, front %.0f m high, seaward edge %.0f m, lost %llu\n", rough.toe_x,
                rough.front_height, rough.seaward_edge, static_cast<unsigned long long>(rough.lost));
    std::printf("line:     toe %.0f m, front %.0f m high, seaward edge %.0f m, lost %llu\n", smooth.toe_x,
                smooth.front_height, smooth.seaward_edge, static_cast<unsigned long long>(smooth.lost));
    EXPECT_EQ(rough.lost, 0u);
    ASSERT_TRUE(std::isfinite(rough.toe_x));
    EXPECT_GT(rough.front_height, 4.0 * d);  // a front, not a sheet
    EXPECT_LT(rough.seaward_edge, rough.toe_x + 10.0 * d);  // nothing far beyond the toe
    EXPECT_GT(smooth.seaward_edge, rough.toe_x + 1000.0);   // on a line, discs slide away
}
