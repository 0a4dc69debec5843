// SceneSpec: one whole delta experiment, as parsed from a scene YAML file (lib/scene/scene_yaml)
// or built by a host through the C API. Geological quantities keep the units the scene file uses
// (ka, m/ka, m^2/ka, degrees); the delta driver converts them with the time compression.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace sedem::scene {

// A breakable bond's parameters (physics/bond.hpp); stiffness 0: the pair's contact stiffness.
struct BondSpec {
    double tensile_strength = 0.0;            // N per metre, > 0
    double shear_strength = 0.0;              // N per metre, > 0
    double normal_stiffness = 0.0;            // N/m per metre
    double shear_stiffness = 0.0;
    double max_gap_m = 0.0;                   // pairs this close to touching bond, stress-free
};

struct MaterialSpec {
    std::string name;
    double density = 2200.0;                  // kg/m^3
    double normal_stiffness = 1e10;           // N/m per metre
    double shear_stiffness = 2.0 / 7.0 * 1e10;
    double friction = 0.5;
    double normal_damping_ratio = 0.0;
    double rolling_friction = 0.0;            // mu_r, with the rolling_resistance effect
    double rolling_damping_ratio = 0.3;       // eta_r
    // A cohesive material (bonds effect): each package of it, at the end of its settle pause,
    // bonds its discs to every disc of the same material they touch.
    bool cohesive = false;
    BondSpec bond;
};

// Lithification (bonds effect): at the end of every package's settle pause, each disc whose age
// since deposition reaches age_ka, or whose burial depth below the surface reaches
// burial_depth_m (0: that criterion unused), becomes lithified and bonds to every lithified disc
// it touches (a disc lithifies once: a bond broken later is not made again).
struct LithificationSpec {
    bool enabled = false;
    double age_ka = 0.0;
    double burial_depth_m = 0.0;
    BondSpec bond;
};

struct BodySpec {
    std::string name;                         // e.g. "footwall", "hanging_wall", "left_wall"
    double friction = 0.5;                    // 0 = frictionless base
    double rolling_friction = 0.0;            // mu_r against discs, with the rolling_resistance effect
    // Polylines in the body's initial position (m): x to the right, z up.
    std::vector<std::vector<std::array<double, 2>>> polylines;
    std::vector<bool> closed;                 // one flag per polyline
    // > 0: the polylines are made of touching fixed elements of this radius (m) centred on them,
    // a basement rough at the element scale (boundaries/elements.hpp); 0: lines.
    double element_radius_m = 0.0;
};

// Piecewise-constant rate: `rate` (m/ka) applies from `from_ka` until the next piece.
struct RatePiece {
    double from_ka = 0.0;
    double rate = 0.0;
};

struct FaultSpec {
    bool enabled = false;
    std::string hanging_wall;                 // body that moves
    std::array<double, 2> trace{0.0, 0.0};    // a point on the fault at the basement surface (m)
    double dip_deg = 60.0;                    // fault dip from horizontal
    int dip_direction = 1;                    // +1: fault dips towards +x (hanging wall on the +x side)
    std::vector<RatePiece> slip_rate;         // slip along dip (m/ka); sorted, first from_ka = 0
};

struct TiltSpec {
    bool enabled = false;
    std::string body;                         // body that rotates
    std::array<double, 2> hinge{0.0, 0.0};    // hinge point (m)
    double rate_deg_per_ka = 0.0;             // tilt rate; sign: + tilts the +x side down
};

struct SeaLevelSpec {
    double initial = 0.0;                     // m
    double rate = 0.0;                        // m/ka (+ rising)
};

struct RadiusSpec {
    // "uniform" in [min, max]; "truncated_exponential" on [min, max] with the given mean (the
    // paper's 6.25-15.625 m with mean 7.71 m); "discrete": radii with weights.
    std::string distribution = "uniform";
    double min = 6.25, max = 15.625;          // m
    double mean = 7.71;                       // m, truncated_exponential only
    std::vector<double> radii, weights;       // m and relative weights, discrete only
};

// A time window in which the supply delivers another material: packages whose time lies in
// [from_ka + k every_ka, from_ka + k every_ka + duration_ka) for k = 0, 1, ... (only k = 0 when
// every_ka is 0) are made of `material`.
struct MaterialWindow {
    std::string material;                     // a MaterialSpec name
    double from_ka = 0.0;
    double duration_ka = 0.0;
    double every_ka = 0.0;                    // 0: once
    bool contains(double t_ka) const;
};

struct SupplySpec {
    double area_per_ka = 5000.0;              // m^2 of disc area per ka
    double package_interval_ka = 1.0;         // one package every this many ka
    RadiusSpec radius;
    std::string material;                     // a MaterialSpec name
    // Windows of other materials; a package takes the first window listed that holds its time,
    // else `material`.
    std::vector<MaterialWindow> material_windows;
    // The material of the package at t_ka (a name).
    const std::string &material_at(double t_ka) const;
    std::string placement = "shoreline";      // "shoreline" (the paper's heuristic) or "wave_base"
    int direction = 1;                        // shoreline placement: +1 progrades towards +x
    double wave_base = 20.0;                  // wave_base placement: depth below sea level (m)
    std::array<double, 2> x_range{0.0, 0.0};  // wave_base placement: x-range (m)
};

struct TimeSpec {
    double duration_ka = 500.0;
    double model_seconds_per_ka = 0.46 * 86400.0 / 500.0;  // the paper's compression: 79.5 s/ka
    double settle_model_seconds = 0.0;        // boundary motion pauses this long after a package
    // dt = time_step_safety x sqrt(m_min / k_max), m_min the smallest disc the supply delivers;
    // stable up to 1.41 for one contact (docs/physics.md).
    double time_step_safety = 0.1;
    std::vector<double> output_ka;            // snapshot times (ka)
    double packet_ka = 40.0;                  // deposition-packet length for colouring
};

// What the delta run measures at every output (docs/analysis.md). Lengths 0 = derived from the
// supply's radii, as documented in docs/scene-format.md.
struct AnalysisSpec {
    double strain_window_ka = 1.5;            // strain over this long before each output (strain_tracking)
    double strain_neighbour_radius_m = 0.0;   // 0 = 4 x the supply's mean radius
    int strain_min_neighbours = 3;
    double profile_spacing_m = 0.0;           // 0 = the supply's smallest radius
    double front_window_m = 0.0;              // slope window; 0 = 6 x the supply's mean radius
    double brink_slope_deg = 10.0;
    double toe_slope_deg = 5.0;
    std::array<double, 2> foreset_fractions{0.2, 0.8};
};

struct SceneSpec {
    std::string source_path;                  // file the spec came from ("" if built in code)
    std::string source_text;                  // its text, stored with the run's output
    std::string source_name;                  // name used in error messages: the path, or the name
                                              // given to parse_scene_text ("" if built in code)
    std::string description;                  // free text from the scene file (optional)
    std::string accuracy;                     // "draft", "standard", "reference" or "" (none): the
                                              // preset that set time.time_step_safety if the file
                                              // did not (docs/accuracy-cost.md)
    std::array<double, 2> domain_min{-1e4, -1e4}, domain_max{1e4, 1e4};  // m
    std::array<double, 2> gravity{0.0, -9.81};                           // m/s^2
    double viscous_damping = 0.0;             // kg/s per metre
    double neighbour_skin_m = 0.0;            // Verlet skin (m); 0 = automatic (sedem_options)
    // "rotation", "normal_dashpot", "viscous_damping", "body_motion", "energy_tracking",
    // "rolling_resistance", "bonds" (stepper
    // effects) and "strain_tracking" (the run keeps the state of strain_window_ka before every
    // output to write incremental strain; off: no state kept, no strain written) and
    // "cumulative_strain" (every disc's finite strain since it settled, composed from increments
    // at every package; off: nothing kept, nothing written). Default:
    // the paper's set, non-rotating discs with viscous damping and moving basement blocks.
    std::vector<std::string> effects{"viscous_damping", "body_motion"};
    int threads = 0;
    std::uint64_t seed = 1;
    std::vector<MaterialSpec> materials;
    std::vector<BodySpec> bodies;
    FaultSpec fault;
    TiltSpec tilt;
    SeaLevelSpec sea_level;
    SupplySpec supply;
    TimeSpec time;
    AnalysisSpec analysis;
    LithificationSpec lithification;
};

// Package times are multiples of the package interval, so a window's edges are compared with a
// tolerance far below any interval (1e-9 ka): a package at exactly from_ka is in, one at exactly
// from_ka + duration_ka is out.
inline bool MaterialWindow::contains(double t_ka) const {
    const double u0 = t_ka - from_ka + 1e-9;
    if (u0 < 0) return false;
    const double u = every_ka > 0 ? std::fmod(u0, every_ka) : u0;
    return u < duration_ka;
}

inline const std::string &SupplySpec::material_at(double t_ka) const {
    for (const auto &w : material_windows)
        if (w.contains(t_ka)) return w.material;
    return material;
}

}  // namespace sedem::scene
