// The example scenes (examples/scenes) parse to the values the issue and the paper give, pass the
// checks, and round-trip through scene_to_yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_test_util.hpp"

namespace sedem::scene {
namespace {

using test::example;
using test::first_difference;

MaterialSpec sediment(double kn) {
    MaterialSpec m;
    m.name = "sediment";
    m.density = 2200;
    m.normal_stiffness = kn;
    m.shear_stiffness = 2.0 / 7.0 * kn;
    m.friction = 0.3;
    m.normal_damping_ratio = 0;
    return m;
}

BodySpec body(const std::string &name, double friction, std::vector<std::array<double, 2>> line) {
    BodySpec b;
    b.name = name;
    b.friction = friction;
    b.polylines = {std::move(line)};
    b.closed = {false};
    return b;
}

// What every paper scene shares (section 3 and the calibration).
SceneSpec paper_common() {
    SceneSpec s;
    s.domain_min = {-3200, -2000};
    s.domain_max = {7000, 1000};  // the far wall moves +500 m with 1 km of slip
    s.gravity = {0, -9.81};
    s.viscous_damping = 1e5;
    s.effects = {"viscous_damping", "body_motion", "strain_tracking"};
    s.threads = 0;
    s.seed = 1;
    s.materials = {sediment(1e10)};
    s.sea_level = {0.0, 0.4};
    s.supply.area_per_ka = 5000;
    s.supply.package_interval_ka = 1;
    s.supply.radius.distribution = "truncated_exponential";  // the paper's mean radius of 7.71 m
    s.supply.radius.min = 6.25;
    s.supply.radius.max = 15.625;
    s.supply.radius.mean = 7.71;
    s.supply.material = "sediment";
    s.supply.placement = "shoreline";
    s.supply.direction = 1;
    s.time.duration_ka = 500;
    s.time.model_seconds_per_ka = 79.488;
    s.time.settle_model_seconds = 5;
    s.time.time_step_safety = 0.3;  // checked against 0.1 in bench/accuracy_cost
    s.time.output_ka = {100, 200, 300, 400, 500};
    s.time.packet_ka = 40;
    return s;
}

SceneSpec exp1() {
    SceneSpec s = paper_common();
    // a landward wall, the land surface at z = 0, the fault face
    s.bodies = {body("footwall", 0.5, {{-3000, 600}, {-3000, 0}, {0, 0}, {866.03, -1500}}),
                body("hanging_wall", 0.5, {{46.19, -80}, {6000, -80}, {6000, 600}})};
    s.fault.enabled = true;
    s.fault.hanging_wall = "hanging_wall";
    s.fault.trace = {0, 0};
    s.fault.dip_deg = 60;
    s.fault.dip_direction = 1;
    s.fault.slip_rate = {{0, 2}};
    return s;
}

SceneSpec exp2(double base_friction) {
    SceneSpec s = paper_common();
    s.domain_min = {-2200, -2600};
    s.domain_max = {6200, 1000};
    // the land surface from the hinge, the slope, the floor, the far wall, built of fixed elements
    // of twice the mean disc radius whose tops are those surfaces (the first touching the landward
    // wall); a fixed landward wall
    const double r = 15.42;
    s.bodies = {body("hanging_wall", base_friction,
                     {{-1984.58, 24.24}, {-200, -r}, {0, -80 - r}, {6000 + r, -80 - r}, {6000 + r, 600}}),
                body("landward_wall", 0.5, {{-2000, 600}, {-2000, 40}})};
    s.bodies[0].element_radius_m = r;
    s.tilt.enabled = true;
    s.tilt.body = "hanging_wall";
    s.tilt.hinge = {-2000, 40};
    s.tilt.rate_deg_per_ka = 17.0 / 500.0;
    return s;
}

SceneSpec exp_slip_change(double new_rate) {
    SceneSpec s = exp1();
    s.fault.slip_rate = {{0, 2}, {250, new_rate}};
    s.time.output_ka = {100, 200, 250, 300, 400, 500};
    return s;
}

SceneSpec demo() {
    SceneSpec s = exp1();
    s.threads = 2;
    s.time.time_step_safety = 0.1;  // the default
    s.materials = {sediment(1e9)};
    s.supply.package_interval_ka = 5;
    s.supply.radius.min = 18.75;  // Exp 1's radii x 3
    s.supply.radius.max = 46.875;
    s.supply.radius.mean = 23.13;
    s.time.model_seconds_per_ka = 6;
    s.time.settle_model_seconds = 3;
    return s;
}

// The demo with a weak cohesive mud (density 1800, friction 0.1, bonds of 3e8 N/m) for 10 ka
// every 80 ka.
SceneSpec demo_mud_packets() {
    SceneSpec s = demo();
    s.effects.push_back("bonds");
    MaterialSpec mud = sediment(1e9);
    mud.name = "mud";
    mud.density = 1800;
    mud.friction = 0.1;
    mud.cohesive = true;
    mud.bond.tensile_strength = 3e8;
    mud.bond.shear_strength = 3e8;
    mud.bond.max_gap_m = 4.0;
    s.materials.push_back(mud);
    s.supply.material_windows = {{"mud", 80.0, 10.0, 80.0}};
    return s;
}

// The demo with lithification from 100 ka of age or 300 m of burial, bonds of 1e8 N/m.
SceneSpec demo_lithified() {
    SceneSpec s = demo();
    s.effects.push_back("bonds");
    s.lithification.enabled = true;
    s.lithification.age_ka = 100;
    s.lithification.burial_depth_m = 300;
    s.lithification.bond.tensile_strength = 1e8;
    s.lithification.bond.shear_strength = 1e8;
    s.lithification.bond.max_gap_m = 1.0;
    return s;
}

struct Example {
    const char *file;
    SceneSpec (*expected)();
};

const Example examples[] = {
    {"exp1_footwall_fault.yaml", exp1},
    {"exp2_tilt_frictional.yaml", [] { return exp2(0.5); }},
    {"exp3_tilt_frictionless.yaml", [] { return exp2(0.0); }},
    {"exp4_slip_doubles.yaml", [] { return exp_slip_change(4.0); }},
    {"exp5_slip_halves.yaml", [] { return exp_slip_change(1.0); }},
    {"demo.yaml", demo},
    {"demo_mud_packets.yaml", demo_mud_packets},
    {"demo_lithified.yaml", demo_lithified},
};

std::string read(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

class ExampleScene : public ::testing::TestWithParam<Example> {};

TEST_P(ExampleScene, ParsesToThePaperValues) {
    const Example &ex = GetParam();
    const std::string path = example(ex.file);
    const SceneSpec s = parse_scene_file(path);
    SceneSpec want = ex.expected();
    want.description = s.description;  // free text
    EXPECT_EQ(first_difference(s, want), "") << ex.file;
    EXPECT_FALSE(s.description.empty());
    EXPECT_EQ(s.source_path, path);
    EXPECT_EQ(s.source_name, path);
    EXPECT_EQ(s.source_text, read(path));
    EXPECT_NO_THROW(validate_scene(s));
}

TEST_P(ExampleScene, RoundTripsThroughYaml) {
    const SceneSpec s = parse_scene_file(example(GetParam().file));
    const std::string yaml = scene_to_yaml(s);
    const SceneSpec back = parse_scene_text(yaml, "written.yaml");
    EXPECT_EQ(first_difference(s, back), "") << yaml;
    EXPECT_EQ(scene_to_yaml(back), yaml);  // writing is stable
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExampleScene, ::testing::ValuesIn(examples),
                         [](const ::testing::TestParamInfo<Example> &info) {
                             std::string n = info.param.file;
                             n = n.substr(0, n.find('.'));
                             for (char &c : n)
                                 if (c == '_') c = 'X';
                             return n;
                         });

TEST(ExampleScenes, DerivedQuantities) {
    const SceneSpec e1 = parse_scene_file(example("exp1_footwall_fault.yaml"));
    // 0.46 days of model time for 500 ka; 1 km of slip; 200 m of sea-level rise.
    EXPECT_NEAR(e1.time.model_seconds_per_ka * e1.time.duration_ka, 0.46 * 86400, 1e-9);
    EXPECT_DOUBLE_EQ(e1.fault.slip_rate[0].rate * e1.time.duration_ka, 1000.0);
    EXPECT_DOUBLE_EQ(e1.sea_level.rate * e1.time.duration_ka, 200.0);
    // The hanging wall's top starts on the footwall's fault face (60 degrees from the trace).
    // The footwall's last segment is the fault face, from the trace down at 60 degrees.
    const auto &footwall = e1.bodies[0].polylines[0];
    ASSERT_EQ(footwall.size(), 4u);
    const auto &trace = footwall[2];
    const auto &face_end = footwall[3];
    const auto &corner = e1.bodies[1].polylines[0][0];
    const double tan60 = std::sqrt(3.0);
    EXPECT_EQ(trace, e1.fault.trace);
    EXPECT_NEAR(face_end[0], -face_end[1] / tan60, 0.01);
    EXPECT_NEAR(corner[0], -corner[1] / tan60, 0.01);
    // Exp 2: 17 degrees over the 500 ka run.
    const SceneSpec e2 = parse_scene_file(example("exp2_tilt_frictional.yaml"));
    EXPECT_NEAR(e2.tilt.rate_deg_per_ka * e2.time.duration_ka, 17.0, 1e-12);
    // The demo's radii, minimum, maximum and mean, are Exp 1's x 3.
    const SceneSpec d = parse_scene_file(example("demo.yaml"));
    EXPECT_NEAR(d.supply.radius.min, 3 * e1.supply.radius.min, 1e-9);
    EXPECT_NEAR(d.supply.radius.max, 3 * e1.supply.radius.max, 1e-9);
    EXPECT_NEAR(d.supply.radius.mean, 3 * e1.supply.radius.mean, 1e-9);
}

TEST(ExampleScenes, DemoIsBuiltIn) {
    EXPECT_EQ(demo_scene_text(), read(example("demo.yaml")));
    const SceneSpec s = demo_scene();
    SceneSpec want = demo();
    want.description = s.description;
    EXPECT_EQ(first_difference(s, want), "");
    EXPECT_EQ(s.source_path, "");
    EXPECT_EQ(s.source_name, "demo.yaml (built in)");
    EXPECT_EQ(s.source_text, demo_scene_text());
}

TEST(ExampleScenes, EffectMask) {
    const SceneSpec s = parse_scene_file(example("exp1_footwall_fault.yaml"));
    EXPECT_EQ(effect_mask(s), SEDEM_EFFECT_VISCOUS_DAMPING | SEDEM_EFFECT_BODY_MOTION);
    SceneSpec all = s;
    all.effects = effect_names();
    EXPECT_EQ(effect_mask(all), SEDEM_EFFECT_ROTATION | SEDEM_EFFECT_NORMAL_DASHPOT | SEDEM_EFFECT_VISCOUS_DAMPING |
                                    SEDEM_EFFECT_BODY_MOTION | SEDEM_EFFECT_ENERGY_TRACKING |
                                    SEDEM_EFFECT_ROLLING_RESISTANCE | SEDEM_EFFECT_BONDS);
    all.effects = {"spin"};
    EXPECT_THROW(effect_mask(all), SceneError);
}

}  // namespace
}  // namespace sedem::scene

// Every scene shipped in examples/scenes parses and validates (also ones added later).
TEST(ExampleScenes, EveryShippedSceneIsValid) {
    std::size_t n = 0;
    for (const auto &entry : std::filesystem::directory_iterator(SEDEM_SCENES_DIR)) {
        if (entry.path().extension() != ".yaml") continue;
        ++n;
        EXPECT_NO_THROW({
            const sedem::scene::SceneSpec s = sedem::scene::parse_scene_file(entry.path().string());
            sedem::scene::validate_scene(s);
        }) << entry.path();
    }
    EXPECT_GE(n, 7u);
}
