// sedem as a CSDMS BMI 2.0 model in C (include/sedem/bmi_sedem.h, docs/bmi.md).
//
// A client of the public C API only (sedem.h): what a host gets through BMI is what any C caller
// can get, and the same names, grids and time rules as the Python face (bindings/python/sedem/
// bmi.py). Every entry point catches everything: no exception crosses into the host.
#include "sedem/bmi_sedem.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double kYearsPerKa = 1000.0;
constexpr int kGridProfile = 0, kGridDiscs = 1, kGridScalar = 2;

struct Failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <typename... A> [[noreturn]] void failf(const char *fmt, A... a) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, fmt, a...);
    throw Failure(buf);
}

enum class Type { f64, i64 };

enum class Needs { nothing, strain, fault, tilt };  // what a scene must have for the variable

struct Var {
    const char *name;
    int grid;
    const char *units;
    Type type;
    bool input, output;
    Needs needs;  // listed only when the scene has it (cumulative_strain effect, fault, tilt)
};

constexpr const char *kSlip = "bedrock_fault~normal__slip_rate";
constexpr const char *kTilt = "bedrock_block~tilting__rotation_rate";

// The same table as the Python face (docs/bmi.md).
const Var kVars[] = {
    {"sea_water_surface__elevation", kGridScalar, "m", Type::f64, true, true, Needs::nothing},
    {"channel_exit_water_sediment~bedload__volume-per-width_rate", kGridScalar, "m2 yr-1", Type::f64, true, true, Needs::nothing},
    {kSlip, kGridScalar, "m yr-1", Type::f64, true, true, Needs::fault},
    {kTilt, kGridScalar, "degree yr-1", Type::f64, true, true, Needs::tilt},
    {"delta_sediment~supplied__area", kGridScalar, "m2", Type::f64, false, true, Needs::nothing},
    {"delta_sediment~placed__area", kGridScalar, "m2", Type::f64, false, true, Needs::nothing},
    {"delta_sediment~unplaced__area", kGridScalar, "m2", Type::f64, false, true, Needs::nothing},
    {"sea_bottom_surface__elevation", kGridProfile, "m", Type::f64, false, true, Needs::nothing},
    {"bedrock_surface__elevation", kGridProfile, "m", Type::f64, false, true, Needs::nothing},
    {"sea_bottom_sediment__thickness", kGridProfile, "m", Type::f64, false, true, Needs::nothing},
    {"sea_bottom_sediment__porosity", kGridProfile, "1", Type::f64, false, true, Needs::nothing},
    {"sea_bottom_sediment__mean_of_deposition_age", kGridProfile, "yr", Type::f64, false, true, Needs::nothing},
    {"sediment_particle__identification_number", kGridDiscs, "1", Type::i64, false, true, Needs::nothing},
    {"sediment_particle__radius", kGridDiscs, "m", Type::f64, false, true, Needs::nothing},
    {"sediment_particle_deposition__age", kGridDiscs, "yr", Type::f64, false, true, Needs::nothing},
    {"sediment_particle_deposition__depth", kGridDiscs, "m", Type::f64, false, true, Needs::nothing},
    {"sediment_particle_deposition__shoreline_distance", kGridDiscs, "m", Type::f64, false, true, Needs::nothing},
    {"sediment_particle__cumulative_max_shear_strain", kGridDiscs, "1", Type::f64, false, true, Needs::strain},
    {"sediment_particle__cumulative_dilatation", kGridDiscs, "1", Type::f64, false, true, Needs::strain},
    {"sediment_particle__cumulative_rotation_angle", kGridDiscs, "rad", Type::f64, false, true, Needs::strain},
};

struct Model {
    sedem_sim *sim = nullptr;
    double duration_ka = 0, interval_ka = 0, end_y = 0, dt_y = 0, now_y = 0;
    double x0 = 0, dx = 0;
    int profile_n = 0;
    bool strain = false, fault = false, tilt = false;
    std::vector<const Var *> vars;  // those this scene offers
};

// Errors of a model whose data is not (yet) a Model live here, per thread.
thread_local std::string t_unbound_error;

struct Data {  // what model->data points to once a call needed it
    Model m;
    std::string error;
};

Data *data_of(Bmi *self) { return static_cast<Data *>(self->data); }

void check(sedem_status st, const Model &m, const char *what) {
    if (st != SEDEM_OK) failf("%s: %s", what, sedem_last_error(m.sim));
}

Model &live(Bmi *self) {
    Data *d = data_of(self);
    if (!d || !d->m.sim) throw Failure("not initialized (call initialize with a scene file first)");
    return d->m;
}

const Var &var_of(const Model &m, const char *name) {
    if (!name) throw Failure("variable name is NULL");
    for (const Var *v : m.vars)
        if (std::strcmp(v->name, name) == 0) return *v;
    failf("unknown variable '%s'", name);
}

std::size_t disc_count(const Model &m) {
    size_t n = 0;
    check(sedem_get_disc_count(m.sim, &n), m, "sedem_get_disc_count");
    return n;
}

int grid_size(const Model &m, int grid) {
    switch (grid) {
        case kGridProfile: return m.profile_n;
        case kGridDiscs: {
            const std::size_t n = disc_count(m);
            if (n > static_cast<std::size_t>(INT32_MAX / 8)) failf("%zu discs: more than BMI's int sizes hold", n);
            return static_cast<int>(n);
        }
        case kGridScalar: return 1;
        default: failf("unknown grid %d (grids: 0 profile, 1 discs, 2 scalar)", grid);
    }
}

std::vector<double> profile_x(const Model &m) {
    std::vector<double> x(m.profile_n);
    for (int k = 0; k < m.profile_n; ++k) x[k] = m.x0 + m.dx * k;
    return x;
}

std::vector<double> segments_of(const Model &m, std::size_t &count) {
    size_t needed = 0;
    sedem_get_segments(m.sim, nullptr, 0, &needed);
    std::vector<double> s(needed);
    check(sedem_get_segments(m.sim, s.data(), s.size(), &needed), m, "sedem_get_segments");
    count = needed / 4;
    return s;
}

std::vector<double> surface(const Model &m) {
    const auto x = profile_x(m);
    std::vector<double> z(x.size());
    check(sedem_surface_profile(m.sim, x.size(), x.data(), z.data()), m, "sedem_surface_profile");
    return z;
}

std::vector<double> bedrock(const Model &m) {
    const auto x = profile_x(m);
    std::size_t ns = 0;
    const auto s = segments_of(m, ns);
    std::vector<double> z(x.size());
    check(sedem_surface_profile_of(0, nullptr, nullptr, ns, s.data(), x.size(), x.data(), z.data()), m,
          "sedem_surface_profile_of");
    return z;
}

// Area of the disc (xc, r) between x = a and x = b (a < b): the integral of its chord length.
double strip_area(double xc, double r, double a, double b) {
    auto F = [r](double u) {  // integral of 2 sqrt(r^2 - u^2) du from 0 to u
        u = std::max(-r, std::min(r, u));
        return u * std::sqrt(std::max(r * r - u * u, 0.0)) + r * r * std::asin(u / r);
    };
    return F(b - xc) - F(a - xc);
}

// Per profile node, over its cell [x - dx/2, x + dx/2): the disc (solid) area in the column, and
// the area-weighted sum of the discs' ages (yr) over the area of the discs that have one (a host's
// discs have no deposition time). Exact: each disc's area is split between cells by its chord, so
// the cells' areas add up to the discs' (those within the grid's span).
void column_sums(const Model &m, std::vector<double> &solid, std::vector<double> &age_area,
                 std::vector<double> &aged) {
    const std::size_t n = disc_count(m);
    std::vector<double> xy(2 * n), r(n), t(n);
    size_t needed = 0;
    check(sedem_get_field(m.sim, SEDEM_FIELD_POSITION, xy.data(), xy.size(), &needed), m, "sedem_get_field");
    check(sedem_get_field(m.sim, SEDEM_FIELD_RADIUS, r.data(), r.size(), &needed), m, "sedem_get_field");
    check(sedem_scene_get_disc_records(m.sim, SEDEM_RECORD_DEPOSITION_TIME, t.data(), t.size(), &needed), m,
          "sedem_scene_get_disc_records");
    solid.assign(m.profile_n, 0.0);
    age_area.assign(m.profile_n, 0.0);
    aged.assign(m.profile_n, 0.0);
    const double lo = m.x0 - 0.5 * m.dx;
    for (std::size_t i = 0; i < n; ++i) {
        const double xc = xy[2 * i];
        const long k0 = std::max(0L, static_cast<long>(std::floor((xc - r[i] - lo) / m.dx)));
        const long k1 = std::min(static_cast<long>(m.profile_n) - 1, static_cast<long>(std::floor((xc + r[i] - lo) / m.dx)));
        const double age = m.now_y - t[i] * kYearsPerKa;  // NaN for a host's disc
        for (long k = k0; k <= k1; ++k) {
            const double a = strip_area(xc, r[i], lo + k * m.dx, lo + (k + 1) * m.dx);
            solid[k] += a;
            if (std::isfinite(age)) {
                age_area[k] += a * age;
                aged[k] += a;
            }
        }
    }
}

std::vector<double> record(const Model &m, sedem_disc_record r) {
    const std::size_t n = disc_count(m);
    std::vector<double> v(n);
    size_t needed = 0;
    check(sedem_scene_get_disc_records(m.sim, r, v.data(), v.size(), &needed), m, "sedem_scene_get_disc_records");
    return v;
}

// The values of a float64 variable, in grid order.
std::vector<double> values_f64(const Model &m, const Var &v) {
    const std::string n = v.name;
    if (n == "sea_water_surface__elevation") {
        double s = 0;
        check(sedem_scene_get_sea_level(m.sim, &s), m, "sedem_scene_get_sea_level");
        return {s};
    }
    if (n == "channel_exit_water_sediment~bedload__volume-per-width_rate") {
        double r = 0;
        check(sedem_scene_get_supply_rate(m.sim, &r), m, "sedem_scene_get_supply_rate");
        return {r / kYearsPerKa};
    }
    if (n == kSlip) {
        double r = 0;
        check(sedem_scene_get_slip_rate(m.sim, &r), m, "sedem_scene_get_slip_rate");
        return {r / kYearsPerKa};
    }
    if (n == kTilt) {
        double r = 0;
        check(sedem_scene_get_tilt_rate(m.sim, &r), m, "sedem_scene_get_tilt_rate");
        return {r / kYearsPerKa};
    }
    if (n == "delta_sediment~supplied__area" || n == "delta_sediment~placed__area" || n == "delta_sediment~unplaced__area") {
        sedem_area_balance b;
        sedem_area_balance_init(&b);
        check(sedem_scene_get_area_balance(m.sim, &b), m, "sedem_scene_get_area_balance");
        return {n == "delta_sediment~supplied__area" ? b.supplied_m2 : n == "delta_sediment~placed__area" ? b.placed_m2 : b.unplaced_m2};
    }
    if (n == "sea_bottom_surface__elevation") return surface(m);
    if (n == "bedrock_surface__elevation") return bedrock(m);
    if (n == "sea_bottom_sediment__thickness") {
        auto top = surface(m);
        const auto base = bedrock(m);
        for (std::size_t k = 0; k < top.size(); ++k) top[k] -= base[k];
        return top;
    }
    if (n == "sea_bottom_sediment__porosity" || n == "sea_bottom_sediment__mean_of_deposition_age") {
        std::vector<double> solid, age_area, aged;
        column_sums(m, solid, age_area, aged);
        std::vector<double> out(m.profile_n, NAN);
        if (n == "sea_bottom_sediment__mean_of_deposition_age") {
            for (int k = 0; k < m.profile_n; ++k)
                if (aged[k] > 0) out[k] = age_area[k] / aged[k];
            return out;
        }
        auto top = surface(m);
        const auto base = bedrock(m);
        for (int k = 0; k < m.profile_n; ++k) {
            const double column = (top[k] - base[k]) * m.dx;  // the cell's area between basement and surface
            if (solid[k] > 0 && column > 0) out[k] = 1.0 - solid[k] / column;  // not clamped: < 0 only where discs overlap the basement
        }
        return out;
    }
    if (n == "sediment_particle__radius") {
        const std::size_t c = disc_count(m);
        std::vector<double> r(c);
        size_t needed = 0;
        check(sedem_get_field(m.sim, SEDEM_FIELD_RADIUS, r.data(), r.size(), &needed), m, "sedem_get_field");
        return r;
    }
    if (n == "sediment_particle_deposition__age") {
        auto t = record(m, SEDEM_RECORD_DEPOSITION_TIME);
        for (double &a : t) a = m.now_y - a * kYearsPerKa;
        return t;
    }
    if (n == "sediment_particle_deposition__depth") return record(m, SEDEM_RECORD_DEPOSITION_DEPTH);
    if (n == "sediment_particle_deposition__shoreline_distance") return record(m, SEDEM_RECORD_SHORELINE_DISTANCE);
    if (n == "sediment_particle__cumulative_max_shear_strain") return record(m, SEDEM_RECORD_CUMULATIVE_MAX_SHEAR);
    if (n == "sediment_particle__cumulative_dilatation") return record(m, SEDEM_RECORD_CUMULATIVE_DILATION);
    if (n == "sediment_particle__cumulative_rotation_angle") return record(m, SEDEM_RECORD_CUMULATIVE_ROTATION);
    failf("variable '%s' has no float64 values", v.name);
}

std::vector<std::int64_t> values_i64(const Model &m, const Var &) {  // the disc ids
    const std::size_t c = disc_count(m);
    std::vector<uint64_t> ids(c);
    size_t needed = 0;
    check(sedem_get_ids(m.sim, ids.data(), ids.size(), &needed), m, "sedem_get_ids");
    return std::vector<std::int64_t>(ids.begin(), ids.end());
}

void set_scalar(Model &m, const Var &v, double value) {
    const std::string n = v.name;
    if (n == "sea_water_surface__elevation") {
        check(sedem_scene_set_sea_level(m.sim, value), m, "sedem_scene_set_sea_level");
    } else if (n == "channel_exit_water_sediment~bedload__volume-per-width_rate") {
        if (!std::isfinite(value)) failf("%s: expected a finite value, got %g", v.name, value);
        check(sedem_scene_set_supply_rate(m.sim, value * kYearsPerKa), m, "sedem_scene_set_supply_rate");
    } else if (n == kSlip) {
        if (!std::isfinite(value)) failf("%s: expected a finite value, got %g", v.name, value);
        check(sedem_scene_set_slip_rate(m.sim, value * kYearsPerKa), m, "sedem_scene_set_slip_rate");
    } else if (n == kTilt) {
        if (!std::isfinite(value)) failf("%s: expected a finite value, got %g", v.name, value);
        check(sedem_scene_set_tilt_rate(m.sim, value * kYearsPerKa), m, "sedem_scene_set_tilt_rate");
    } else {
        failf("%s is an output variable; it cannot be set", v.name);
    }
}

void advance(Model &m, double t_y, double t_ka) {
    const sedem_status st = sedem_scene_run_until(m.sim, t_ka);
    if (st != SEDEM_OK) {
        double now = 0;
        if (sedem_scene_get_time(m.sim, &now) == SEDEM_OK) m.now_y = now * kYearsPerKa;  // what it reached
        failf("sedem_scene_run_until: %s", sedem_last_error(m.sim));
    }
    m.now_y = t_y;
}

void copy_string(char *dest, const char *src, std::size_t cap) {
    if (!dest) throw Failure("output string is NULL");
    std::snprintf(dest, cap, "%s", src);
}

// Runs f, turning any failure into BMI_FAILURE with its message kept for sedem_bmi_last_error.
int call(Bmi *self, const char *fn, const std::function<void()> &f) {
    if (!self) return BMI_FAILURE;
    std::string *err = data_of(self) ? &data_of(self)->error : &t_unbound_error;
    try {
        f();
        return BMI_SUCCESS;
    } catch (const std::exception &e) {
        err = data_of(self) ? &data_of(self)->error : &t_unbound_error;
        *err = std::string(fn) + ": " + e.what();
    } catch (...) {
        err = data_of(self) ? &data_of(self)->error : &t_unbound_error;
        *err = std::string(fn) + ": unknown error";
    }
    return BMI_FAILURE;
}

// Whether path starts with the HDF5 signature (a checkpoint rather than a YAML scene).
bool is_hdf5_file(const char *path) {
    static const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    unsigned char head[8] = {0};
    std::FILE *f = std::fopen(path, "rb");
    if (!f) return false;
    const std::size_t got = std::fread(head, 1, sizeof head, f);
    std::fclose(f);
    return got == sizeof head && std::memcmp(head, signature, sizeof head) == 0;
}

// ---- IRF -------------------------------------------------------------------------------------
int bmi_initialize(Bmi *self, const char *config_file) {
    return call(self, "initialize", [&] {
        if (!config_file) throw Failure("config_file is NULL (expected the path of a scene file or a checkpoint)");
        // The new model is built whole before it replaces a running one: a failed initialize
        // leaves the caller's object as it was (running, or unbound with nothing allocated).
        Model m;
        // A checkpoint (sedem_save of the component's simulator) continues a run; anything else
        // is read as a scene file.
        const bool checkpoint = is_hdf5_file(config_file);
        if (checkpoint) {
            if (sedem_load(config_file, &m.sim) != SEDEM_OK) failf("%s", sedem_last_error(nullptr));
        } else if (sedem_create_from_scene_file(config_file, &m.sim) != SEDEM_OK) {
            failf("%s", sedem_last_error(nullptr));
        }
        try {
            double spacing = 0;
            if (checkpoint && sedem_scene_get_duration(m.sim, &m.duration_ka) != SEDEM_OK)
                failf("%s: a checkpoint of a simulator, not of a scene: the BMI component runs scenes", config_file);
            check(sedem_scene_get_duration(m.sim, &m.duration_ka), m, "sedem_scene_get_duration");
            check(sedem_scene_get_package_interval(m.sim, &m.interval_ka), m, "sedem_scene_get_package_interval");
            check(sedem_scene_get_profile_spacing(m.sim, &spacing), m, "sedem_scene_get_profile_spacing");
            if (!(m.interval_ka > 0 && m.duration_ka >= m.interval_ka && spacing > 0))
                failf("%s: unexpected schedule: duration %g ka, package interval %g ka, profile spacing %g m",
                      config_file, m.duration_ka, m.interval_ka, spacing);
            double now_ka = 0.0;  // 0 for a scene file; a checkpoint's own time
            check(sedem_scene_get_time(m.sim, &now_ka), m, "sedem_scene_get_time");
            check(sedem_scene_run_until(m.sim, now_ka), m, "sedem_scene_run_until");
            std::size_t ns = 0;
            const auto s = segments_of(m, ns);
            if (ns == 0) failf("%s: the scene has no basement segments to lay the profile grid on", config_file);
            double lo = INFINITY, hi = -INFINITY;
            for (std::size_t k = 0; k < ns; ++k) {
                lo = std::min({lo, s[4 * k], s[4 * k + 2]});
                hi = std::max({hi, s[4 * k], s[4 * k + 2]});
            }
            m.x0 = lo;
            m.dx = spacing;
            const double cells = std::floor((hi - lo) / spacing * (1.0 + 1e-12));
            if (cells + 1 > INT32_MAX / 8) failf("profile grid of %g nodes is too large", cells + 1);
            m.profile_n = static_cast<int>(cells) + 1;
            double g = 0;
            size_t needed = 0;
            m.strain = sedem_scene_get_disc_records(m.sim, SEDEM_RECORD_CUMULATIVE_MAX_SHEAR, &g, 0, &needed) !=
                       SEDEM_ERR_EFFECT_OFF;
            m.end_y = m.duration_ka * kYearsPerKa;
            m.dt_y = m.interval_ka * kYearsPerKa;
            m.now_y = now_ka * kYearsPerKa;
            double rate = 0;
            m.fault = sedem_scene_get_slip_rate(m.sim, &rate) == SEDEM_OK;
            m.tilt = sedem_scene_get_tilt_rate(m.sim, &rate) == SEDEM_OK;
            for (const Var &v : kVars)
                if (v.needs == Needs::nothing || (v.needs == Needs::strain && m.strain) ||
                    (v.needs == Needs::fault && m.fault) || (v.needs == Needs::tilt && m.tilt))
                    m.vars.push_back(&v);
        } catch (...) {
            sedem_destroy(m.sim);
            throw;
        }
        if (!data_of(self)) self->data = new Data();
        Data *d = data_of(self);
        sedem_destroy(d->m.sim);  // the model it replaces (NULL: none)
        d->m = std::move(m);
        d->error.clear();
    });
}

int bmi_update(Bmi *self) {
    return call(self, "update", [&] {
        Model &m = live(self);
        if (m.now_y >= m.end_y) failf("already at the end time (%g yr)", m.end_y);
        // Package times are k x interval; a time within 1e-9 of one counts as on it.
        const double k = std::floor(m.now_y / m.dt_y + 1e-9) + 1;
        double t_ka = k * m.interval_ka, t_y = k * m.dt_y;
        if (t_y >= m.end_y) { t_ka = m.duration_ka; t_y = m.end_y; }
        advance(m, t_y, t_ka);
    });
}

int bmi_update_until(Bmi *self, double then) {
    return call(self, "update_until", [&] {
        Model &m = live(self);
        if (!std::isfinite(then)) failf("time must be finite, got %g", then);
        if (then < m.now_y) failf("%g yr is before the current time %g yr", then, m.now_y);
        if (then > m.end_y) failf("%g yr is after the end time %g yr", then, m.end_y);
        if (then == m.now_y) return;
        double now_ka = 0;
        check(sedem_scene_get_time(m.sim, &now_ka), m, "sedem_scene_get_time");
        // The library treats times within 1e-9 ka as one event, so then / 1000 lands on then.
        advance(m, then, std::min(std::max(then / kYearsPerKa, now_ka), m.duration_ka));
    });
}

int bmi_finalize(Bmi *self) {
    return call(self, "finalize", [&] {
        Data *d = data_of(self);
        if (!d) return;
        sedem_destroy(d->m.sim);
        delete d;
        self->data = nullptr;
    });
}

// ---- exchange items --------------------------------------------------------------------------
int bmi_get_component_name(Bmi *self, char *name) {
    return call(self, "get_component_name", [&] { copy_string(name, "sedem", BMI_MAX_COMPONENT_NAME); });
}

int count_vars(Bmi *self, const char *fn, bool input, int *count) {
    return call(self, fn, [&] {
        if (!count) throw Failure("count is NULL");
        const Model &m = live(self);
        int c = 0;
        for (const Var *v : m.vars) c += input ? v->input : v->output;
        *count = c;
    });
}

int list_vars(Bmi *self, const char *fn, bool input, char **names) {
    return call(self, fn, [&] {
        if (!names) throw Failure("names is NULL");
        const Model &m = live(self);
        int k = 0;
        for (const Var *v : m.vars)
            if (input ? v->input : v->output) copy_string(names[k++], v->name, BMI_MAX_VAR_NAME);
    });
}

int bmi_get_input_item_count(Bmi *self, int *count) { return count_vars(self, "get_input_item_count", true, count); }
int bmi_get_output_item_count(Bmi *self, int *count) { return count_vars(self, "get_output_item_count", false, count); }
int bmi_get_input_var_names(Bmi *self, char **names) { return list_vars(self, "get_input_var_names", true, names); }
int bmi_get_output_var_names(Bmi *self, char **names) { return list_vars(self, "get_output_var_names", false, names); }

// ---- variable information --------------------------------------------------------------------
template <typename T> void require_out(T *p, const char *what) {
    if (!p) failf("%s is NULL", what);
}

int bmi_get_var_grid(Bmi *self, const char *name, int *grid) {
    return call(self, "get_var_grid", [&] {
        require_out(grid, "grid");
        *grid = var_of(live(self), name).grid;
    });
}

int bmi_get_var_type(Bmi *self, const char *name, char *type) {
    return call(self, "get_var_type", [&] {
        const Var &v = var_of(live(self), name);
        copy_string(type, v.type == Type::f64 ? "double" : "int64_t", BMI_MAX_TYPE_NAME);
    });
}

int bmi_get_var_units(Bmi *self, const char *name, char *units) {
    return call(self, "get_var_units", [&] { copy_string(units, var_of(live(self), name).units, BMI_MAX_UNITS_NAME); });
}

int bmi_get_var_itemsize(Bmi *self, const char *name, int *size) {
    return call(self, "get_var_itemsize", [&] {
        require_out(size, "size");
        var_of(live(self), name);
        *size = 8;  // double and int64_t
    });
}

int bmi_get_var_nbytes(Bmi *self, const char *name, int *nbytes) {
    return call(self, "get_var_nbytes", [&] {
        require_out(nbytes, "nbytes");
        const Model &m = live(self);
        *nbytes = 8 * grid_size(m, var_of(m, name).grid);
    });
}

int bmi_get_var_location(Bmi *self, const char *name, char *location) {
    return call(self, "get_var_location", [&] {
        var_of(live(self), name);
        copy_string(location, "node", BMI_MAX_LOCATION_NAME);
    });
}

// ---- time ------------------------------------------------------------------------------------
int time_query(Bmi *self, const char *fn, double *out, const std::function<double(const Model &)> &f) {
    return call(self, fn, [&] {
        require_out(out, "time");
        *out = f(live(self));
    });
}

int bmi_get_current_time(Bmi *self, double *t) {
    return time_query(self, "get_current_time", t, [](const Model &m) { return m.now_y; });
}
int bmi_get_start_time(Bmi *self, double *t) {
    return time_query(self, "get_start_time", t, [](const Model &) { return 0.0; });
}
int bmi_get_end_time(Bmi *self, double *t) {
    return time_query(self, "get_end_time", t, [](const Model &m) { return m.end_y; });
}
int bmi_get_time_step(Bmi *self, double *t) {
    return time_query(self, "get_time_step", t, [](const Model &m) { return m.dt_y; });
}
int bmi_get_time_units(Bmi *self, char *units) {
    return call(self, "get_time_units", [&] { copy_string(units, "yr", BMI_MAX_UNITS_NAME); });
}

// ---- values ----------------------------------------------------------------------------------
int bmi_get_value(Bmi *self, const char *name, void *dest) {
    return call(self, "get_value", [&] {
        require_out(dest, "dest");
        const Model &m = live(self);
        const Var &v = var_of(m, name);
        if (v.type == Type::f64) {
            const auto x = values_f64(m, v);
            std::memcpy(dest, x.data(), x.size() * sizeof(double));
        } else {
            const auto x = values_i64(m, v);
            std::memcpy(dest, x.data(), x.size() * sizeof(std::int64_t));
        }
    });
}

int bmi_get_value_ptr(Bmi *self, const char *name, void **dest_ptr) {
    return call(self, "get_value_ptr", [&] {
        var_of(live(self), name);
        (void)dest_ptr;
        throw Failure("not supported: sedem keeps no buffer a reference could point into (every value is a copy "
                      "made by the library); use get_value");
    });
}

int bmi_get_value_at_indices(Bmi *self, const char *name, void *dest, int *inds, int count) {
    return call(self, "get_value_at_indices", [&] {
        const Model &m = live(self);
        const Var &v = var_of(m, name);
        if (count < 0) failf("count must be >= 0, got %d", count);
        if (count == 0) return;
        require_out(dest, "dest");
        require_out(inds, "inds");
        const int n = grid_size(m, v.grid);
        for (int k = 0; k < count; ++k)
            if (inds[k] < 0 || inds[k] >= n) failf("%s: index %d out of [0, %d)", v.name, inds[k], n);
        if (v.type == Type::f64) {
            const auto x = values_f64(m, v);
            for (int k = 0; k < count; ++k) static_cast<double *>(dest)[k] = x[inds[k]];
        } else {
            const auto x = values_i64(m, v);
            for (int k = 0; k < count; ++k) static_cast<std::int64_t *>(dest)[k] = x[inds[k]];
        }
    });
}

int bmi_set_value(Bmi *self, const char *name, void *src) {
    return call(self, "set_value", [&] {
        Model &m = live(self);
        const Var &v = var_of(m, name);
        if (!v.input) failf("%s is an output variable; it cannot be set", v.name);
        require_out(src, "src");
        set_scalar(m, v, *static_cast<const double *>(src));  // every input is a scalar
    });
}

int bmi_set_value_at_indices(Bmi *self, const char *name, int *inds, int count, void *src) {
    return call(self, "set_value_at_indices", [&] {
        Model &m = live(self);
        const Var &v = var_of(m, name);
        if (!v.input) failf("%s is an output variable; it cannot be set", v.name);
        if (count < 0) failf("count must be >= 0, got %d", count);
        if (count == 0) return;
        require_out(inds, "inds");
        require_out(src, "src");
        for (int k = 0; k < count; ++k)
            if (inds[k] != 0) failf("%s: index %d out of [0, 1) (a scalar)", v.name, inds[k]);
        set_scalar(m, v, static_cast<const double *>(src)[count - 1]);
    });
}

// ---- grids -----------------------------------------------------------------------------------
int check_grid(int grid) {
    if (grid != kGridProfile && grid != kGridDiscs && grid != kGridScalar)
        failf("unknown grid %d (grids: 0 profile, 1 discs, 2 scalar)", grid);
    return grid;
}

int bmi_get_grid_rank(Bmi *self, int grid, int *rank) {
    return call(self, "get_grid_rank", [&] {
        require_out(rank, "rank");
        live(self);
        const int g = check_grid(grid);
        *rank = g == kGridProfile ? 1 : g == kGridDiscs ? 2 : 0;
    });
}

int bmi_get_grid_size(Bmi *self, int grid, int *size) {
    return call(self, "get_grid_size", [&] {
        require_out(size, "size");
        const Model &m = live(self);
        *size = grid_size(m, check_grid(grid));
    });
}

int bmi_get_grid_type(Bmi *self, int grid, char *type) {
    return call(self, "get_grid_type", [&] {
        live(self);
        const int g = check_grid(grid);
        copy_string(type, g == kGridProfile ? "uniform_rectilinear" : g == kGridDiscs ? "unstructured" : "scalar",
                    BMI_MAX_TYPE_NAME);
    });
}

void only_profile(int g, const char *what) {
    if (g != kGridProfile) failf("%s: only grid 0 (the profile, uniform_rectilinear) has one; grid %d has not", what, g);
}

int bmi_get_grid_shape(Bmi *self, int grid, int *shape) {
    return call(self, "get_grid_shape", [&] {
        require_out(shape, "shape");
        const Model &m = live(self);
        only_profile(check_grid(grid), "shape");
        shape[0] = m.profile_n;
    });
}

int bmi_get_grid_spacing(Bmi *self, int grid, double *spacing) {
    return call(self, "get_grid_spacing", [&] {
        require_out(spacing, "spacing");
        const Model &m = live(self);
        only_profile(check_grid(grid), "spacing");
        spacing[0] = m.dx;
    });
}

int bmi_get_grid_origin(Bmi *self, int grid, double *origin) {
    return call(self, "get_grid_origin", [&] {
        require_out(origin, "origin");
        const Model &m = live(self);
        only_profile(check_grid(grid), "origin");
        origin[0] = m.x0;
    });
}

// x and y of the nodes: the profile's x (and no y: rank 1), the disc centres.
int grid_coordinate(Bmi *self, const char *fn, int grid, double *out, int axis) {
    return call(self, fn, [&] {
        require_out(out, "coordinates");
        const Model &m = live(self);
        const int g = check_grid(grid);
        if (g == kGridProfile && axis == 0) {
            const auto x = profile_x(m);
            std::copy(x.begin(), x.end(), out);
        } else if (g == kGridDiscs && axis < 2) {
            const std::size_t n = disc_count(m);
            std::vector<double> xy(2 * n);
            size_t needed = 0;
            check(sedem_get_field(m.sim, SEDEM_FIELD_POSITION, xy.data(), xy.size(), &needed), m, "sedem_get_field");
            for (std::size_t i = 0; i < n; ++i) out[i] = xy[2 * i + axis];
        } else {
            failf("grid %d has no %c coordinate (rank %d)", g, "xyz"[axis], g == kGridProfile ? 1 : g == kGridDiscs ? 2 : 0);
        }
    });
}

int bmi_get_grid_x(Bmi *self, int grid, double *x) { return grid_coordinate(self, "get_grid_x", grid, x, 0); }
int bmi_get_grid_y(Bmi *self, int grid, double *y) { return grid_coordinate(self, "get_grid_y", grid, y, 1); }
int bmi_get_grid_z(Bmi *self, int grid, double *z) { return grid_coordinate(self, "get_grid_z", grid, z, 2); }

// The discs grid is unstructured with nodes only: node count = size, no edges, no faces.
int bmi_get_grid_node_count(Bmi *self, int grid, int *count) {
    return call(self, "get_grid_node_count", [&] {
        require_out(count, "count");
        const Model &m = live(self);
        *count = grid_size(m, check_grid(grid));
    });
}

// Edges: the profile's n - 1 segments between its nodes; none between discs or on the scalar.
int bmi_get_grid_edge_count(Bmi *self, int grid, int *count) {
    return call(self, "get_grid_edge_count", [&] {
        require_out(count, "count");
        const Model &m = live(self);
        *count = check_grid(grid) == kGridProfile ? std::max(m.profile_n - 1, 0) : 0;
    });
}
// Faces: no grid has any.
int bmi_get_grid_face_count(Bmi *self, int grid, int *count) {
    return call(self, "get_grid_face_count", [&] {
        require_out(count, "count");
        live(self);
        check_grid(grid);
        *count = 0;
    });
}

int bmi_get_grid_edge_nodes(Bmi *self, int grid, int *edge_nodes) {
    return call(self, "get_grid_edge_nodes", [&] {
        const Model &m = live(self);
        const int g = check_grid(grid);
        if (g != kGridProfile) return;  // no edges
        require_out(edge_nodes, "edge_nodes");
        for (int k = 0; k + 1 < m.profile_n; ++k) {
            edge_nodes[2 * k] = k;
            edge_nodes[2 * k + 1] = k + 1;
        }
    });
}

int no_faces(Bmi *self, const char *fn, int grid) {
    return call(self, fn, [&] {
        live(self);
        check_grid(grid);  // no faces: nothing to write
    });
}

int bmi_get_grid_face_edges(Bmi *self, int grid, int *) { return no_faces(self, "get_grid_face_edges", grid); }
int bmi_get_grid_face_nodes(Bmi *self, int grid, int *) { return no_faces(self, "get_grid_face_nodes", grid); }
int bmi_get_grid_nodes_per_face(Bmi *self, int grid, int *) { return no_faces(self, "get_grid_nodes_per_face", grid); }

}  // namespace

extern "C" {

SEDEM_API Bmi *register_bmi_sedem(Bmi *model) {
    if (!model) return nullptr;
    model->data = nullptr;
    model->initialize = bmi_initialize;
    model->update = bmi_update;
    model->update_until = bmi_update_until;
    model->finalize = bmi_finalize;
    model->get_component_name = bmi_get_component_name;
    model->get_input_item_count = bmi_get_input_item_count;
    model->get_output_item_count = bmi_get_output_item_count;
    model->get_input_var_names = bmi_get_input_var_names;
    model->get_output_var_names = bmi_get_output_var_names;
    model->get_var_grid = bmi_get_var_grid;
    model->get_var_type = bmi_get_var_type;
    model->get_var_units = bmi_get_var_units;
    model->get_var_itemsize = bmi_get_var_itemsize;
    model->get_var_nbytes = bmi_get_var_nbytes;
    model->get_var_location = bmi_get_var_location;
    model->get_current_time = bmi_get_current_time;
    model->get_start_time = bmi_get_start_time;
    model->get_end_time = bmi_get_end_time;
    model->get_time_units = bmi_get_time_units;
    model->get_time_step = bmi_get_time_step;
    model->get_value = bmi_get_value;
    model->get_value_ptr = bmi_get_value_ptr;
    model->get_value_at_indices = bmi_get_value_at_indices;
    model->set_value = bmi_set_value;
    model->set_value_at_indices = bmi_set_value_at_indices;
    model->get_grid_rank = bmi_get_grid_rank;
    model->get_grid_size = bmi_get_grid_size;
    model->get_grid_type = bmi_get_grid_type;
    model->get_grid_shape = bmi_get_grid_shape;
    model->get_grid_spacing = bmi_get_grid_spacing;
    model->get_grid_origin = bmi_get_grid_origin;
    model->get_grid_x = bmi_get_grid_x;
    model->get_grid_y = bmi_get_grid_y;
    model->get_grid_z = bmi_get_grid_z;
    model->get_grid_node_count = bmi_get_grid_node_count;
    model->get_grid_edge_count = bmi_get_grid_edge_count;
    model->get_grid_face_count = bmi_get_grid_face_count;
    model->get_grid_edge_nodes = bmi_get_grid_edge_nodes;
    model->get_grid_face_edges = bmi_get_grid_face_edges;
    model->get_grid_face_nodes = bmi_get_grid_face_nodes;
    model->get_grid_nodes_per_face = bmi_get_grid_nodes_per_face;
    return model;
}

SEDEM_API const char *sedem_bmi_last_error(const Bmi *model) {
    if (!model) return "sedem_bmi_last_error: model is NULL";
    const Data *d = static_cast<const Data *>(model->data);
    return d ? d->error.c_str() : t_unbound_error.c_str();
}

SEDEM_API sedem_sim *sedem_bmi_simulator(Bmi *model) {
    if (!model || !model->data) return nullptr;
    return static_cast<Data *>(model->data)->m.sim;
}

}  // extern "C"
