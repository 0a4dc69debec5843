#include "scene/scene_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/accuracy.hpp"

namespace sedem::scene {

namespace {

using YAML::Node;
using YAML::NodeType;

template <class... A> std::string cat(const A &...parts) {
    std::ostringstream os;
    os.precision(10);
    (os << ... << parts);
    return os.str();
}

std::string join(const std::vector<std::string> &v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
}

std::string child(const std::string &path, const std::string &key) { return path.empty() ? key : path + "." + key; }
std::string item(const std::string &path, std::size_t i) { return cat(path, "[", i, "]"); }

bool quoted(const Node &n) { return n.Tag() == "!"; }

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// A YAML 1.2 number in plain text: decimal integer or float, optional sign, or .inf/.nan.
std::optional<double> to_number(const std::string &text) {
    std::string s = text;
    const std::string l = lower(s);
    if (l == ".inf" || l == "+.inf") return std::numeric_limits<double>::infinity();
    if (l == "-.inf") return -std::numeric_limits<double>::infinity();
    if (l == ".nan") return std::numeric_limits<double>::quiet_NaN();
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.')) return std::nullopt;
    double v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

template <class I> std::optional<I> to_integer(const std::string &text) {
    std::string s = text;
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    I v{};
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<bool> to_bool(const std::string &s) {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    return std::nullopt;
}

// What a node is, for "expected X, got Y".
std::string describe(const Node &n) {
    switch (n.Type()) {
    case NodeType::Undefined:
    case NodeType::Null: return "nothing (null)";
    case NodeType::Sequence: return cat("a sequence of ", n.size(), n.size() == 1 ? " item" : " items");
    case NodeType::Map: return "a mapping";
    case NodeType::Scalar: {
        const std::string &s = n.Scalar();
        if (quoted(n)) return "the string \"" + s + "\"";
        if (to_number(s)) return "the number " + s;
        if (to_bool(s)) return "the boolean " + s;
        return "the string '" + s + "'";
    }
    }
    return "an unknown node";
}

// A value in the tree with where it was written: for a null value (`key:` with nothing after
// it) yaml-cpp marks the next line, so the key's mark is used instead.
struct Value {
    Node node;
    YAML::Mark mark;      // where the value is (its key's place if it is null)
    std::string path;
    YAML::Mark key_mark;  // where its key is (a sequence item: the item itself); missing keys of a
                          // mapping are reported here
};

// One mapping, its keys checked against the allowed set on opening.
struct Map {
    Value self;
    std::vector<std::pair<std::string, Value>> entries;
    std::optional<Value> get(const std::string &key) const {
        for (auto &e : entries)
            if (e.first == key) return e.second;
        return std::nullopt;
    }
    bool has(const std::string &key) const { return get(key).has_value(); }
};

class Parser {
  public:
    explicit Parser(std::string name) : name_(std::move(name)) {}

    SceneSpec parse(const std::string &text) {
        std::vector<Node> docs;
        try {
            docs = YAML::LoadAll(text);
        } catch (const YAML::Exception &e) {
            throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, name_, e.mark.is_null() ? 0 : e.mark.line + 1,
                             e.mark.is_null() ? 0 : e.mark.column + 1, "", "YAML syntax error: " + e.msg);
        }
        if (docs.size() > 1)
            error(docs[1].Mark(), "", "a scene file holds one YAML document; found ", docs.size(), " (separated by ---)");
        if (docs.empty() || docs[0].IsNull())
            throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, name_, 1, 1, "",
                             "the scene is empty: expected a mapping with at least 'materials' and 'bodies'");
        // Problems of the file as a whole (a missing top-level key) are reported at 1:1.
        const Value root{docs[0], docs[0].Mark(), "", YAML::Mark()};
        marks_[""] = YAML::Mark();

        SceneSpec s;
        const Map top = open(root, {"description", "accuracy", "domain", "gravity", "viscous_damping", "neighbour_skin_m", "effects", "threads",
                                    "seed", "materials", "bodies", "fault", "tilt", "sea_level", "supply", "time",
                                    "analysis", "lithification"});
        if (auto v = top.get("description")) s.description = text_of(*v);
        std::optional<Value> accuracy = top.get("accuracy");
        if (accuracy) {
            s.accuracy = text_of(*accuracy);
            if (std::find(std::begin(accuracy_names), std::end(accuracy_names), s.accuracy) == std::end(accuracy_names))
                error(*accuracy, "unknown accuracy preset '", s.accuracy, "' (presets: draft, standard, reference)");
        }
        if (auto v = top.get("domain")) {
            const Map m = open(*v, {"min", "max"});
            s.domain_min = point(required(m, "min"));
            s.domain_max = point(required(m, "max"));
        }
        if (auto v = top.get("gravity")) s.gravity = point(*v);
        if (auto v = top.get("viscous_damping")) s.viscous_damping = number(*v);
        if (auto v = top.get("neighbour_skin_m")) s.neighbour_skin_m = number(*v);
        if (auto v = top.get("effects")) {
            s.effects.clear();
            for (auto &e : sequence(*v, "a sequence of effect names")) s.effects.push_back(text_of(e));
        }
        if (auto v = top.get("threads")) s.threads = integer<int>(*v, "an integer");
        if (auto v = top.get("seed")) s.seed = integer<std::uint64_t>(*v, "a non-negative integer");
        materials(required(top, "materials"), s);
        bodies(required(top, "bodies"), s);
        if (auto v = top.get("fault")) fault(*v, s.fault);
        if (auto v = top.get("tilt")) tilt(*v, s.tilt);
        if (auto v = top.get("sea_level")) {
            const Map m = open(*v, {"initial_m", "rate_m_per_ka"});
            if (auto x = m.get("initial_m")) s.sea_level.initial = number(*x);
            if (auto x = m.get("rate_m_per_ka")) s.sea_level.rate = number(*x);
        }
        if (auto v = top.get("supply")) supply(*v, s.supply);
        if (auto v = top.get("time")) time(*v, s.time);
        // A preset sets the numerical knobs the scene leaves out (docs/accuracy-cost.md).
        if (accuracy && !time_step_given_) {
            const auto k = std::find(std::begin(accuracy_names), std::end(accuracy_names), s.accuracy) - std::begin(accuracy_names);
            s.time.time_step_safety = accuracy_time_step_safety(static_cast<Accuracy>(k));
        }
        if (auto v = top.get("analysis")) analysis(*v, s.analysis);
        if (auto v = top.get("lithification")) {
            const Map m = open(*v, {"age_ka", "burial_depth_m", "bond"});
            s.lithification.enabled = true;
            if (auto x = m.get("age_ka")) s.lithification.age_ka = number(*x);
            if (auto x = m.get("burial_depth_m")) s.lithification.burial_depth_m = number(*x);
            s.lithification.bond = bond(required(m, "bond"));
        }

        // Defaults that depend on other keys.
        if (s.supply.material.empty() && s.materials.size() == 1) s.supply.material = s.materials[0].name;

        if (auto issue = check_scene(s)) error(mark_for(issue->key_path), issue->key_path, issue->message, issue->status);
        s.source_name = name_;
        return s;
    }

  private:
    std::string name_;
    std::map<std::string, YAML::Mark> marks_;  // key path -> where its value was written
    bool time_step_given_ = false;             // time.time_step_safety written in the file

    template <class... A>
    [[noreturn]] void error_status(sedem_status st, const YAML::Mark &m, const std::string &path, const A &...parts) {
        const bool known = !m.is_null();
        throw SceneError(st, name_, known ? m.line + 1 : 0, known ? m.column + 1 : 0, path, cat(parts...));
    }
    template <class... A> [[noreturn]] void error(const YAML::Mark &m, const std::string &path, const A &...parts) {
        error_status(SEDEM_ERR_INVALID_ARGUMENT, m, path, parts...);
    }
    [[noreturn]] void error(const YAML::Mark &m, const std::string &path, const std::string &msg, sedem_status st) {
        error_status(st, m, path, msg);
    }
    template <class... A> [[noreturn]] void error(const Value &v, const A &...parts) { error(v.mark, v.path, parts...); }
    [[noreturn]] void wrong_type(const Value &v, const std::string &expected) {
        error(v, "expected ", expected, ", got ", describe(v.node));
    }

    // The mark of a key path, or of its nearest written ancestor (a value left at its default
    // is reported where its enclosing mapping is).
    YAML::Mark mark_for(std::string path) const {
        for (;;) {
            auto it = marks_.find(path);
            if (it != marks_.end()) return it->second;
            if (path.empty()) return YAML::Mark::null_mark();
            const std::size_t cut = path.back() == ']' ? path.rfind('[') : path.find_last_of(".[");
            path = cut == std::string::npos ? "" : path.substr(0, cut);
        }
    }
    void note(const Value &v) {
        if (!v.path.empty()) marks_[v.path] = v.mark;
    }
    void alias(const std::string &path, const Value &v) { marks_[path] = v.mark; }

    Map open(const Value &v, const std::vector<std::string> &allowed) {
        if (!v.node.IsMap()) wrong_type(v, "a mapping");
        note(v);
        Map m{v, {}};
        for (auto it = v.node.begin(); it != v.node.end(); ++it) {
            const Node key = it->first;
            const YAML::Mark km = key.Mark();
            if (!key.IsScalar()) error(km, v.path, "keys must be plain names, got ", describe(key));
            const std::string k = key.Scalar();
            const std::string path = child(v.path, k);
            if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
                const std::string near = closest_match(k, allowed);
                error(km, path, "unknown key", near.empty() ? std::string() : "; did you mean '" + near + "'?",
                      " (keys", v.path.empty() ? std::string() : " of " + v.path, ": ", join(allowed), ")");
            }
            if (m.has(k)) error(km, path, "key given twice (first at line ", m.get(k)->mark.line + 1, ")");
            const Node val = it->second;
            Value value{val, val.IsNull() ? km : val.Mark(), path, km};
            marks_[path] = value.mark;
            m.entries.push_back({k, value});
        }
        return m;
    }

    Value required(const Map &m, const std::string &key) {
        if (auto v = m.get(key)) return *v;
        error(m.self.key_mark, child(m.self.path, key), "missing required key",
              m.self.path.empty() ? std::string() : " (in " + m.self.path + ")");
    }

    std::vector<Value> sequence(const Value &v, const std::string &expected) {
        if (!v.node.IsSequence()) wrong_type(v, expected);
        note(v);
        std::vector<Value> out;
        for (std::size_t i = 0; i < v.node.size(); ++i) {
            const Node n = v.node[i];
            const YAML::Mark at = n.IsNull() ? v.mark : n.Mark();
            out.push_back({n, at, item(v.path, i), at});
            note(out.back());
        }
        return out;
    }

    const std::string &plain_scalar(const Value &v, const std::string &expected) {
        if (!v.node.IsScalar() || quoted(v.node)) wrong_type(v, expected);
        note(v);
        return v.node.Scalar();
    }

    double number(const Value &v) {
        const auto x = to_number(plain_scalar(v, "a number"));
        if (!x) wrong_type(v, "a number");
        if (!std::isfinite(*x)) error(v, "must be a finite number (got ", v.node.Scalar(), ")");
        return *x;
    }

    template <class I> I integer(const Value &v, const std::string &expected) {
        const auto x = to_integer<I>(plain_scalar(v, expected));
        if (!x) wrong_type(v, expected);
        return *x;
    }

    bool boolean(const Value &v) {
        const auto x = to_bool(plain_scalar(v, "true or false"));
        if (!x) wrong_type(v, "true or false");
        return *x;
    }

    std::string text_of(const Value &v) {
        if (!v.node.IsScalar()) wrong_type(v, "a string");
        note(v);
        return v.node.Scalar();
    }

    std::array<double, 2> point(const Value &v) {
        const std::string expected = "a point [x, z] (two numbers, m)";
        if (!v.node.IsSequence() || v.node.size() != 2) wrong_type(v, expected);
        const auto items = sequence(v, expected);
        return {number(items[0]), number(items[1])};
    }

    void materials(const Value &v, SceneSpec &s) {
        for (auto &e : sequence(v, "a sequence of materials")) {
            const Map m = open(e, {"name", "density", "normal_stiffness", "shear_stiffness", "friction",
                                   "normal_damping_ratio", "rolling_friction", "rolling_damping_ratio", "bond"});
            MaterialSpec mat;
            mat.name = text_of(required(m, "name"));
            if (auto x = m.get("density")) mat.density = number(*x);
            if (auto x = m.get("normal_stiffness")) mat.normal_stiffness = number(*x);
            if (auto x = m.get("shear_stiffness")) mat.shear_stiffness = number(*x);
            if (auto x = m.get("friction")) mat.friction = number(*x);
            if (auto x = m.get("normal_damping_ratio")) mat.normal_damping_ratio = number(*x);
            if (auto x = m.get("rolling_friction")) mat.rolling_friction = number(*x);
            if (auto x = m.get("rolling_damping_ratio")) mat.rolling_damping_ratio = number(*x);
            if (auto x = m.get("bond")) {
                mat.cohesive = true;
                mat.bond = bond(*x);
            }
            s.materials.push_back(mat);
        }
    }

    BondSpec bond(const Value &v) {
        const Map m = open(v, {"tensile_strength", "shear_strength", "normal_stiffness", "shear_stiffness", "max_gap_m"});
        BondSpec b;
        b.tensile_strength = number(required(m, "tensile_strength"));
        b.shear_strength = number(required(m, "shear_strength"));
        if (auto x = m.get("normal_stiffness")) b.normal_stiffness = number(*x);
        if (auto x = m.get("shear_stiffness")) b.shear_stiffness = number(*x);
        if (auto x = m.get("max_gap_m")) b.max_gap_m = number(*x);
        return b;
    }

    void bodies(const Value &v, SceneSpec &s) {
        for (auto &e : sequence(v, "a sequence of bodies")) {
            const Map m = open(e, {"name", "friction", "rolling_friction", "polylines", "element_radius_m"});
            BodySpec b;
            b.name = text_of(required(m, "name"));
            if (auto x = m.get("friction")) b.friction = number(*x);
            if (auto x = m.get("rolling_friction")) b.rolling_friction = number(*x);
            if (auto x = m.get("element_radius_m")) b.element_radius_m = number(*x);
            const std::string lines_expected = "a sequence of polylines (each a sequence of [x, z] points)";
            for (auto &line : sequence(required(m, "polylines"), lines_expected)) {
                Value points = line;
                bool closed = false;
                if (line.node.IsMap()) {
                    const Map lm = open(line, {"points", "closed"});
                    points = required(lm, "points");
                    if (auto c = lm.get("closed")) closed = boolean(*c);
                }
                std::vector<std::array<double, 2>> pts;
                const auto items = sequence(points, "a sequence of [x, z] points, or {points: ..., closed: ...}");
                for (std::size_t k = 0; k < items.size(); ++k) {
                    pts.push_back(point(items[k]));
                    alias(item(line.path, k), items[k]);  // the checker's path omits ".points"
                }
                b.polylines.push_back(std::move(pts));
                b.closed.push_back(closed);
            }
            s.bodies.push_back(std::move(b));
        }
    }

    void fault(const Value &v, FaultSpec &f) {
        const Map m = open(v, {"hanging_wall", "trace", "dip_deg", "dip_direction", "slip_rate"});
        f.enabled = true;
        f.hanging_wall = text_of(required(m, "hanging_wall"));
        f.trace = point(required(m, "trace"));
        if (auto x = m.get("dip_deg")) f.dip_deg = number(*x);
        if (auto x = m.get("dip_direction")) f.dip_direction = integer<int>(*x, "+1 or -1");
        const Value rates = required(m, "slip_rate");
        if (rates.node.IsScalar()) {  // shorthand: one constant rate from 0 ka
            f.slip_rate = {RatePiece{0.0, number(rates)}};
            alias(item(rates.path, 0) + ".rate_m_per_ka", rates);
            return;
        }
        for (auto &e : sequence(rates, "a sequence of {from_ka, rate_m_per_ka} pieces (or one number, m/ka)")) {
            const Map p = open(e, {"from_ka", "rate_m_per_ka"});
            f.slip_rate.push_back(RatePiece{number(required(p, "from_ka")), number(required(p, "rate_m_per_ka"))});
        }
    }

    void tilt(const Value &v, TiltSpec &t) {
        const Map m = open(v, {"body", "hinge", "rate_deg_per_ka", "total_deg", "over_ka"});
        t.enabled = true;
        t.body = text_of(required(m, "body"));
        t.hinge = point(required(m, "hinge"));
        const auto rate = m.get("rate_deg_per_ka"), total = m.get("total_deg"), over = m.get("over_ka");
        if (rate && (total || over))
            error(total ? *total : *over, "give either rate_deg_per_ka, or total_deg with over_ka, not both");
        if (rate) {
            t.rate_deg_per_ka = number(*rate);
        } else if (total || over) {
            const double deg = number(required(m, "total_deg"));
            const Value ov = required(m, "over_ka");
            const double ka = number(ov);
            if (!(ka > 0)) error(ov, "must be > 0 (got ", ka, ")");
            t.rate_deg_per_ka = deg / ka;
            alias(child(v.path, "rate_deg_per_ka"), *total);
        } else {
            error(m.self.key_mark, child(v.path, "rate_deg_per_ka"),
                  "missing required key (give rate_deg_per_ka, or total_deg with over_ka)");
        }
    }

    void supply(const Value &v, SupplySpec &u) {
        const Map m = open(v, {"area_m2_per_ka", "package_interval_ka", "radius", "material", "material_windows",
                               "placement", "direction", "wave_base_m", "x_range_m"});
        if (auto x = m.get("area_m2_per_ka")) u.area_per_ka = number(*x);
        if (auto x = m.get("package_interval_ka")) u.package_interval_ka = number(*x);
        if (auto x = m.get("radius")) radius(*x, u.radius);
        if (auto x = m.get("material")) u.material = text_of(*x);
        if (auto x = m.get("material_windows"))
            for (auto &e : sequence(*x, "a sequence of {material, from_ka, duration_ka, every_ka} windows")) {
                const Map w = open(e, {"material", "from_ka", "duration_ka", "every_ka"});
                MaterialWindow mw;
                mw.material = text_of(required(w, "material"));
                mw.from_ka = number(required(w, "from_ka"));
                mw.duration_ka = number(required(w, "duration_ka"));
                if (auto y = w.get("every_ka")) mw.every_ka = number(*y);
                u.material_windows.push_back(mw);
            }
        if (auto x = m.get("placement")) u.placement = text_of(*x);
        if (auto x = m.get("direction")) u.direction = integer<int>(*x, "+1 or -1");
        if (auto x = m.get("wave_base_m")) u.wave_base = number(*x);
        if (auto x = m.get("x_range_m")) u.x_range = point(*x);
        if (u.placement == "wave_base" && !m.has("x_range_m"))
            error(m.self.key_mark, child(v.path, "x_range_m"), "missing required key (needed with placement: wave_base)");
    }

    void radius(const Value &v, RadiusSpec &r) {
        const Map m = open(v, {"distribution", "min_m", "max_m", "mean_m", "radii_m", "weights"});
        if (auto y = m.get("distribution")) r.distribution = text_of(*y);
        // Keys that belong to another distribution are refused rather than ignored.
        auto only_with = [&](const char *key, const char *distribution) {
            if (auto y = m.get(key); y && r.distribution != distribution)
                error(y->key_mark, y->path, "only used with distribution: ", distribution, " (distribution is ",
                      r.distribution, ")");
        };
        only_with("mean_m", "truncated_exponential");
        only_with("radii_m", "discrete");
        only_with("weights", "discrete");
        if (auto y = m.get("min_m")) r.min = number(*y);
        if (auto y = m.get("max_m")) r.max = number(*y);
        if (auto y = m.get("mean_m")) r.mean = number(*y);
        if (r.distribution == "discrete") {
            const std::string expected = "a sequence of numbers";
            for (auto &e : sequence(required(m, "radii_m"), expected)) r.radii.push_back(number(e));
            for (auto &e : sequence(required(m, "weights"), expected)) r.weights.push_back(number(e));
            // min_m and max_m default to the extreme radii (consumers size neighbour cells by them).
            if (!r.radii.empty()) {
                if (!m.has("min_m")) r.min = *std::min_element(r.radii.begin(), r.radii.end());
                if (!m.has("max_m")) r.max = *std::max_element(r.radii.begin(), r.radii.end());
            }
        }
    }

    void analysis(const Value &v, AnalysisSpec &a) {
        const Map m = open(v, {"strain_window_ka", "strain_neighbour_radius_m", "strain_min_neighbours",
                               "profile_spacing_m", "front_window_m", "brink_slope_deg", "toe_slope_deg",
                               "foreset_fractions"});
        if (auto x = m.get("strain_window_ka")) a.strain_window_ka = number(*x);
        if (auto x = m.get("strain_neighbour_radius_m")) a.strain_neighbour_radius_m = number(*x);
        if (auto x = m.get("strain_min_neighbours")) a.strain_min_neighbours = integer<int>(*x, "an integer");
        if (auto x = m.get("profile_spacing_m")) a.profile_spacing_m = number(*x);
        if (auto x = m.get("front_window_m")) a.front_window_m = number(*x);
        if (auto x = m.get("brink_slope_deg")) a.brink_slope_deg = number(*x);
        if (auto x = m.get("toe_slope_deg")) a.toe_slope_deg = number(*x);
        if (auto x = m.get("foreset_fractions")) {
            const std::string expected = "two fractions [low, high] of the front height";
            if (!x->node.IsSequence() || x->node.size() != 2) wrong_type(*x, expected);
            const auto items = sequence(*x, expected);
            a.foreset_fractions = {number(items[0]), number(items[1])};
        }
    }

    void time(const Value &v, TimeSpec &t) {
        const Map m = open(v, {"duration_ka", "model_seconds_per_ka", "settle_model_seconds", "time_step_safety",
                               "output_ka", "packet_ka"});
        if (auto x = m.get("duration_ka")) t.duration_ka = number(*x);
        if (auto x = m.get("model_seconds_per_ka")) t.model_seconds_per_ka = number(*x);
        if (auto x = m.get("settle_model_seconds")) t.settle_model_seconds = number(*x);
        if (auto x = m.get("time_step_safety")) {
            t.time_step_safety = number(*x);
            time_step_given_ = true;
        }
        if (auto x = m.get("output_ka"))
            for (auto &e : sequence(*x, "a sequence of output times (ka)")) t.output_ka.push_back(number(e));
        if (auto x = m.get("packet_ka")) t.packet_ka = number(*x);
    }
};

// ---------------------------------------------------------------------------------------------
// Writing.

std::string num(double v) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
    if (ec != std::errc()) return cat(v);
    std::string s(buf, end);
    if (s == "inf") return ".inf";
    if (s == "-inf") return "-.inf";
    if (s == "nan" || s == "-nan") return ".nan";
    return s;
}

void emit_point(YAML::Emitter &e, const std::array<double, 2> &p) {
    e << YAML::Flow << YAML::BeginSeq << num(p[0]) << num(p[1]) << YAML::EndSeq;
}

// Names are written plain unless they would read back as something other than a string.
void emit_name(YAML::Emitter &e, const std::string &s) {
    if (s.empty() || to_number(s) || to_bool(s) || lower(s) == "null" || s == "~")
        e << YAML::DoubleQuoted << s;
    else
        e << s;
}

void emit_bond(YAML::Emitter &e, const BondSpec &b) {
    e << YAML::BeginMap << YAML::Key << "tensile_strength" << YAML::Value << num(b.tensile_strength) << YAML::Key
      << "shear_strength" << YAML::Value << num(b.shear_strength) << YAML::Key << "normal_stiffness" << YAML::Value
      << num(b.normal_stiffness) << YAML::Key << "shear_stiffness" << YAML::Value << num(b.shear_stiffness)
      << YAML::Key << "max_gap_m" << YAML::Value << num(b.max_gap_m) << YAML::EndMap;
}

}  // namespace

SceneSpec parse_scene_text(const std::string &text, const std::string &name) {
    SceneSpec s = Parser(name).parse(text);
    s.source_path.clear();
    s.source_text = text;
    return s;
}

SceneSpec parse_scene_file(const std::string &path) {
    // A scene is a small text file: a device (/dev/zero) or a huge file would be read until memory
    // runs out.
    {
        std::error_code ec;
        const auto st = std::filesystem::status(path, ec);
        if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
            throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, path, 0, 0, "", "not a regular file (a scene is a YAML text file)");
        const auto size = std::filesystem::is_regular_file(st) ? std::filesystem::file_size(path, ec) : 0;
        constexpr std::uintmax_t max_size = 64u << 20;
        if (!ec && size > max_size)
            throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, path, 0, 0, "",
                             "the file is " + std::to_string(size) + " bytes; a scene file is at most 64 MiB");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, path, 0, 0, "",
                         std::string("cannot open the scene file: ") + std::strerror(err));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SceneError(SEDEM_ERR_INVALID_ARGUMENT, path, 0, 0, "", "cannot read the scene file");
    SceneSpec s = Parser(path).parse(text.str());
    s.source_path = path;
    s.source_text = text.str();
    return s;
}

std::string scene_to_yaml(const SceneSpec &s) {
    using YAML::BeginMap;
    using YAML::BeginSeq;
    using YAML::EndMap;
    using YAML::EndSeq;
    using YAML::Key;
    using YAML::Value;
    YAML::Emitter e;
    e << BeginMap;
    if (!s.description.empty()) e << Key << "description" << Value << s.description;
    e << Key << "domain" << Value << BeginMap;
    e << Key << "min" << Value;
    emit_point(e, s.domain_min);
    e << Key << "max" << Value;
    emit_point(e, s.domain_max);
    e << EndMap;
    e << Key << "gravity" << Value;
    emit_point(e, s.gravity);
    if (!s.accuracy.empty()) e << Key << "accuracy" << Value << s.accuracy;
    e << Key << "viscous_damping" << Value << num(s.viscous_damping);
    e << Key << "neighbour_skin_m" << Value << num(s.neighbour_skin_m);
    e << Key << "effects" << Value << YAML::Flow << BeginSeq;
    for (auto &x : s.effects) emit_name(e, x);
    e << EndSeq;
    e << Key << "threads" << Value << s.threads;
    e << Key << "seed" << Value << s.seed;

    e << Key << "materials" << Value << BeginSeq;
    for (auto &m : s.materials) {
        e << BeginMap << Key << "name" << Value;
        emit_name(e, m.name);
        e << Key << "density" << Value << num(m.density);
        e << Key << "normal_stiffness" << Value << num(m.normal_stiffness);
        e << Key << "shear_stiffness" << Value << num(m.shear_stiffness);
        e << Key << "friction" << Value << num(m.friction);
        e << Key << "normal_damping_ratio" << Value << num(m.normal_damping_ratio);
        // Written when they differ from the defaults, so a scene without rolling resistance
        // reads back as its text did.
        if (m.rolling_friction != MaterialSpec{}.rolling_friction)
            e << Key << "rolling_friction" << Value << num(m.rolling_friction);
        if (m.rolling_damping_ratio != MaterialSpec{}.rolling_damping_ratio)
            e << Key << "rolling_damping_ratio" << Value << num(m.rolling_damping_ratio);
        if (m.cohesive) {
            e << Key << "bond" << Value;
            emit_bond(e, m.bond);
        }
        e << EndMap;
    }
    e << EndSeq;

    e << Key << "bodies" << Value << BeginSeq;
    for (auto &b : s.bodies) {
        e << BeginMap << Key << "name" << Value;
        emit_name(e, b.name);
        e << Key << "friction" << Value << num(b.friction);
        if (b.rolling_friction > 0) e << Key << "rolling_friction" << Value << num(b.rolling_friction);
        if (b.element_radius_m > 0) e << Key << "element_radius_m" << Value << num(b.element_radius_m);
        e << Key << "polylines" << Value << BeginSeq;
        for (std::size_t j = 0; j < b.polylines.size(); ++j) {
            const bool closed = j < b.closed.size() && b.closed[j];
            if (closed) e << BeginMap << Key << "points" << Value;
            e << YAML::Flow << BeginSeq;
            for (auto &p : b.polylines[j]) emit_point(e, p);
            e << EndSeq;
            if (closed) e << Key << "closed" << Value << true << EndMap;
        }
        e << EndSeq << EndMap;
    }
    e << EndSeq;

    if (s.fault.enabled) {
        const auto &f = s.fault;
        e << Key << "fault" << Value << BeginMap;
        e << Key << "hanging_wall" << Value;
        emit_name(e, f.hanging_wall);
        e << Key << "trace" << Value;
        emit_point(e, f.trace);
        e << Key << "dip_deg" << Value << num(f.dip_deg);
        e << Key << "dip_direction" << Value << f.dip_direction;
        e << Key << "slip_rate" << Value << BeginSeq;
        for (auto &r : f.slip_rate)
            e << YAML::Flow << BeginMap << Key << "from_ka" << Value << num(r.from_ka) << Key << "rate_m_per_ka"
              << Value << num(r.rate) << EndMap;
        e << EndSeq << EndMap;
    }
    if (s.tilt.enabled) {
        e << Key << "tilt" << Value << BeginMap << Key << "body" << Value;
        emit_name(e, s.tilt.body);
        e << Key << "hinge" << Value;
        emit_point(e, s.tilt.hinge);
        e << Key << "rate_deg_per_ka" << Value << num(s.tilt.rate_deg_per_ka) << EndMap;
    }
    e << Key << "sea_level" << Value << BeginMap << Key << "initial_m" << Value << num(s.sea_level.initial) << Key
      << "rate_m_per_ka" << Value << num(s.sea_level.rate) << EndMap;

    const auto &u = s.supply;
    e << Key << "supply" << Value << BeginMap;
    e << Key << "area_m2_per_ka" << Value << num(u.area_per_ka);
    e << Key << "package_interval_ka" << Value << num(u.package_interval_ka);
    e << Key << "radius" << Value << BeginMap << Key << "distribution" << Value;
    emit_name(e, u.radius.distribution);
    e << Key << "min_m" << Value << num(u.radius.min) << Key << "max_m" << Value << num(u.radius.max);
    if (u.radius.distribution == "truncated_exponential") e << Key << "mean_m" << Value << num(u.radius.mean);
    if (u.radius.distribution == "discrete") {
        e << Key << "radii_m" << Value << YAML::Flow << BeginSeq;
        for (double r : u.radius.radii) e << num(r);
        e << EndSeq << Key << "weights" << Value << YAML::Flow << BeginSeq;
        for (double w : u.radius.weights) e << num(w);
        e << EndSeq;
    }
    e << EndMap;
    if (!u.material.empty()) {
        e << Key << "material" << Value;
        emit_name(e, u.material);
    }
    if (!u.material_windows.empty()) {
        e << Key << "material_windows" << Value << BeginSeq;
        for (const auto &w : u.material_windows) {
            e << YAML::Flow << BeginMap << Key << "material" << Value;
            emit_name(e, w.material);
            e << Key << "from_ka" << Value << num(w.from_ka) << Key << "duration_ka" << Value << num(w.duration_ka)
              << Key << "every_ka" << Value << num(w.every_ka) << EndMap;
        }
        e << EndSeq;
    }
    e << Key << "placement" << Value;
    emit_name(e, u.placement);
    e << Key << "direction" << Value << u.direction;
    e << Key << "wave_base_m" << Value << num(u.wave_base);
    e << Key << "x_range_m" << Value;
    emit_point(e, u.x_range);
    e << EndMap;

    const auto &t = s.time;
    e << Key << "time" << Value << BeginMap;
    e << Key << "duration_ka" << Value << num(t.duration_ka);
    e << Key << "model_seconds_per_ka" << Value << num(t.model_seconds_per_ka);
    e << Key << "settle_model_seconds" << Value << num(t.settle_model_seconds);
    e << Key << "time_step_safety" << Value << num(t.time_step_safety);
    e << Key << "output_ka" << Value << YAML::Flow << BeginSeq;
    for (double x : t.output_ka) e << num(x);
    e << EndSeq;
    e << Key << "packet_ka" << Value << num(t.packet_ka);
    e << EndMap;

    const auto &a = s.analysis;
    e << Key << "analysis" << Value << BeginMap;
    e << Key << "strain_window_ka" << Value << num(a.strain_window_ka);
    e << Key << "strain_neighbour_radius_m" << Value << num(a.strain_neighbour_radius_m);
    e << Key << "strain_min_neighbours" << Value << a.strain_min_neighbours;
    e << Key << "profile_spacing_m" << Value << num(a.profile_spacing_m);
    e << Key << "front_window_m" << Value << num(a.front_window_m);
    e << Key << "brink_slope_deg" << Value << num(a.brink_slope_deg);
    e << Key << "toe_slope_deg" << Value << num(a.toe_slope_deg);
    e << Key << "foreset_fractions" << Value << YAML::Flow << BeginSeq << num(a.foreset_fractions[0])
      << num(a.foreset_fractions[1]) << EndSeq;
    e << EndMap;
    if (s.lithification.enabled) {
        const auto &l = s.lithification;
        e << Key << "lithification" << Value << BeginMap;
        e << Key << "age_ka" << Value << num(l.age_ka);
        e << Key << "burial_depth_m" << Value << num(l.burial_depth_m);
        e << Key << "bond" << Value;
        emit_bond(e, l.bond);
        e << EndMap;
    }
    e << EndMap;
    return std::string(e.c_str()) + "\n";
}

SceneSpec demo_scene() { return parse_scene_text(demo_scene_text(), "demo.yaml (built in)"); }

}  // namespace sedem::scene
