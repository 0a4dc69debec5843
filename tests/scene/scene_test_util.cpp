#include "scene_test_util.hpp"

#include <sstream>

namespace sedem::scene::test {

namespace {

struct Diff {
    std::string first;
    template <class T> void eq(const std::string &what, const T &a, const T &b) {
        if (first.empty() && !(a == b)) first = what;
    }
};

}  // namespace

std::string first_difference(const SceneSpec &a, const SceneSpec &b) {
    Diff d;
    d.eq("description", a.description, b.description);
    d.eq("accuracy", a.accuracy, b.accuracy);
    d.eq("domain_min", a.domain_min, b.domain_min);
    d.eq("domain_max", a.domain_max, b.domain_max);
    d.eq("gravity", a.gravity, b.gravity);
    d.eq("viscous_damping", a.viscous_damping, b.viscous_damping);
    d.eq("neighbour_skin_m", a.neighbour_skin_m, b.neighbour_skin_m);
    d.eq("effects", a.effects, b.effects);
    d.eq("threads", a.threads, b.threads);
    d.eq("seed", a.seed, b.seed);
    d.eq("materials.size", a.materials.size(), b.materials.size());
    for (std::size_t i = 0; d.first.empty() && i < a.materials.size(); ++i) {
        const auto &x = a.materials[i], &y = b.materials[i];
        const std::string p = "materials[" + std::to_string(i) + "].";
        d.eq(p + "name", x.name, y.name);
        d.eq(p + "density", x.density, y.density);
        d.eq(p + "normal_stiffness", x.normal_stiffness, y.normal_stiffness);
        d.eq(p + "shear_stiffness", x.shear_stiffness, y.shear_stiffness);
        d.eq(p + "friction", x.friction, y.friction);
        d.eq(p + "normal_damping_ratio", x.normal_damping_ratio, y.normal_damping_ratio);
        d.eq(p + "rolling_friction", x.rolling_friction, y.rolling_friction);
        d.eq(p + "rolling_damping_ratio", x.rolling_damping_ratio, y.rolling_damping_ratio);
        d.eq(p + "cohesive", x.cohesive, y.cohesive);
        d.eq(p + "bond.tensile_strength", x.bond.tensile_strength, y.bond.tensile_strength);
        d.eq(p + "bond.shear_strength", x.bond.shear_strength, y.bond.shear_strength);
        d.eq(p + "bond.normal_stiffness", x.bond.normal_stiffness, y.bond.normal_stiffness);
        d.eq(p + "bond.shear_stiffness", x.bond.shear_stiffness, y.bond.shear_stiffness);
        d.eq(p + "bond.max_gap_m", x.bond.max_gap_m, y.bond.max_gap_m);
    }
    d.eq("lithification.enabled", a.lithification.enabled, b.lithification.enabled);
    d.eq("lithification.age_ka", a.lithification.age_ka, b.lithification.age_ka);
    d.eq("lithification.burial_depth_m", a.lithification.burial_depth_m, b.lithification.burial_depth_m);
    d.eq("lithification.bond.tensile_strength", a.lithification.bond.tensile_strength, b.lithification.bond.tensile_strength);
    d.eq("lithification.bond.shear_strength", a.lithification.bond.shear_strength, b.lithification.bond.shear_strength);
    d.eq("lithification.bond.normal_stiffness", a.lithification.bond.normal_stiffness, b.lithification.bond.normal_stiffness);
    d.eq("lithification.bond.shear_stiffness", a.lithification.bond.shear_stiffness, b.lithification.bond.shear_stiffness);
    d.eq("lithification.bond.max_gap_m", a.lithification.bond.max_gap_m, b.lithification.bond.max_gap_m);
    d.eq("bodies.size", a.bodies.size(), b.bodies.size());
    for (std::size_t i = 0; d.first.empty() && i < a.bodies.size(); ++i) {
        const auto &x = a.bodies[i], &y = b.bodies[i];
        const std::string p = "bodies[" + std::to_string(i) + "].";
        d.eq(p + "name", x.name, y.name);
        d.eq(p + "friction", x.friction, y.friction);
        d.eq(p + "rolling_friction", x.rolling_friction, y.rolling_friction);
        d.eq(p + "element_radius_m", x.element_radius_m, y.element_radius_m);
        d.eq(p + "polylines", x.polylines, y.polylines);
        d.eq(p + "closed", x.closed, y.closed);
    }
    d.eq("fault.enabled", a.fault.enabled, b.fault.enabled);
    d.eq("fault.hanging_wall", a.fault.hanging_wall, b.fault.hanging_wall);
    d.eq("fault.trace", a.fault.trace, b.fault.trace);
    d.eq("fault.dip_deg", a.fault.dip_deg, b.fault.dip_deg);
    d.eq("fault.dip_direction", a.fault.dip_direction, b.fault.dip_direction);
    d.eq("fault.slip_rate.size", a.fault.slip_rate.size(), b.fault.slip_rate.size());
    for (std::size_t i = 0; d.first.empty() && i < a.fault.slip_rate.size(); ++i) {
        d.eq("fault.slip_rate.from_ka", a.fault.slip_rate[i].from_ka, b.fault.slip_rate[i].from_ka);
        d.eq("fault.slip_rate.rate", a.fault.slip_rate[i].rate, b.fault.slip_rate[i].rate);
    }
    d.eq("tilt.enabled", a.tilt.enabled, b.tilt.enabled);
    d.eq("tilt.body", a.tilt.body, b.tilt.body);
    d.eq("tilt.hinge", a.tilt.hinge, b.tilt.hinge);
    d.eq("tilt.rate_deg_per_ka", a.tilt.rate_deg_per_ka, b.tilt.rate_deg_per_ka);
    d.eq("sea_level.initial", a.sea_level.initial, b.sea_level.initial);
    d.eq("sea_level.rate", a.sea_level.rate, b.sea_level.rate);
    d.eq("supply.area_per_ka", a.supply.area_per_ka, b.supply.area_per_ka);
    d.eq("supply.package_interval_ka", a.supply.package_interval_ka, b.supply.package_interval_ka);
    d.eq("supply.radius.distribution", a.supply.radius.distribution, b.supply.radius.distribution);
    d.eq("supply.radius.min", a.supply.radius.min, b.supply.radius.min);
    d.eq("supply.radius.max", a.supply.radius.max, b.supply.radius.max);
    d.eq("supply.radius.mean", a.supply.radius.mean, b.supply.radius.mean);
    d.eq("supply.radius.radii", a.supply.radius.radii, b.supply.radius.radii);
    d.eq("supply.radius.weights", a.supply.radius.weights, b.supply.radius.weights);
    d.eq("supply.material", a.supply.material, b.supply.material);
    d.eq("supply.material_windows.size", a.supply.material_windows.size(), b.supply.material_windows.size());
    for (std::size_t i = 0; d.first.empty() && i < a.supply.material_windows.size(); ++i) {
        const auto &x = a.supply.material_windows[i], &y = b.supply.material_windows[i];
        const std::string p = "supply.material_windows[" + std::to_string(i) + "].";
        d.eq(p + "material", x.material, y.material);
        d.eq(p + "from_ka", x.from_ka, y.from_ka);
        d.eq(p + "duration_ka", x.duration_ka, y.duration_ka);
        d.eq(p + "every_ka", x.every_ka, y.every_ka);
    }
    d.eq("supply.placement", a.supply.placement, b.supply.placement);
    d.eq("supply.direction", a.supply.direction, b.supply.direction);
    d.eq("supply.wave_base", a.supply.wave_base, b.supply.wave_base);
    d.eq("supply.x_range", a.supply.x_range, b.supply.x_range);
    d.eq("time.duration_ka", a.time.duration_ka, b.time.duration_ka);
    d.eq("time.model_seconds_per_ka", a.time.model_seconds_per_ka, b.time.model_seconds_per_ka);
    d.eq("time.settle_model_seconds", a.time.settle_model_seconds, b.time.settle_model_seconds);
    d.eq("time.time_step_safety", a.time.time_step_safety, b.time.time_step_safety);
    d.eq("analysis.strain_window_ka", a.analysis.strain_window_ka, b.analysis.strain_window_ka);
    d.eq("analysis.strain_neighbour_radius_m", a.analysis.strain_neighbour_radius_m, b.analysis.strain_neighbour_radius_m);
    d.eq("analysis.strain_min_neighbours", a.analysis.strain_min_neighbours, b.analysis.strain_min_neighbours);
    d.eq("analysis.profile_spacing_m", a.analysis.profile_spacing_m, b.analysis.profile_spacing_m);
    d.eq("analysis.front_window_m", a.analysis.front_window_m, b.analysis.front_window_m);
    d.eq("analysis.brink_slope_deg", a.analysis.brink_slope_deg, b.analysis.brink_slope_deg);
    d.eq("analysis.toe_slope_deg", a.analysis.toe_slope_deg, b.analysis.toe_slope_deg);
    d.eq("analysis.foreset_fractions[0]", a.analysis.foreset_fractions[0], b.analysis.foreset_fractions[0]);
    d.eq("analysis.foreset_fractions[1]", a.analysis.foreset_fractions[1], b.analysis.foreset_fractions[1]);
    d.eq("time.output_ka", a.time.output_ka, b.time.output_ka);
    d.eq("time.packet_ka", a.time.packet_ka, b.time.packet_ka);
    return d.first;
}

std::string example(const std::string &file) { return std::string(SEDEM_SCENES_DIR) + "/" + file; }

}  // namespace sedem::scene::test
