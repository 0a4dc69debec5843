// Every class of scene-file error gives "FILE:LINE:COLUMN: KEY.PATH: DETAIL" with the right place
// and path, and nothing is returned.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "scene_test_util.hpp"

namespace sedem::scene {
namespace {

// A valid scene touching every section; each case edits it.
const std::string base = R"(# a small valid scene
description: base scene for the error tests
effects: [viscous_damping, body_motion]
viscous_damping: 1e5
materials:
  - name: sand
    friction: 0.3
bodies:
  - name: floor
    polylines:
      - [[-100, 0], [100, 0]]
  - name: block
    friction: 0.5
    polylines:
      - [[0, -10], [50, -10], [50, 20]]
fault:
  hanging_wall: block
  trace: [0, 0]
  dip_deg: 60
  slip_rate:
    - {from_ka: 0, rate_m_per_ka: 2}
    - {from_ka: 100, rate_m_per_ka: 4}
tilt:
  body: floor
  hinge: [-100, 0]
  rate_deg_per_ka: 0.01
sea_level: {initial_m: 0, rate_m_per_ka: 0.4}
supply:
  radius: {min_m: 1, max_m: 2}
time:
  duration_ka: 500
  output_ka: [100, 200]
)";

struct Case {
    const char *name;
    const char *from;  // replaced in `base` (must occur once)
    const char *to;
    const char *line_at;  // the expected line is the first containing this text ("" = line 1)
    const char *col_at;   // the expected column is where this text starts in that line ("" = 1)
    const char *path;     // expected key path
    const char *detail;   // expected detail (exact)
    sedem_status status = SEDEM_ERR_INVALID_ARGUMENT;
};

std::string edited(const Case &c) {
    std::string t = base;
    const auto at = t.find(c.from);
    if (at == std::string::npos || t.find(c.from, at + 1) != std::string::npos)
        throw std::logic_error(std::string("case '") + c.name + "': 'from' must occur exactly once");
    return t.replace(at, std::string(c.from).size(), c.to);
}

// 1-based line and column of `col_at` within the first line containing `line_at`.
std::pair<int, int> where(const std::string &text, const Case &c) {
    if (!*c.line_at) return {1, 1};
    const auto at = text.find(c.line_at);
    if (at == std::string::npos) throw std::logic_error(std::string("case '") + c.name + "': line_at not found");
    const auto start = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
    const auto end = text.find('\n', at);
    const std::string line = text.substr(start, end - start);
    int n = 1;
    for (std::size_t i = 0; i < start; ++i) n += text[i] == '\n';
    const auto col = *c.col_at ? line.find(c.col_at) : 0;
    if (col == std::string::npos) throw std::logic_error(std::string("case '") + c.name + "': col_at not found");
    return {n, static_cast<int>(col) + 1};
}

const Case cases[] = {
    // YAML syntax
    {"syntax_tab", "  dip_deg: 60", "\tdip_deg: 60", "\tdip_deg", "dip_deg", "", "YAML syntax error: end of map not found"},
    {"syntax_bad_mapping", "  trace: [0, 0]", "  trace: [0, 0]\n  x: y: z", "x: y: z", ": z", "",
     "YAML syntax error: illegal map value"},
    // unknown keys (closest valid key suggested)
    {"unknown_top_key", "sea_level:", "sea_levle:", "sea_levle", "sea_levle", "sea_levle",
     "unknown key; did you mean 'sea_level'? (keys: description, accuracy, domain, gravity, viscous_damping, neighbour_skin_m, effects, "
     "threads, seed, materials, bodies, fault, tilt, sea_level, supply, time, analysis, lithification)"},
    {"unknown_nested_key", "  dip_deg: 60", "  dip: 60", "  dip:", "dip", "fault.dip",
     "unknown key; did you mean 'dip_deg'? (keys of fault: hanging_wall, trace, dip_deg, dip_direction, "
     "slip_rate)"},
    {"unknown_key_in_list", "    friction: 0.3", "    frictoin: 0.3", "frictoin", "frictoin",
     "materials[0].frictoin",
     "unknown key; did you mean 'friction'? (keys of materials[0]: name, density, normal_stiffness, "
     "shear_stiffness, friction, normal_damping_ratio, rolling_friction, rolling_damping_ratio, bond)"},
    {"unknown_key_no_suggestion", "  duration_ka: 500", "  duration_ka: 500\n  colour: red", "colour", "colour",
     "time.colour",
     "unknown key (keys of time: duration_ka, model_seconds_per_ka, settle_model_seconds, time_step_safety, "
     "output_ka, packet_ka)"},
    {"duplicate_key", "  dip_deg: 60", "  dip_deg: 60\n  dip_deg: 45", "dip_deg: 45", "dip_deg",
     "fault.dip_deg", "key given twice (first at line 19)"},
    // wrong types
    {"type_string_for_number", "dip_deg: 60", "dip_deg: steep", "steep", "steep", "fault.dip_deg",
     "expected a number, got the string 'steep'"},
    {"type_quoted_number", "rate_deg_per_ka: 0.01", "rate_deg_per_ka: \"0.01\"", "rate_deg", "\"0.01\"",
     "tilt.rate_deg_per_ka", "expected a number, got the string \"0.01\""},
    {"type_point_size", "trace: [0, 0]", "trace: [0, 0, 0]", "trace:", "[0, 0, 0]", "fault.trace",
     "expected a point [x, z] (two numbers, m), got a sequence of 3 items"},
    {"type_mapping", "sea_level: {initial_m: 0, rate_m_per_ka: 0.4}", "sea_level: 0.4", "sea_level:", "0.4",
     "sea_level", "expected a mapping, got the number 0.4"},
    {"type_integer", "viscous_damping: 1e5", "viscous_damping: 1e5\nthreads: 1.5", "threads", "1.5", "threads",
     "expected an integer, got the number 1.5"},
    {"type_null", "  dip_deg: 60", "  dip_deg:", "dip_deg", "dip_deg", "fault.dip_deg",
     "expected a number, got nothing (null)"},
    {"type_sequence", "  output_ka: [100, 200]", "  output_ka: 100", "output_ka", "100", "time.output_ka",
     "expected a sequence of output times (ka), got the number 100"},
    {"type_bad_point_in_polyline", "[[-100, 0], [100, 0]]", "[[-100, 0], [100, east]]", "[[-100, 0]", "east",
     "bodies[0].polylines[0][1][1]", "expected a number, got the string 'east'"},
    {"type_effects", "effects: [viscous_damping, body_motion]", "effects: viscous_damping", "effects",
     "viscous_damping", "effects", "expected a sequence of effect names, got the string 'viscous_damping'"},
    {"not_finite", "dip_deg: 60", "dip_deg: .nan", "dip_deg", ".nan", "fault.dip_deg",
     "must be a finite number (got .nan)"},
    // missing required keys (reported at the enclosing key; top level at 1:1)
    {"missing_nested", "  hanging_wall: block\n", "", "fault:", "fault", "fault.hanging_wall",
     "missing required key (in fault)"},
    {"missing_top", "materials:\n  - name: sand\n    friction: 0.3\n", "", "", "", "materials",
     "missing required key"},
    {"missing_in_list_item", "  - name: block\n    friction: 0.5", "  - friction: 0.5", "- friction", "friction",
     "bodies[1].name", "missing required key (in bodies[1])"},
    {"missing_tilt_rate", "  rate_deg_per_ka: 0.01\n", "", "tilt:", "tilt", "tilt.rate_deg_per_ka",
     "missing required key (give rate_deg_per_ka, or total_deg with over_ka)"},
    {"missing_over_ka", "  rate_deg_per_ka: 0.01", "  total_deg: 17", "tilt:", "tilt", "tilt.over_ka",
     "missing required key (in tilt)"},
    {"tilt_rate_and_total", "  rate_deg_per_ka: 0.01", "  rate_deg_per_ka: 0.01\n  total_deg: 17", "total_deg",
     "17", "tilt.total_deg", "give either rate_deg_per_ka, or total_deg with over_ka, not both"},
    {"tilt_over_zero", "  rate_deg_per_ka: 0.01", "  total_deg: 17\n  over_ka: 0", "over_ka", "0",
     "tilt.over_ka", "must be > 0 (got 0)"},
    {"missing_x_range_for_wave_base", "supply:\n", "supply:\n  placement: wave_base\n", "supply:", "supply",
     "supply.x_range_m", "missing required key (needed with placement: wave_base)"},
    // out-of-range values
    {"negative_radius", "min_m: 1", "min_m: -1", "radius:", "-1", "supply.radius.min_m", "must be > 0 (got -1)"},
    {"radius_min_above_max", "min_m: 1", "min_m: 3", "radius:", "2}", "supply.radius.max_m",
     "must be >= supply.radius.min_m (min 3 > max 2)"},
    {"dip_above_90", "dip_deg: 60", "dip_deg: 95", "dip_deg", "95", "fault.dip_deg",
     "must be in (0, 90) degrees (got 95)"},
    {"dip_zero", "dip_deg: 60", "dip_deg: 0", "dip_deg", "0", "fault.dip_deg", "must be in (0, 90) degrees (got 0)"},
    {"dip_direction", "  dip_deg: 60", "  dip_deg: 60\n  dip_direction: 0", "dip_direction", "0",
     "fault.dip_direction", "must be +1 (dips towards +x) or -1 (towards -x) (got 0)"},
    {"negative_skin", "viscous_damping: 1e5", "viscous_damping: 1e5\nneighbour_skin_m: -2", "neighbour_skin_m", "-2",
     "neighbour_skin_m", "must be >= 0 (got -2)"},
    {"negative_friction", "    friction: 0.3", "    friction: -0.1", "-0.1", "-0.1", "materials[0].friction",
     "must be >= 0 (got -0.1)"},
    {"negative_body_friction", "    friction: 0.5", "    friction: -1", "friction: -1", "-1", "bodies[1].friction",
     "must be >= 0 (got -1)"},
    {"package_interval_zero", "supply:\n", "supply:\n  package_interval_ka: 0\n", "package_interval_ka", "0",
     "supply.package_interval_ka", "must be > 0 (got 0)"},
    {"package_interval_longer_than_run", "supply:\n", "supply:\n  package_interval_ka: 600\n",
     "package_interval_ka", "600", "supply.package_interval_ka",
     "is longer than the run (time.duration_ka = 500): no package would be added"},
    {"too_many_packages", "supply:\n", "supply:\n  package_interval_ka: 1.0e-5\n", "package_interval_ka",
     "1.0e-5", "supply.package_interval_ka",
     "adds 50000000 packages over the run (time.duration_ka = 500); at most 10000000"},
    {"slip_rate_negative_start", "{from_ka: 100,", "{from_ka: -5,", "from_ka: -5", "-5",
     "fault.slip_rate[1].from_ka", "must be >= 0 (got -5)"},
    {"slip_rate_not_increasing", "{from_ka: 100,", "{from_ka: 0,", "rate_m_per_ka: 4", "0,",
     "fault.slip_rate[1].from_ka", "pieces must start at increasing times (0 then 0 ka)"},
    {"slip_rate_first_not_zero", "{from_ka: 0,", "{from_ka: 10,", "from_ka: 10", "10",
     "fault.slip_rate[0].from_ka", "the first piece must start at 0 ka (got 10)"},
    {"slip_rate_after_end", "{from_ka: 100,", "{from_ka: 500,", "from_ka: 500", "500",
     "fault.slip_rate[1].from_ka", "starts at or after the end of the run (time.duration_ka = 500)"},
    {"slip_rate_negative_rate", "rate_m_per_ka: 4}", "rate_m_per_ka: -4}", "-4}", "-4",
     "fault.slip_rate[1].rate_m_per_ka", "must be >= 0 (got -4)"},
    {"slip_rate_shorthand_negative",
     "  slip_rate:\n    - {from_ka: 0, rate_m_per_ka: 2}\n    - {from_ka: 100, rate_m_per_ka: 4}",
     "  slip_rate: -2", "slip_rate", "-2", "fault.slip_rate[0].rate_m_per_ka", "must be >= 0 (got -2)"},
    {"output_after_duration", "output_ka: [100, 200]", "output_ka: [100, 600]", "output_ka", "600",
     "time.output_ka[1]", "output time 600 ka is after the end of the run (time.duration_ka = 500)"},
    {"output_not_increasing", "output_ka: [100, 200]", "output_ka: [200, 100]", "output_ka", "100]",
     "time.output_ka[1]", "output times must increase (200 then 100)"},
    {"negative_duration", "duration_ka: 500", "duration_ka: -1", "duration_ka", "-1", "time.duration_ka",
     "must be > 0 (got -1)"},
    {"damping_ratio_above_one", "    friction: 0.3", "    friction: 0.3\n    normal_damping_ratio: 1",
     "normal_damping_ratio", "1", "materials[0].normal_damping_ratio", "must be < 1 (got 1)"},
    {"damping_ratio_without_dashpot", "    friction: 0.3", "    friction: 0.3\n    normal_damping_ratio: 0.2",
     "normal_damping_ratio", "0.2", "materials[0].normal_damping_ratio",
     "is 0.2 but the normal_dashpot effect is not in 'effects'"},
    {"material_window_unknown_material", "  radius: {min_m: 1, max_m: 2}",
     "  radius: {min_m: 1, max_m: 2}\n  material_windows:\n    - {material: mud, from_ka: 80, duration_ka: 10}",
     "material: mud", "mud", "supply.material_windows[0].material", "no material named 'mud' (materials: sand)",
     SEDEM_ERR_UNKNOWN_ID},
    {"material_window_overlaps_itself", "  radius: {min_m: 1, max_m: 2}",
     "  radius: {min_m: 1, max_m: 2}\n  material_windows:\n    - {material: sand, from_ka: 80, duration_ka: 10, every_ka: 5}",
     "every_ka", "5", "supply.material_windows[0].every_ka", "must be 0 (once) or >= duration_ka (10; got 5)"},
    {"material_window_after_the_end", "  radius: {min_m: 1, max_m: 2}",
     "  radius: {min_m: 1, max_m: 2}\n  material_windows:\n    - {material: sand, from_ka: 600, duration_ka: 10}",
     "from_ka: 600", "600", "supply.material_windows[0].from_ka",
     "is at or after the end of the run (time.duration_ka = 500): the window would hold no package"},
    {"rolling_friction_without_effect", "    friction: 0.3", "    friction: 0.3\n    rolling_friction: 0.2",
     "rolling_friction", "0.2", "materials[0].rolling_friction",
     "is 0.2 but the rolling_resistance effect is not in 'effects'"},
    {"rolling_damping_ratio_above_one", "    friction: 0.3", "    friction: 0.3\n    rolling_damping_ratio: 1.5",
     "rolling_damping_ratio", "1.5", "materials[0].rolling_damping_ratio", "must be < 1 (got 1.5)"},
    {"body_rolling_friction_without_effect", "  - name: block\n    friction: 0.5",
     "  - name: block\n    friction: 0.5\n    rolling_friction: 0.1", "rolling_friction", "0.1",
     "bodies[1].rolling_friction", "is 0.1 but the rolling_resistance effect is not in 'effects'"},
    {"rolling_resistance_without_rotation", "effects: [viscous_damping, body_motion]",
     "effects: [viscous_damping, body_motion, rolling_resistance]", "effects", "rolling_resistance", "effects[2]",
     "rolling_resistance needs the rotation effect (discs that cannot turn have nothing to resist rolling; effects: "
     "[viscous_damping, body_motion, rolling_resistance])"},
    {"viscous_damping_without_effect", "effects: [viscous_damping, body_motion]", "effects: [body_motion]",
     "viscous_damping:", "1e5", "viscous_damping",
     "is 100000 kg/s per m but the viscous_damping effect is not in 'effects'"},
    {"fault_without_body_motion", "effects: [viscous_damping, body_motion]", "effects: [viscous_damping]",
     "effects", "[viscous_damping]", "effects",
     "a fault moves a body, which needs the body_motion effect (effects: [viscous_damping])"},
    {"domain_inverted", "viscous_damping: 1e5", "viscous_damping: 1e5\ndomain: {min: [0, 0], max: [-10, 10]}",
     "domain", "[-10, 10]", "domain.max", "must exceed domain.min on both axes (min [0, 0], max [-10, 10])"},
    {"point_outside_domain", "viscous_damping: 1e5", "viscous_damping: 1e5\ndomain: {min: [-50, -50], max: [50, 50]}",
     "[[-100, 0]", "[-100, 0]", "bodies[0].polylines[0][0]",
     "point [-100, 0] m lies outside the domain box [-50, -50] .. [50, 50]"},
    {"time_step_above_limit", "  duration_ka: 500", "  duration_ka: 500\n  time_step_safety: 1.5", "time_step_safety",
     "1.5", "time.time_step_safety", "must be <= 1.41, the stability limit of one contact (got 1.5)"},
    {"time_step_zero", "  duration_ka: 500", "  duration_ka: 500\n  time_step_safety: 0", "time_step_safety", "0",
     "time.time_step_safety", "must be > 0 (got 0)"},
    {"analysis_unknown_key", "viscous_damping: 1e5", "viscous_damping: 1e5\nanalysis: {strain_window: 1.5}",
     "strain_window", "strain_window", "analysis.strain_window",
     "unknown key; did you mean 'strain_window_ka'? (keys of analysis: strain_window_ka, strain_neighbour_radius_m, "
     "strain_min_neighbours, profile_spacing_m, front_window_m, brink_slope_deg, toe_slope_deg, foreset_fractions)"},
    {"analysis_window_zero", "viscous_damping: 1e5", "viscous_damping: 1e5\nanalysis: {strain_window_ka: 0}",
     "strain_window_ka", "0}", "analysis.strain_window_ka", "must be > 0 (got 0)"},
    {"analysis_min_neighbours", "viscous_damping: 1e5", "viscous_damping: 1e5\nanalysis: {strain_min_neighbours: 1}",
     "strain_min_neighbours", "1}", "analysis.strain_min_neighbours",
     "must be >= 2 (a 2D fit needs two independent neighbours; got 1)"},
    {"analysis_slopes", "viscous_damping: 1e5", "viscous_damping: 1e5\nanalysis: {brink_slope_deg: 5, toe_slope_deg: 8}",
     "toe_slope_deg", "8}", "analysis.toe_slope_deg",
     "must satisfy 0 < toe_slope_deg < brink_slope_deg < 90 (got 8 and 5)"},
    {"analysis_fractions", "viscous_damping: 1e5", "viscous_damping: 1e5\nanalysis: {foreset_fractions: [0.8, 0.2]}",
     "foreset_fractions", "[0.8, 0.2]", "analysis.foreset_fractions",
     "must be [low, high] with 0 <= low < high <= 1 (got [0.8, 0.2])"},
    {"analysis_fractions_type", "viscous_damping: 1e5", "viscous_damping: 1e5\nanalysis: {foreset_fractions: 0.2}",
     "foreset_fractions", "0.2}", "analysis.foreset_fractions",
     "expected two fractions [low, high] of the front height, got the number 0.2"},
    {"threads_negative", "viscous_damping: 1e5", "viscous_damping: 1e5\nthreads: -2", "threads", "-2", "threads",
     "must be in [0, 1024] (0 = OpenMP's default; got -2)"},
    {"seed_negative", "viscous_damping: 1e5", "viscous_damping: 1e5\nseed: -1", "seed", "-1", "seed",
     "expected a non-negative integer, got the number -1"},
    // polylines
    {"polyline_one_point", "[[-100, 0], [100, 0]]", "[[-100, 0]]", "[[-100, 0]]", "[[-100, 0]]",
     "bodies[0].polylines[0]", "a polyline needs at least 2 points (got 1)"},
    {"polyline_zero_length", "[[-100, 0], [100, 0]]", "[[-100, 0], [-100, 0]]", "[[-100, 0]", "[-100, 0]]",
     "bodies[0].polylines[0][1]", "repeats point [-100, 0] (a segment of zero length)"},
    {"closed_polyline_two_points", "[[-100, 0], [100, 0]]", "{points: [[-100, 0], [100, 0]], closed: true}",
     "points:", "{points", "bodies[0].polylines[0]", "a closed polyline needs at least 3 points (got 2)"},
    {"closed_flag_type", "[[-100, 0], [100, 0]]", "{points: [[-100, 0], [100, 0]], closed: yes}", "points:",
     "yes", "bodies[0].polylines[0].closed", "expected true or false, got the string 'yes'"},
    {"body_without_polylines", "      - [[-100, 0], [100, 0]]", "      []", "      []", "[]", "bodies[0].polylines",
     "a body needs at least one polyline"},
    {"duplicate_body_name", "  - name: block", "  - name: floor", "name: floor\n    friction", "floor",
     "bodies[1].name", "body 'floor' is defined twice"},
    // names that refer to nothing
    {"unknown_material", "supply:\n", "supply:\n  material: gravel\n", "material: gravel", "gravel",
     "supply.material", "no material named 'gravel' (materials: sand)", SEDEM_ERR_UNKNOWN_ID},
    {"unknown_fault_body", "hanging_wall: block", "hanging_wall: blok", "blok", "blok", "fault.hanging_wall",
     "no body named 'blok'; did you mean 'block'? (bodies: floor, block)", SEDEM_ERR_UNKNOWN_ID},
    {"unknown_tilt_body", "  body: floor", "  body: basement", "basement", "basement", "tilt.body",
     "no body named 'basement' (bodies: floor, block)", SEDEM_ERR_UNKNOWN_ID},
    {"tilt_of_the_hanging_wall", "  body: floor", "  body: block", "body: block", "block", "tilt.body",
     "body 'block' is the fault's hanging wall; one body cannot both slip on the fault and tilt"},
    {"unknown_effect", "effects: [viscous_damping, body_motion]", "effects: [viscous_damping, body_motion, rotaton]",
     "effects", "rotaton", "effects[2]",
     "unknown effect 'rotaton'; did you mean 'rotation'? (effects: rotation, normal_dashpot, viscous_damping, "
     "body_motion, energy_tracking, rolling_resistance, bonds, strain_tracking, cumulative_strain)"},
    {"bond_without_effect", "    friction: 0.3", "    friction: 0.3\n    bond: {tensile_strength: 1e6, shear_strength: 1e6}",
     "bond:", "{tensile", "materials[0].bond", "bonds need the bonds effect, which is not in 'effects'"},
    {"bond_strength_not_positive", "    friction: 0.3", "    friction: 0.3\n    bond: {tensile_strength: -1, shear_strength: 1e6}",
     "bond:", "-1", "materials[0].bond.tensile_strength", "must be > 0 (got -1)"},
    {"bond_gap_beyond_the_skin", "    friction: 0.3",
     "    friction: 0.3\n    bond: {tensile_strength: 1e6, shear_strength: 1e6, max_gap_m: 0.5}", "bond:", "0.5",
     "materials[0].bond.max_gap_m",
     "is 0.5 m, more than the neighbour skin (automatic: at least 0.4 x supply.radius.min_m = 0.4 m); pairs that far "
     "apart are not in the lists bonds are made from"},
    {"lithification_without_threshold", "  output_ka: [100, 200]\n",
     "  output_ka: [100, 200]\nlithification:\n  bond: {tensile_strength: 1e6, shear_strength: 1e6}\n",
     "  bond: {tensile", "bond", "lithification", "needs age_ka > 0 or burial_depth_m > 0 (what makes a disc lithify)"},
    {"duplicate_effect", "effects: [viscous_damping, body_motion]",
     "effects: [viscous_damping, body_motion, viscous_damping]", "effects", "viscous_damping]", "effects[2]",
     "effect 'viscous_damping' is listed twice"},
    {"unknown_placement", "supply:\n", "supply:\n  placement: shorline\n", "shorline", "shorline",
     "supply.placement", "unknown placement 'shorline'; did you mean 'shoreline'? (placements: shoreline, wave_base)"},
    {"unknown_distribution", "{min_m: 1, max_m: 2}", "{distribution: normal, min_m: 1, max_m: 2}", "radius:",
     "normal", "supply.radius.distribution",
     "unknown distribution 'normal' (distributions: uniform, truncated_exponential, discrete)"},
    {"mean_out_of_range", "{min_m: 1, max_m: 2}", "{distribution: truncated_exponential, min_m: 1, max_m: 2, mean_m: 1.6}",
     "radius:", "1.6", "supply.radius.mean_m",
     "must lie between min_m and (min_m + max_m)/2, (1, 1.5) m, for a truncated exponential (got 1.6)"},
    {"mean_with_uniform", "{min_m: 1, max_m: 2}", "{min_m: 1, max_m: 2, mean_m: 1.2}", "radius:", "mean_m",
     "supply.radius.mean_m", "only used with distribution: truncated_exponential (distribution is uniform)"},
    {"discrete_weights_length", "{min_m: 1, max_m: 2}", "{distribution: discrete, radii_m: [1, 2], weights: [3]}",
     "radius:", "[3]", "supply.radius.weights", "needs one weight per radius (2 radii, 1 weights)"},
    {"discrete_missing_radii", "{min_m: 1, max_m: 2}", "{distribution: discrete, weights: [3]}", "radius:",
     "radius", "supply.radius.radii_m", "missing required key (in supply.radius)"},
    {"discrete_negative_weight", "{min_m: 1, max_m: 2}", "{distribution: discrete, radii_m: [1, 2], weights: [1, -1]}",
     "radius:", "-1]", "supply.radius.weights[1]", "must be >= 0 (got -1)"},
    {"discrete_min_mismatch", "{min_m: 1, max_m: 2}", "{distribution: discrete, min_m: 0.5, radii_m: [1, 2], weights: [1, 1]}",
     "radius:", "0.5", "supply.radius.min_m",
     "must equal the smallest of radii_m (1) for a discrete distribution (got 0.5; leave it out to take it)"},
    {"wave_base_x_range", "supply:\n", "supply:\n  placement: wave_base\n  x_range_m: [500, 100]\n", "x_range_m",
     "[500, 100]", "supply.x_range_m", "must be [x_min, x_max] with x_min < x_max (got [500, 100])"},
};

class SceneErrorCase : public ::testing::TestWithParam<Case> {};

TEST_P(SceneErrorCase, MessageNamesFileLineAndKeyPath) {
    const Case &c = GetParam();
    const std::string text = edited(c);
    const auto [line, column] = where(text, c);
    try {
        parse_scene_text(text, "exp.yaml");
        FAIL() << "no error for:\n" << text;
    } catch (const SceneError &e) {
        EXPECT_EQ(e.file, "exp.yaml");
        EXPECT_EQ(e.line, line) << e.what();
        EXPECT_EQ(e.column, column) << e.what();
        EXPECT_EQ(e.key_path, c.path) << e.what();
        EXPECT_EQ(e.detail, c.detail) << e.what();
        EXPECT_EQ(e.status, c.status) << e.what();
        std::string want = "exp.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
        if (*c.path) want += std::string(c.path) + ": ";
        EXPECT_EQ(std::string(e.what()), want + c.detail);
    }
}

INSTANTIATE_TEST_SUITE_P(Scene, SceneErrorCase, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<Case> &info) { return std::string(info.param.name); });

TEST(SceneErrors, BaseSceneIsValid) { EXPECT_NO_THROW(parse_scene_text(base, "base.yaml")); }

TEST(SceneErrors, TheIssuesExampleMessage) {
    std::string t = base;
    t.replace(t.find("{from_ka: 100,"), 14, "{from_ka: -5,");
    try {
        parse_scene_text(t, "exp1.yaml");
        FAIL();
    } catch (const Error &e) {  // a sedem::Error
        EXPECT_EQ(e.status, SEDEM_ERR_INVALID_ARGUMENT);
        EXPECT_EQ(std::string(e.what()), "exp1.yaml:22:17: fault.slip_rate[1].from_ka: must be >= 0 (got -5)");
    }
}

// A value from the file is quoted with its control characters escaped: a message must not drive
// the terminal it is printed on.
TEST(SceneErrors, ControlCharactersAreEscapedInMessages) {
    std::string t = base;
    const std::size_t at = t.find("supply:\n");
    ASSERT_NE(at, std::string::npos);
    t.replace(at, 8, "supply:\n  material: \"sed\\e[31mred\\u009b\"\n");
    try {
        parse_scene_text(t, "esc.yaml");
        FAIL() << "an unknown material was accepted";
    } catch (const Error &e) {
        const std::string m = e.what();
        EXPECT_EQ(m.find('\x1b'), std::string::npos) << m;
        EXPECT_EQ(m.find("\xc2\x9b"), std::string::npos) << m;
        EXPECT_NE(m.find("sed\\x1b[31mred\\u009b"), std::string::npos) << m;
    }
}

TEST(SceneErrors, WholeFileProblems) {
    auto message = [](const std::string &text) {
        try {
            parse_scene_text(text, "f.yaml");
        } catch (const SceneError &e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(""), "f.yaml:1:1: the scene is empty: expected a mapping with at least 'materials' and 'bodies'");
    EXPECT_EQ(message("# only a comment\n"),
              "f.yaml:1:1: the scene is empty: expected a mapping with at least 'materials' and 'bodies'");
    EXPECT_EQ(message("- a\n- b\n"), "f.yaml:1:1: expected a mapping, got a sequence of 2 items");
    const int second = static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 2;  // after "---"
    EXPECT_EQ(message(base + "---\nmaterials: []\n"), "f.yaml:" + std::to_string(second) +
                                                          ":1: a scene file holds one YAML document; found 2 "
                                                          "(separated by ---)");
    EXPECT_EQ(message("materials: []\nbodies: []\n"), "f.yaml:1:12: materials: at least one material is needed");
    EXPECT_EQ(message("materials: [{name: a}]\nbodies: []\n"), "f.yaml:2:9: bodies: at least one body is needed");
}

}  // namespace
}  // namespace sedem::scene

namespace sedem::scene {
namespace {

// The error table of docs/scene-format.md shows real messages for edits of the Exp 1 scene; keep
// it true.
TEST(SceneErrors, TheDocumentedMessagesAreReal) {
    std::ifstream in(test::example("exp1_footwall_fault.yaml"));
    std::ostringstream os;
    os << in.rdbuf();
    const std::string exp1 = os.str();
    std::ifstream din(SEDEM_SCENE_FORMAT_DOC);
    std::ostringstream ds;
    ds << din.rdbuf();
    const std::string doc = ds.str();
    const std::pair<const char *, const char *> edits[] = {
        {"  dip_deg: 60 ", "\tdip_deg: 60 "},
        {"  dip_deg: 60 ", "  dip: 60 "},
        {"  dip_deg: 60 ", "  dip_deg: 60\n  dip_deg: 45 "},
        {"  dip_deg: 60 ", "  dip_deg: steep "},
        {"  hanging_wall: hanging_wall ", "  "},
        {"    - {from_ka: 0, rate_m_per_ka: 2}", "    - {from_ka: 0, rate_m_per_ka: 2}\n    - {from_ka: -5, rate_m_per_ka: 4}"},
        {"    min_m: 6.25", "    min_m: 20"},
        {"  hanging_wall: hanging_wall ", "  hanging_wall: hangingwall "},
        {"effects: [viscous_damping, body_motion, strain_tracking]", "effects: [viscous_damping, rotaton]"},
        {"output_ka: [100, 200, 300, 400, 500]", "output_ka: [100, 200, 300, 400, 600]"},
        {"      - [[-3000, 600], [-3000, 0], [0, 0], [866.03, -1500]]", "      - [[-3000, 600]]"},
    };
    for (auto &[from, to] : edits) {
        std::string text = exp1;
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, std::string(from).size(), to);
        try {
            parse_scene_text(text, "exp1.yaml");
            ADD_FAILURE() << "no error for the edit " << to;
        } catch (const SceneError &e) {
            EXPECT_NE(doc.find(std::string("`") + e.what() + "`"), std::string::npos)
                << "docs/scene-format.md does not show: " << e.what();
        }
    }
}

}  // namespace
}  // namespace sedem::scene
