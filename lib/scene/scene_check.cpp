#include "scene/scene_check.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdio>
#include <sstream>

#include "core/simulation.hpp"  // kMaxThreads
#include "physics/effects.hpp"

namespace sedem::scene {

namespace {

// Control characters of the file's values (a terminal escape sequence in a name, say) as \xNN,
// C1 controls in UTF-8 (C2 80 to C2 9F) included: a message is printed, and must not drive the
// terminal it is printed on.
std::string escape_controls(const std::string &s) {
    std::string out;
    out.reserve(s.size());
    char buf[8];
    for (std::size_t k = 0; k < s.size(); ++k) {
        const auto c = static_cast<unsigned char>(s[k]);
        const bool c1 = c == 0xC2 && k + 1 < s.size() && static_cast<unsigned char>(s[k + 1]) >= 0x80 &&
                        static_cast<unsigned char>(s[k + 1]) <= 0x9F;
        if (c < 0x20 || c == 0x7F) {
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else if (c1) {
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(s[++k]));
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

std::string location_text(const std::string &file, int line, int column, const std::string &path,
                          const std::string &detail) {
    std::ostringstream os;
    if (!file.empty()) {
        os << file;
        if (line > 0) {
            os << ':' << line;
            if (column > 0) os << ':' << column;
        }
        os << ": ";
    }
    if (!path.empty()) os << path << ": ";
    os << detail;
    return os.str();
}

// Builds one message; numbers print with 10 significant digits, like sedem::fail.
template <class... A> std::string cat(const A &...parts) {
    std::ostringstream os;
    os.precision(10);
    (os << ... << parts);
    return os.str();
}

std::string point_text(const std::array<double, 2> &p) { return cat("[", p[0], ", ", p[1], "]"); }

std::string join(const std::vector<std::string> &v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
}

bool finite(double v) { return std::isfinite(v); }

// The checks. Each returns early with the first issue; `fail_at` records it.
class Checker {
  public:
    explicit Checker(const SceneSpec &s) : s_(s) {}

    std::optional<SceneIssue> run() {
        if (top() || materials() || bodies() || time() || fault() || tilt() || sea_level() || supply() || analysis() || lithification())
            return issue_;
        return std::nullopt;
    }

  private:
    const SceneSpec &s_;
    std::optional<SceneIssue> issue_;

    template <class... A> bool fail_at(const std::string &path, const A &...parts) {
        issue_ = SceneIssue{SEDEM_ERR_INVALID_ARGUMENT, path, cat(parts...)};
        return true;
    }
    template <class... A> bool unknown_at(const std::string &path, const A &...parts) {
        issue_ = SceneIssue{SEDEM_ERR_UNKNOWN_ID, path, cat(parts...)};
        return true;
    }
    bool need_finite(const std::string &path, double v) {
        return !finite(v) && fail_at(path, "must be a finite number (got ", v, ")");
    }
    bool need_positive(const std::string &path, double v) {
        return need_finite(path, v) || (!(v > 0) && fail_at(path, "must be > 0 (got ", v, ")"));
    }
    bool need_non_negative(const std::string &path, double v) {
        return need_finite(path, v) || (v < 0 && fail_at(path, "must be >= 0 (got ", v, ")"));
    }
    bool need_point(const std::string &path, const std::array<double, 2> &p) {
        return (!finite(p[0]) || !finite(p[1])) && fail_at(path, "coordinates must be finite (got ", point_text(p), ")");
    }
    bool need_inside(const std::string &path, const std::array<double, 2> &p) {
        const bool in = p[0] >= s_.domain_min[0] && p[0] <= s_.domain_max[0] && p[1] >= s_.domain_min[1] &&
                        p[1] <= s_.domain_max[1];
        return !in && fail_at(path, "point ", point_text(p), " m lies outside the domain box ", point_text(s_.domain_min),
                              " .. ", point_text(s_.domain_max));
    }
    bool has_effect(const char *name) const {
        return std::find(s_.effects.begin(), s_.effects.end(), name) != s_.effects.end();
    }
    std::vector<std::string> body_names() const {
        std::vector<std::string> v;
        for (auto &b : s_.bodies) v.push_back(b.name);
        return v;
    }
    std::vector<std::string> material_names() const {
        std::vector<std::string> v;
        for (auto &m : s_.materials) v.push_back(m.name);
        return v;
    }
    bool need_reference(const std::string &path, const std::string &name, const std::vector<std::string> &names,
                        const char *what, const char *plural) {
        if (std::find(names.begin(), names.end(), name) != names.end()) return false;
        const std::string near = closest_match(name, names);
        return unknown_at(path, "no ", what, " named '", name, "'",
                          near.empty() ? std::string() : "; did you mean '" + near + "'?",
                          " (", plural, ": ", join(names), ")");
    }

    bool top() {
        if (need_point("domain.min", s_.domain_min) || need_point("domain.max", s_.domain_max)) return true;
        for (int d = 0; d < 2; ++d)
            if (!(s_.domain_max[d] > s_.domain_min[d]))
                return fail_at("domain.max", "must exceed domain.min on both axes (min ", point_text(s_.domain_min),
                               ", max ", point_text(s_.domain_max), ")");
        if (need_point("gravity", s_.gravity) || need_non_negative("viscous_damping", s_.viscous_damping) ||
            need_non_negative("neighbour_skin_m", s_.neighbour_skin_m))
            return true;
        std::set<std::string> seen;
        for (std::size_t i = 0; i < s_.effects.size(); ++i) {
            const std::string path = cat("effects[", i, "]");
            const std::string &e = s_.effects[i];
            const auto &names = scene_effect_names();
            if (std::find(names.begin(), names.end(), e) == names.end()) {
                const std::string near = closest_match(e, names);
                return fail_at(path, "unknown effect '", e, "'",
                               near.empty() ? std::string() : "; did you mean '" + near + "'?", " (effects: ",
                               join(names), ")");
            }
            if (!seen.insert(e).second) return fail_at(path, "effect '", e, "' is listed twice");
            if (e == "rolling_resistance" && !has_effect("rotation"))
                return fail_at(path, "rolling_resistance needs the rotation effect (discs that cannot turn have nothing "
                                     "to resist rolling; effects: [", join(s_.effects), "])");
        }
        if (s_.viscous_damping > 0 && !has_effect("viscous_damping"))
            return fail_at("viscous_damping", "is ", s_.viscous_damping,
                           " kg/s per m but the viscous_damping effect is not in 'effects'");
        if (s_.threads < 0 || s_.threads > kMaxThreads)
            return fail_at("threads", "must be in [0, ", kMaxThreads, "] (0 = OpenMP's default; got ", s_.threads, ")");
        return false;
    }

    bool materials() {
        if (s_.materials.empty()) return fail_at("materials", "at least one material is needed");
        std::set<std::string> seen;
        for (std::size_t i = 0; i < s_.materials.size(); ++i) {
            const auto &m = s_.materials[i];
            const std::string p = cat("materials[", i, "].");
            if (m.name.empty()) return fail_at(p + "name", "must not be empty");
            if (!seen.insert(m.name).second) return fail_at(p + "name", "material '", m.name, "' is defined twice");
            if (need_positive(p + "density", m.density) || need_positive(p + "normal_stiffness", m.normal_stiffness) ||
                need_non_negative(p + "shear_stiffness", m.shear_stiffness) ||
                need_non_negative(p + "friction", m.friction) ||
                need_non_negative(p + "normal_damping_ratio", m.normal_damping_ratio) ||
                need_non_negative(p + "rolling_friction", m.rolling_friction) ||
                need_non_negative(p + "rolling_damping_ratio", m.rolling_damping_ratio))
                return true;
            if (m.rolling_damping_ratio >= 1)
                return fail_at(p + "rolling_damping_ratio", "must be < 1 (got ", m.rolling_damping_ratio, ")");
            if (m.rolling_friction > 0 && !has_effect("rolling_resistance"))
                return fail_at(p + "rolling_friction", "is ", m.rolling_friction,
                               " but the rolling_resistance effect is not in 'effects'");
            if (m.normal_damping_ratio >= 1)
                return fail_at(p + "normal_damping_ratio", "must be < 1 (got ", m.normal_damping_ratio, ")");
            if (m.normal_damping_ratio > 0 && !has_effect("normal_dashpot"))
                return fail_at(p + "normal_damping_ratio", "is ", m.normal_damping_ratio,
                               " but the normal_dashpot effect is not in 'effects'");
            if (m.cohesive && bond_spec(p + "bond.", m.bond)) return true;
        }
        return false;
    }

    bool bond_spec(const std::string &p, const BondSpec &b) {
        if (need_positive(p + "tensile_strength", b.tensile_strength) ||
            need_positive(p + "shear_strength", b.shear_strength) ||
            need_non_negative(p + "normal_stiffness", b.normal_stiffness) ||
            need_non_negative(p + "shear_stiffness", b.shear_stiffness) ||
            need_non_negative(p + "max_gap_m", b.max_gap_m))
            return true;
        // Pairs farther apart than the neighbour skin are not in the lists bonds are made from. The
        // automatic skin is 0.2 mean diameters of the discs at the first build, at least 0.4 of the
        // supply's smallest radius.
        const bool automatic = !(s_.neighbour_skin_m > 0);
        const double skin = automatic ? 0.4 * s_.supply.radius.min : s_.neighbour_skin_m;
        if (b.max_gap_m > skin)
            return fail_at(p + "max_gap_m", "is ", b.max_gap_m, " m, more than the neighbour skin (",
                           automatic ? "automatic: at least 0.4 x supply.radius.min_m = " : "neighbour_skin_m = ", skin,
                           " m); pairs that far apart are not in the lists bonds are made from");
        if (!has_effect("bonds"))
            return fail_at(p.substr(0, p.size() - 1), "bonds need the bonds effect, which is not in 'effects'");
        return false;
    }

    bool lithification() {
        const auto &l = s_.lithification;
        if (!l.enabled) return false;
        if (need_non_negative("lithification.age_ka", l.age_ka) ||
            need_non_negative("lithification.burial_depth_m", l.burial_depth_m))
            return true;
        if (!(l.age_ka > 0) && !(l.burial_depth_m > 0))
            return fail_at("lithification", "needs age_ka > 0 or burial_depth_m > 0 (what makes a disc lithify)");
        return bond_spec("lithification.bond.", l.bond);
    }

    bool bodies() {
        if (s_.bodies.empty()) return fail_at("bodies", "at least one body is needed");
        std::set<std::string> seen;
        for (std::size_t i = 0; i < s_.bodies.size(); ++i) {
            const auto &b = s_.bodies[i];
            const std::string p = cat("bodies[", i, "].");
            if (b.name.empty()) return fail_at(p + "name", "must not be empty");
            if (!seen.insert(b.name).second) return fail_at(p + "name", "body '", b.name, "' is defined twice");
            if (need_non_negative(p + "friction", b.friction) || need_non_negative(p + "rolling_friction", b.rolling_friction) ||
                need_non_negative(p + "element_radius_m", b.element_radius_m))
                return true;
            if (b.rolling_friction > 0 && !has_effect("rolling_resistance"))
                return fail_at(p + "rolling_friction", "is ", b.rolling_friction,
                               " but the rolling_resistance effect is not in 'effects'");
            if (b.polylines.empty()) return fail_at(p + "polylines", "a body needs at least one polyline");
            if (!b.closed.empty() && b.closed.size() != b.polylines.size())
                return fail_at(p + "polylines", "has ", b.polylines.size(), " polylines but ", b.closed.size(),
                               " 'closed' flags");
            for (std::size_t j = 0; j < b.polylines.size(); ++j) {
                const auto &line = b.polylines[j];
                const std::string lp = cat(p, "polylines[", j, "]");
                const bool closed = !b.closed.empty() && b.closed[j];
                if (line.size() < 2) return fail_at(lp, "a polyline needs at least 2 points (got ", line.size(), ")");
                if (closed && line.size() < 3)
                    return fail_at(lp, "a closed polyline needs at least 3 points (got ", line.size(), ")");
                for (std::size_t k = 0; k < line.size(); ++k) {
                    const std::string pp = cat(lp, "[", k, "]");
                    if (need_point(pp, line[k]) || need_inside(pp, line[k])) return true;
                    const std::size_t next = k + 1 < line.size() ? k + 1 : (closed ? 0 : k);
                    if (next != k && line[next] == line[k])
                        return fail_at(cat(lp, "[", next, "]"), "repeats point ", point_text(line[k]),
                                       " (a segment of zero length)");
                }
            }
        }
        return false;
    }

    bool analysis() {
        const auto &a = s_.analysis;
        if (need_positive("analysis.strain_window_ka", a.strain_window_ka) ||
            need_non_negative("analysis.strain_neighbour_radius_m", a.strain_neighbour_radius_m) ||
            need_non_negative("analysis.profile_spacing_m", a.profile_spacing_m) ||
            need_non_negative("analysis.front_window_m", a.front_window_m) ||
            need_positive("analysis.brink_slope_deg", a.brink_slope_deg) ||
            need_positive("analysis.toe_slope_deg", a.toe_slope_deg) ||
            need_finite("analysis.foreset_fractions[0]", a.foreset_fractions[0]) ||
            need_finite("analysis.foreset_fractions[1]", a.foreset_fractions[1]))
            return true;
        if (a.strain_min_neighbours < 2)
            return fail_at("analysis.strain_min_neighbours", "must be >= 2 (a 2D fit needs two independent neighbours; got ",
                           a.strain_min_neighbours, ")");
        if (a.brink_slope_deg >= 90 || a.toe_slope_deg >= a.brink_slope_deg)
            return fail_at("analysis.toe_slope_deg", "must satisfy 0 < toe_slope_deg < brink_slope_deg < 90 (got ",
                           a.toe_slope_deg, " and ", a.brink_slope_deg, ")");
        const double lo = a.foreset_fractions[0], hi = a.foreset_fractions[1];
        if (!(lo >= 0 && lo < hi && hi <= 1))
            return fail_at("analysis.foreset_fractions", "must be [low, high] with 0 <= low < high <= 1 (got [", lo,
                           ", ", hi, "])");
        return false;
    }

    bool time() {
        const auto &t = s_.time;
        if (need_positive("time.duration_ka", t.duration_ka) ||
            need_positive("time.model_seconds_per_ka", t.model_seconds_per_ka) ||
            need_non_negative("time.settle_model_seconds", t.settle_model_seconds) ||
            need_positive("time.packet_ka", t.packet_ka) ||
            need_positive("time.time_step_safety", t.time_step_safety))
            return true;
        if (t.time_step_safety > 1.41)
            return fail_at("time.time_step_safety", "must be <= 1.41, the stability limit of one contact (got ",
                           t.time_step_safety, ")");
        for (std::size_t i = 0; i < t.output_ka.size(); ++i) {
            const std::string p = cat("time.output_ka[", i, "]");
            const double v = t.output_ka[i];
            if (need_non_negative(p, v)) return true;
            if (v > t.duration_ka)
                return fail_at(p, "output time ", v, " ka is after the end of the run (time.duration_ka = ",
                               t.duration_ka, ")");
            if (i > 0 && !(v > t.output_ka[i - 1]))
                return fail_at(p, "output times must increase (", t.output_ka[i - 1], " then ", v, ")");
        }
        return false;
    }

    bool motion_needs_effect(const char *what) {
        return !has_effect("body_motion") &&
               fail_at("effects", "a ", what, " moves a body, which needs the body_motion effect (effects: [",
                       join(s_.effects), "])");
    }

    bool fault() {
        const auto &f = s_.fault;
        if (!f.enabled) return false;
        if (need_reference("fault.hanging_wall", f.hanging_wall, body_names(), "body", "bodies")) return true;
        if (need_point("fault.trace", f.trace) || need_inside("fault.trace", f.trace)) return true;
        if (need_finite("fault.dip_deg", f.dip_deg)) return true;
        if (!(f.dip_deg > 0 && f.dip_deg < 90))
            return fail_at("fault.dip_deg", "must be in (0, 90) degrees (got ", f.dip_deg, ")");
        if (f.dip_direction != 1 && f.dip_direction != -1)
            return fail_at("fault.dip_direction", "must be +1 (dips towards +x) or -1 (towards -x) (got ",
                           f.dip_direction, ")");
        if (f.slip_rate.empty()) return fail_at("fault.slip_rate", "needs at least one piece");
        for (std::size_t i = 0; i < f.slip_rate.size(); ++i) {
            const std::string p = cat("fault.slip_rate[", i, "].");
            const auto &r = f.slip_rate[i];
            if (need_non_negative(p + "from_ka", r.from_ka) || need_non_negative(p + "rate_m_per_ka", r.rate))
                return true;
            if (i == 0 && r.from_ka != 0)
                return fail_at(p + "from_ka", "the first piece must start at 0 ka (got ", r.from_ka, ")");
            if (i > 0 && !(r.from_ka > f.slip_rate[i - 1].from_ka))
                return fail_at(p + "from_ka", "pieces must start at increasing times (", f.slip_rate[i - 1].from_ka,
                               " then ", r.from_ka, " ka)");
            if (i > 0 && !(r.from_ka < s_.time.duration_ka))
                return fail_at(p + "from_ka", "starts at or after the end of the run (time.duration_ka = ",
                               s_.time.duration_ka, ")");
        }
        return motion_needs_effect("fault");
    }

    bool tilt() {
        const auto &t = s_.tilt;
        if (!t.enabled) return false;
        if (need_reference("tilt.body", t.body, body_names(), "body", "bodies")) return true;
        if (s_.fault.enabled && t.body == s_.fault.hanging_wall)
            return fail_at("tilt.body", "body '", t.body,
                           "' is the fault's hanging wall; one body cannot both slip on the fault and tilt");
        if (need_point("tilt.hinge", t.hinge) || need_finite("tilt.rate_deg_per_ka", t.rate_deg_per_ka)) return true;
        return motion_needs_effect("tilt");
    }

    bool sea_level() {
        return need_finite("sea_level.initial_m", s_.sea_level.initial) ||
               need_finite("sea_level.rate_m_per_ka", s_.sea_level.rate);
    }

    bool radius(const RadiusSpec &r) {
        const std::vector<std::string> kinds{"uniform", "truncated_exponential", "discrete"};
        if (std::find(kinds.begin(), kinds.end(), r.distribution) == kinds.end()) {
            const std::string near = closest_match(r.distribution, kinds);
            return fail_at("supply.radius.distribution", "unknown distribution '", r.distribution, "'",
                           near.empty() ? std::string() : "; did you mean '" + near + "'?", " (distributions: ",
                           join(kinds), ")");
        }
        if (need_positive("supply.radius.min_m", r.min) || need_positive("supply.radius.max_m", r.max)) return true;
        if (r.min > r.max)
            return fail_at("supply.radius.max_m", "must be >= supply.radius.min_m (min ", r.min, " > max ", r.max, ")");
        if (r.distribution == "truncated_exponential") {
            const double mid = 0.5 * (r.min + r.max);
            if (need_finite("supply.radius.mean_m", r.mean)) return true;
            if (!(r.mean > r.min && r.mean < mid))
                return fail_at("supply.radius.mean_m", "must lie between min_m and (min_m + max_m)/2, (", r.min, ", ",
                               mid, ") m, for a truncated exponential (got ", r.mean, ")");
        }
        if (r.distribution == "discrete") {
            if (r.radii.empty()) return fail_at("supply.radius.radii_m", "needs at least one radius");
            if (r.weights.size() != r.radii.size())
                return fail_at("supply.radius.weights", "needs one weight per radius (", r.radii.size(),
                               " radii, ", r.weights.size(), " weights)");
            double sum = 0;
            for (std::size_t i = 0; i < r.radii.size(); ++i) {
                if (need_positive(cat("supply.radius.radii_m[", i, "]"), r.radii[i]) ||
                    need_non_negative(cat("supply.radius.weights[", i, "]"), r.weights[i]))
                    return true;
                sum += r.weights[i];
            }
            if (!(sum > 0)) return fail_at("supply.radius.weights", "must not all be 0");
            const double lo = *std::min_element(r.radii.begin(), r.radii.end());
            const double hi = *std::max_element(r.radii.begin(), r.radii.end());
            if (r.min != lo)
                return fail_at("supply.radius.min_m", "must equal the smallest of radii_m (", lo,
                               ") for a discrete distribution (got ", r.min, "; leave it out to take it)");
            if (r.max != hi)
                return fail_at("supply.radius.max_m", "must equal the largest of radii_m (", hi,
                               ") for a discrete distribution (got ", r.max, "; leave it out to take it)");
        }
        return false;
    }

    bool supply() {
        const auto &u = s_.supply;
        if (need_positive("supply.area_m2_per_ka", u.area_per_ka) ||
            need_positive("supply.package_interval_ka", u.package_interval_ka))
            return true;
        if (u.package_interval_ka > s_.time.duration_ka)
            return fail_at("supply.package_interval_ka", "is longer than the run (time.duration_ka = ",
                           s_.time.duration_ka, "): no package would be added");
        // Package indices are ints, and a run of more packages than this never ends in practice.
        constexpr double max_packages = 1e7;
        if (s_.time.duration_ka / u.package_interval_ka > max_packages)
            return fail_at("supply.package_interval_ka", "adds ", std::ceil(s_.time.duration_ka / u.package_interval_ka),
                           " packages over the run (time.duration_ka = ", s_.time.duration_ka, "); at most ",
                           max_packages);
        if (radius(u.radius)) return true;
        if (u.material.empty())
            return fail_at("supply.material", "must name a material (materials: ", join(material_names()), ")");
        if (need_reference("supply.material", u.material, material_names(), "material", "materials")) return true;
        for (std::size_t i = 0; i < u.material_windows.size(); ++i) {
            const MaterialWindow &w = u.material_windows[i];
            const std::string p = cat("supply.material_windows[", i, "].");
            if (need_reference(p + "material", w.material, material_names(), "material", "materials") ||
                need_non_negative(p + "from_ka", w.from_ka) || need_positive(p + "duration_ka", w.duration_ka) ||
                need_non_negative(p + "every_ka", w.every_ka))
                return true;
            if (w.every_ka > 0 && w.every_ka < w.duration_ka)
                return fail_at(p + "every_ka", "must be 0 (once) or >= duration_ka (", w.duration_ka, "; got ", w.every_ka, ")");
            if (w.from_ka >= s_.time.duration_ka)
                return fail_at(p + "from_ka", "is at or after the end of the run (time.duration_ka = ", s_.time.duration_ka,
                               "): the window would hold no package");
        }
        if (u.placement != "shoreline" && u.placement != "wave_base") {
            const std::string near = closest_match(u.placement, {"shoreline", "wave_base"});
            return fail_at("supply.placement", "unknown placement '", u.placement, "'",
                           near.empty() ? std::string() : "; did you mean '" + near + "'?",
                           " (placements: shoreline, wave_base)");
        }
        if (u.direction != 1 && u.direction != -1)
            return fail_at("supply.direction", "must be +1 (progrades towards +x) or -1 (towards -x) (got ",
                           u.direction, ")");
        if (need_non_negative("supply.wave_base_m", u.wave_base)) return true;
        if (u.placement == "wave_base") {
            if (need_point("supply.x_range_m", u.x_range)) return true;
            if (!(u.x_range[1] > u.x_range[0]))
                return fail_at("supply.x_range_m", "must be [x_min, x_max] with x_min < x_max (got ",
                               point_text(u.x_range), ")");
            if (u.x_range[0] < s_.domain_min[0] || u.x_range[1] > s_.domain_max[0])
                return fail_at("supply.x_range_m", "range ", point_text(u.x_range),
                               " m leaves the domain box in x (", s_.domain_min[0], " .. ", s_.domain_max[0], ")");
        }
        return false;
    }
};

std::size_t edit_distance(const std::string &a, const std::string &b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

}  // namespace

SceneError::SceneError(sedem_status s, std::string file_, int line_, int column_, std::string key_path_,
                       std::string detail_)
    : Error(s, escape_controls(location_text(file_, line_, column_, key_path_, detail_))),
      file(std::move(file_)),
      line(line_),
      column(column_),
      key_path(escape_controls(key_path_)),
      detail(escape_controls(detail_)) {}

std::optional<SceneIssue> check_scene(const SceneSpec &spec) { return Checker(spec).run(); }

void validate_scene(const SceneSpec &spec) {
    if (auto issue = check_scene(spec))
        throw SceneError(issue->status, spec.source_name, 0, 0, issue->key_path, issue->message);
}

const std::vector<std::string> &effect_names() {
    static const std::vector<std::string> names{"rotation", "normal_dashpot", "viscous_damping", "body_motion",
                                                "energy_tracking", "rolling_resistance", "bonds"};
    static_assert(effect::rotation == 1u << 0 && effect::normal_dashpot == 1u << 1 &&
                      effect::viscous_damping == 1u << 2 && effect::body_motion == 1u << 3 &&
                      effect::energy_tracking == 1u << 4 && effect::rolling_resistance == 1u << 5 &&
                      effect::bonds == 1u << 6 && effect::count == 7,
                  "effect_names() must list the effects in bit order");
    return names;
}

const std::vector<std::string> &scene_effect_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n = effect_names();
        n.push_back("strain_tracking");
        n.push_back("cumulative_strain");
        return n;
    }();
    return names;
}

bool has_strain_tracking(const SceneSpec &spec) {
    return std::find(spec.effects.begin(), spec.effects.end(), "strain_tracking") != spec.effects.end();
}

bool has_cumulative_strain(const SceneSpec &spec) {
    return std::find(spec.effects.begin(), spec.effects.end(), "cumulative_strain") != spec.effects.end();
}

std::uint32_t effect_mask(const SceneSpec &spec) {
    std::uint32_t mask = 0;
    const auto &names = effect_names();
    for (std::size_t i = 0; i < spec.effects.size(); ++i) {
        if (spec.effects[i] == "strain_tracking" || spec.effects[i] == "cumulative_strain")
            continue;  // run-level effects, not the stepper's
        auto it = std::find(names.begin(), names.end(), spec.effects[i]);
        if (it == names.end())
            throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, spec.source_name, 0, 0, cat("effects[", i, "]"),
                             "unknown effect '" + spec.effects[i] + "'");
        mask |= 1u << (it - names.begin());
    }
    return mask;
}

std::string closest_match(const std::string &word, const std::vector<std::string> &candidates) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (auto &c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_d) best_d = d, best = c;
    }
    if (best.empty()) return "";
    // A typo: a few edits relative to the length, or one name contains the other ("dip" -> "dip_deg").
    const std::size_t shorter = std::min(word.size(), best.size());
    const std::size_t limit = shorter <= 3 ? 1 : std::max<std::size_t>(2, shorter / 3);
    if (best_d <= limit) return best;
    for (auto &c : candidates)
        if (word.size() >= 3 && (c.find(word) != std::string::npos || word.find(c) != std::string::npos)) return c;
    return "";
}

}  // namespace sedem::scene
