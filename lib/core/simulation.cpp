// Simulation: set-up calls (validated before anything changes), time-step rules, neighbour-list
// builds and diagnostics. The stepping loop itself is in stepper.hpp.
#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>
#include <unordered_set>

#include <omp.h>

#include "boundaries/wall_contact.hpp"
#include "core/error.hpp"
#include "core/state_archive.hpp"

namespace sedem {

namespace {
bool finite(double v) { return std::isfinite(v); }
}  // namespace

Simulation::Simulation(const SimulationOptions &o) : opt_(o) {
    if (o.effects & ~effect::all) fail(SEDEM_ERR_INVALID_ARGUMENT, "effects: unknown bits 0x", std::hex, o.effects & ~effect::all);
    if (!effect::valid(o.effects))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "effects: SEDEM_EFFECT_ROLLING_RESISTANCE needs SEDEM_EFFECT_ROTATION (a disc that "
             "cannot turn has nothing to resist rolling)");
    if (o.threads < 0 || o.threads > kMaxThreads)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "threads must be in [0, ", kMaxThreads, "] (0 = OpenMP default), got ", o.threads);
    for (int d = 0; d < 2; ++d) {
        if (!finite(o.domain_min[d]) || !finite(o.domain_max[d]) || !(o.domain_max[d] > o.domain_min[d]))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "domain box must be finite with max > min on each axis");
        if (!finite(o.gravity[d])) fail(SEDEM_ERR_INVALID_ARGUMENT, "gravity must be finite");
    }
    if (!finite(o.viscous_damping) || o.viscous_damping < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "viscous_damping (kg/s per m) must be finite and >= 0, got ", o.viscous_damping);
    if (o.viscous_damping > 0 && !(o.effects & effect::viscous_damping))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "viscous_damping is ", o.viscous_damping,
             " but SEDEM_EFFECT_VISCOUS_DAMPING is off");
    if (!finite(o.neighbour_skin) || o.neighbour_skin < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "neighbour_skin (m) must be finite and >= 0, got ", o.neighbour_skin);
    if (!finite(o.time_step_safety) || !(o.time_step_safety > 0) || o.time_step_safety > 1.41)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "time_step_safety must be in (0, 1.41] (1.41 is the stability limit), got ",
             o.time_step_safety);
    if (!finite(o.guard_max_overlap_ratio) || !(o.guard_max_overlap_ratio > 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "guard_max_overlap_ratio must be finite and > 0, got ", o.guard_max_overlap_ratio);
    if (!finite(o.guard_max_speed) || o.guard_max_speed < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "guard_max_speed (m/s) must be finite and >= 0 (0 = automatic), got ", o.guard_max_speed);
    threads_ = o.threads > 0 ? o.threads : omp_get_max_threads();
    skin_ = o.neighbour_skin;
    p_.enable(o.effects & effect::rotation, o.effects & effect::energy_tracking);
    step_fn_ = step_table_[o.effects];
    force_fn_ = force_table_[o.effects];
    if (!step_fn_)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "effects 0x", std::hex, o.effects, ": this build compiles only the effects 0x",
             compiled_effects(), " (CMake SEDEM_COMPILED_EFFECTS)");
    pairs_.start.assign(1, 0);
    walls_.start.assign(1, 0);
    pairs_.history_size = walls_.history_size = contact_history_size(o.effects);
    elastic_energy_ = elastic_energy_table_[o.effects];
    if (o.effects & effect::bonds) bonds_.pending.resize(static_cast<std::size_t>(threads_));
}

// ---------------------------------------------------------------------------------------------
int Simulation::add_material(const Material &m) {
    auto positive = [](const char *name, double v) {
        if (!finite(v) || !(v > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "material ", name, " must be finite and > 0, got ", v);
    };
    auto non_negative = [](const char *name, double v) {
        if (!finite(v) || v < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "material ", name, " must be finite and >= 0, got ", v);
    };
    auto ratio = [](const char *name, double v) {
        if (!finite(v) || v < 0 || v >= 1) fail(SEDEM_ERR_INVALID_ARGUMENT, "material ", name, " must be in [0, 1), got ", v);
    };
    // A coefficient of an effect that is off would be ignored: refused instead.
    auto needs = [this](const char *name, double v, std::uint32_t eff, const char *eff_name) {
        if (v > 0 && !(opt_.effects & eff))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "material ", name, " is ", v, " but ", eff_name, " is off");
    };
    positive("density (kg/m^3)", m.density);
    positive("normal_stiffness (N/m)", m.normal_stiffness);
    non_negative("shear_stiffness (N/m)", m.shear_stiffness);
    non_negative("friction", m.friction);
    ratio("normal_damping_ratio", m.normal_damping_ratio);
    needs("normal_damping_ratio", m.normal_damping_ratio, effect::normal_dashpot, "SEDEM_EFFECT_NORMAL_DASHPOT");
    non_negative("rolling_friction", m.rolling_friction);
    ratio("rolling_damping_ratio", m.rolling_damping_ratio);
    needs("rolling_friction", m.rolling_friction, effect::rolling_resistance, "SEDEM_EFFECT_ROLLING_RESISTANCE");
    check_explicit_step(std::max(stiffness_bound(), material_stiffness(m, std::max(m.rolling_friction, rolling_friction_max()))),
                        "material would make");
    materials_.push_back(m);
    table_.rebuild(materials_);
    forces_valid_ = false;
    return static_cast<int>(materials_.size()) - 1;
}

// ---------------------------------------------------------------------------------------------
int Simulation::add_body(double friction) {
    if (!finite(friction) || friction < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "body friction must be finite and >= 0, got ", friction);
    Body b;
    b.friction = friction;
    bodies_.push_back(b);
    return static_cast<int>(bodies_.size()) - 1;
}

void Simulation::set_body_rolling_friction(int b, double mu_r) {
    body(b);  // validates the id
    if (!finite(mu_r) || mu_r < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "body rolling friction must be finite and >= 0, got ", mu_r);
    if (mu_r > 0 && !(opt_.effects & effect::rolling_resistance))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "body rolling friction is ", mu_r, " but SEDEM_EFFECT_ROLLING_RESISTANCE is off");
    double k = 0.0;
    for (const auto &m : materials_) k = std::max(k, material_stiffness(m, std::max(mu_r, rolling_friction_max())));
    std::ostringstream what;
    what << "rolling friction " << mu_r << " would make";
    check_explicit_step(k, what.str());
    bodies_[b].rolling_friction = mu_r;
}

void Simulation::check_explicit_step(double k, const std::string &what) const {
    if (!(dt_explicit_ > 0 && p_.size() > 0)) return;
    const double lim = limit_for(mass_min(), k);
    if (dt_explicit_ > lim)
        fail(SEDEM_ERR_UNSTABLE_TIME_STEP, what, " the explicit time step ", dt_explicit_, " s unstable: limit with it is ",
             lim, " s");
}

const Body &Simulation::body(int b) const {
    if (b < 0 || b >= body_count()) fail(SEDEM_ERR_UNKNOWN_ID, "unknown body id ", b, " (", body_count(), " bodies)");
    return bodies_[b];
}

int Simulation::add_polyline(int b, const double *xy, std::size_t n_points, bool closed) {
    const Body &bd = body(b);
    if (n_points < 2) fail(SEDEM_ERR_INVALID_ARGUMENT, "a polyline needs at least 2 points, got ", n_points);
    if (closed && n_points < 3) fail(SEDEM_ERR_INVALID_ARGUMENT, "a closed polyline needs at least 3 points");
    for (std::size_t k = 0; k < 2 * n_points; ++k)
        if (!finite(xy[k])) fail(SEDEM_ERR_INVALID_ARGUMENT, "polyline point ", k / 2, " is not finite");
    const std::size_t nseg = closed ? n_points : n_points - 1;
    for (std::size_t k = 0; k < nseg; ++k) {
        const std::size_t a = k, c = (k + 1) % n_points;
        if (xy[2 * a] == xy[2 * c] && xy[2 * a + 1] == xy[2 * c + 1])
            fail(SEDEM_ERR_INVALID_ARGUMENT, "polyline segment ", k, " has zero length (points ", a, " and ", c, " coincide)");
    }
    snapshot_history();
    const std::int32_t first = static_cast<std::int32_t>(segments_.size());
    for (std::size_t k = 0; k < nseg; ++k) {
        const std::size_t a = k, c = (k + 1) % n_points;
        const std::int32_t id = first + static_cast<std::int32_t>(k);
        std::int32_t prev = k > 0 ? id - 1 : (closed ? first + static_cast<std::int32_t>(nseg) - 1 : -1);
        std::int32_t next = k + 1 < nseg ? id + 1 : (closed ? first : -1);
        segments_.push(b, xy[2 * a], xy[2 * a + 1], xy[2 * c], xy[2 * c + 1], prev, next, bd);
    }
    if (!closed) join_polyline_ends(b, first, first + static_cast<std::int32_t>(nseg) - 1);
    lists_valid_ = false;
    forces_valid_ = false;
    return first;
}

void Simulation::join_polyline_ends(int b, std::int32_t first, std::int32_t last) {
    // A polyline of the same body that continues one added before, head to tail (it starts where
    // that one ends, or ends where that one starts), shares that vertex: linked, the vertex is
    // owned by one segment and a disc on it feels one contact, as on a vertex inside a polyline.
    // (Two polylines that both start or both end at a point, or of different bodies, keep both caps.)
    Segments &sg = segments_;
    auto same = [](double p, double q) { return std::fabs(p - q) <= 1e-12 * (1.0 + std::fabs(p) + std::fabs(q)); };
    auto link = [&](std::int32_t from, std::int32_t to) {  // from's end b is to's start a
        sg.next[from] = to;
        sg.has_next[from] = 1.0;
        sg.prev[to] = from;
        sg.has_prev[to] = 1.0;
        sg.pred[to] = static_cast<std::uint32_t>(from);
    };
    for (std::int32_t s = 0; s < first; ++s) {
        if (sg.body[s] != b || sg.radius[s] != 0.0) continue;
        if (sg.prev[first] < 0 && sg.next[s] < 0 && same(sg.bx[s], sg.ax[first]) && same(sg.by[s], sg.ay[first]))
            link(s, first);
        if (sg.next[last] < 0 && sg.prev[s] < 0 && same(sg.ax[s], sg.bx[last]) && same(sg.ay[s], sg.by[last]))
            link(last, s);
    }
}

int Simulation::add_elements(int b, const double *xy, const double *radii, std::size_t n) {
    const Body &bd = body(b);
    if (n == 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "add_elements: n must be >= 1");
    for (std::size_t k = 0; k < n; ++k) {
        if (!finite(xy[2 * k]) || !finite(xy[2 * k + 1]))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "element ", k, ": centre (", xy[2 * k], ", ", xy[2 * k + 1], ") is not finite");
        if (!finite(radii[k]) || !(radii[k] > 0))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "element ", k, ": radius ", radii[k], " m must be finite and > 0");
    }
    snapshot_history();
    const std::int32_t first = static_cast<std::int32_t>(segments_.size());
    for (std::size_t k = 0; k < n; ++k)
        segments_.push(b, xy[2 * k], xy[2 * k + 1], xy[2 * k], xy[2 * k + 1], -1, -1, bd, radii[k]);
    lists_valid_ = false;
    forces_valid_ = false;
    return first;
}

void Simulation::set_body_motion(int b, double vx, double vy, double omega, double px, double py) {
    body(b);
    if (!(opt_.effects & effect::body_motion))
        fail(SEDEM_ERR_EFFECT_OFF, "body motion needs SEDEM_EFFECT_BODY_MOTION, which this simulator does not run");
    if (!finite(vx) || !finite(vy) || !finite(omega) || !finite(px) || !finite(py))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "body motion: velocity, omega and pivot must be finite");
    Body &bd = bodies_[b];
    // Re-anchor the pose at the new pivot so the segments stay where they are.
    double rx, ry;
    Segments::to_reference(bd, px, py, rx, ry);
    bd.pivot_x = px; bd.pivot_y = py; bd.pivot_ref_x = rx; bd.pivot_ref_y = ry;
    bd.vx = vx; bd.vy = vy; bd.omega = omega;
}

// ---------------------------------------------------------------------------------------------
double Simulation::mass_min() const {
    double m = INFINITY;
    for (double v : p_.mass) m = std::min(m, v);
    return m;
}

// The stiffness that bounds a material's contact frequencies: K_n, or the tangential spring at
// the contact point of a rotating disc (inverse mass 3/m: 3 K_s), with rolling resistance plus the
// rolling spring's mode, k_r / I_r = 1.5 mu_r^2 K_n / m against a wall (k_r = 2.25 K_n mu_r^2 r^2,
// I_r = 1.5 m r^2), as 0.75 mu_r^2 K_n in the 2 k / m of limit_for.
double Simulation::material_stiffness(const Material &m, double mu_r) const {
    const bool rot = opt_.effects & effect::rotation;
    const double roll = (opt_.effects & effect::rolling_resistance) ? 0.75 * mu_r * mu_r * m.normal_stiffness : 0.0;
    return std::max(m.normal_stiffness, (rot ? 3.0 : 1.0) * m.shear_stiffness + roll);
}

// The largest rolling friction of any material or body (0 without rolling resistance).
double Simulation::rolling_friction_max() const {
    double mu_r = 0.0;
    for (const auto &m : materials_) mu_r = std::max(mu_r, m.rolling_friction);
    for (const auto &b : bodies_) mu_r = std::max(mu_r, b.rolling_friction);
    return mu_r;
}

// With bonds: a bond's normal spring acts only in tension, where the contact's does not, and its
// shear spring in parallel with the contact's, so the bound takes the stiffest bond's normal
// spring and the sum of the stiffest shear springs.
double Simulation::stiffness_bound() const {
    const double mu_r = rolling_friction_max();
    double k = 0.0, ks = 0.0;
    for (const auto &m : materials_) {
        k = std::max(k, material_stiffness(m, mu_r));
        ks = std::max(ks, m.shear_stiffness);
    }
    if (bonds_.kn_max > 0 || bonds_.ks_max > 0)
        k = std::max({k, bonds_.kn_max, ((opt_.effects & effect::rotation) ? 3.0 : 1.0) * (ks + bonds_.ks_max)});
    return k;
}

// omega_max^2 = 2 k / m_min (two lightest discs on the stiffest spring); Verlet needs omega dt < 2.
double Simulation::limit_for(double m_min, double k) const { return 2.0 / std::sqrt(2.0 * k / m_min); }

double Simulation::time_step_limit() const {
    if (p_.size() == 0) fail(SEDEM_ERR_WRONG_ORDER, "the time-step limit depends on the discs: add discs first");
    return limit_for(mass_min(), stiffness_bound());
}

double Simulation::time_step() const {
    if (dt_explicit_ > 0) return dt_explicit_;
    if (p_.size() == 0) fail(SEDEM_ERR_WRONG_ORDER, "the automatic time step depends on the discs: add discs first");
    return opt_.time_step_safety * std::sqrt(mass_min() / stiffness_bound());
}

double Simulation::time_step_for_mass(double m_min) const {
    if (!finite(m_min) || !(m_min > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "mass must be finite and > 0, got ", m_min);
    if (materials_.empty()) fail(SEDEM_ERR_WRONG_ORDER, "the time step depends on the materials: add one first");
    return opt_.time_step_safety * std::sqrt(m_min / stiffness_bound());
}

void Simulation::set_time_step(double dt) {
    if (!finite(dt) || dt < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "time step must be finite and >= 0 (0 = automatic), got ", dt);
    if (dt > 0 && p_.size() > 0) {
        const double lim = time_step_limit();
        if (dt > lim)
            fail(SEDEM_ERR_UNSTABLE_TIME_STEP, "time step ", dt, " s exceeds the stability limit ", lim,
                 " s (2/omega_max, omega_max^2 = 2 k_max/m_min with k_max = ", stiffness_bound(),
                 " N/m, m_min = ", mass_min(), " kg/m)");
    }
    dt_explicit_ = dt;
}

// ---------------------------------------------------------------------------------------------
void Simulation::add_discs(std::size_t n, const double *xy, const double *radii, const std::int32_t *mat,
                           const double *vxy, std::uint64_t *ids_out) {
    if (n == 0) return;
    double m_new_min = INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
        const double x = xy[2 * k], y = xy[2 * k + 1], r = radii[k];
        if (!finite(x) || !finite(y)) fail(SEDEM_ERR_INVALID_ARGUMENT, "disc ", k, ": position is not finite");
        if (!(x >= opt_.domain_min[0] && x <= opt_.domain_max[0] && y >= opt_.domain_min[1] && y <= opt_.domain_max[1]))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "disc ", k, ": position (", x, ", ", y, ") m is outside the domain box [",
                 opt_.domain_min[0], ", ", opt_.domain_max[0], "] x [", opt_.domain_min[1], ", ", opt_.domain_max[1], "]");
        if (!finite(r) || !(r > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "disc ", k, ": radius must be finite and > 0, got ", r);
        if (mat[k] < 0 || mat[k] >= material_count())
            fail(SEDEM_ERR_UNKNOWN_ID, "disc ", k, ": unknown material id ", mat[k], " (", material_count(), " materials)");
        if (vxy && (!finite(vxy[2 * k]) || !finite(vxy[2 * k + 1])))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "disc ", k, ": velocity is not finite");
        m_new_min = std::min(m_new_min, materials_[mat[k]].density * M_PI * r * r);
    }
    if (dt_explicit_ > 0) {
        const double lim = limit_for(std::min(m_new_min, mass_min()), stiffness_bound());
        if (dt_explicit_ > lim)
            fail(SEDEM_ERR_UNSTABLE_TIME_STEP, "these discs would make the explicit time step ", dt_explicit_,
                 " s unstable: limit with them is ", lim, " s (lightest new disc ", m_new_min, " kg/m)");
    }
    snapshot_history();
    for (std::size_t k = 0; k < n; ++k) {
        const double r = radii[k];
        const double m = materials_[mat[k]].density * M_PI * r * r;
        const std::uint64_t id = next_id_++;
        p_.push(xy[2 * k], xy[2 * k + 1], vxy ? vxy[2 * k] : 0.0, vxy ? vxy[2 * k + 1] : 0.0, r, m, time_, id, mat[k]);
        if (ids_out) ids_out[k] = id;
    }
    lists_valid_ = false;
    forces_valid_ = false;
    id_order_valid_ = false;
}

std::int64_t Simulation::row_of(std::uint64_t id) const {
    const auto &order = id_order();
    auto it = std::lower_bound(order.begin(), order.end(), id,
                               [this](std::uint32_t row, std::uint64_t v) { return p_.id[row] < v; });
    return it != order.end() && p_.id[*it] == id ? static_cast<std::int64_t>(*it) : -1;
}

const std::vector<std::uint32_t> &Simulation::id_order() const {
    if (!id_order_valid_) {
        id_order_.resize(p_.size());
        std::iota(id_order_.begin(), id_order_.end(), 0u);
        std::sort(id_order_.begin(), id_order_.end(), [this](std::uint32_t a, std::uint32_t b) { return p_.id[a] < p_.id[b]; });
        id_order_valid_ = true;
    }
    return id_order_;
}

void Simulation::remove_discs(std::size_t n, const std::uint64_t *ids) {
    if (n == 0) return;
    const auto &order = id_order();
    std::vector<char> keep(p_.size(), 1);
    for (std::size_t k = 0; k < n; ++k) {
        auto it = std::lower_bound(order.begin(), order.end(), ids[k],
                                   [this](std::uint32_t row, std::uint64_t id) { return p_.id[row] < id; });
        if (it == order.end() || p_.id[*it] != ids[k]) fail(SEDEM_ERR_UNKNOWN_ID, "remove: unknown disc id ", ids[k]);
        if (!keep[*it]) fail(SEDEM_ERR_INVALID_ARGUMENT, "remove: disc id ", ids[k], " given twice");
        keep[*it] = 0;
    }
    if (p_.energy)
        for (std::size_t i = 0; i < p_.size(); ++i)
            if (!keep[i]) dissipated_removed_ += p_.dissipated[i];
    snapshot_history();  // the lists refer to rows that compaction is about to move
    if (bonds_.size() > 0) {
        std::vector<std::uint64_t> gone;
        for (std::size_t i = 0; i < p_.size(); ++i)
            if (!keep[i]) gone.push_back(p_.id[i]);
        std::sort(gone.begin(), gone.end());
        const std::size_t before = bonds_.size();
        bonds_.compact([&](std::size_t k) {
            return !std::binary_search(gone.begin(), gone.end(), bonds_.id_a[k]) &&
                   !std::binary_search(gone.begin(), gone.end(), bonds_.id_b[k]);
        });
        bonds_dropped_ += before - bonds_.size();
    }
    p_.compact(keep);
    lists_valid_ = false;
    forces_valid_ = false;
    id_order_valid_ = false;
}

// ---------------------------------------------------------------------------------------------
double Simulation::segment_displacement() const {
    return (opt_.effects & effect::body_motion) && segments_.size() > 0 ? segments_.max_displacement() : 0.0;
}

bool Simulation::needs_rebuild(double max_disc_disp, double segment_disp) const {
    return 2.0 * max_disc_disp > skin_ || max_disc_disp + segment_disp > skin_;
}

void Simulation::snapshot_history() {
    if (!lists_valid_) return;  // already taken (or there are no lists yet)
    hist_pairs_.clear();
    hist_walls_.clear();
    const std::size_t hn = pairs_.history_size;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        PairHistory e{0, 0, {}};
        bool live = false;
        for (std::size_t c = 0; c < hn; ++c) live |= (e.h[c] = pairs_.history(k, c)) != 0.0;
        if (live) {
            const std::uint64_t a = p_.id[pairs_.i[k]], b = p_.id[pairs_.j[k]];
            e.a = std::min(a, b);
            e.b = std::max(a, b);
            hist_pairs_.push_back(e);
        }
    }
    for (std::size_t i = 0; i + 1 < walls_.start.size(); ++i)
        for (std::uint32_t w = walls_.start[i]; w < walls_.start[i + 1]; ++w)
            if (walls_.side[w] != 0) {
                WallHistory e{p_.id[i], walls_.segment[w], {}, static_cast<std::int8_t>(walls_.side[w])};
                for (std::size_t c = 0; c < hn; ++c) e.h[c] = walls_.history(w, c);
                hist_walls_.push_back(e);
            }
    std::sort(hist_pairs_.begin(), hist_pairs_.end());
    std::sort(hist_walls_.begin(), hist_walls_.end());
    lists_valid_ = false;
}

void Simulation::rebuild() {
    // 1. The history of live contacts. When the lists still match the rows (the rebuilds the
    //    stepper asks for, thousands in a delta run), the old lists themselves carry it: each new
    //    pair finds its old one through the old rows of its discs, among the few partners of one
    //    old row. Otherwise (discs were added or removed since the last build) it was keyed by
    //    disc ids in snapshot_history, and is found by a binary search. Both give the same lists.
    const bool by_row = lists_valid_;
    std::vector<std::uint32_t> old_start, old_j, old_wstart, old_wseg;
    std::vector<double> old_hist, old_whist;
    std::vector<std::int32_t> old_wside;
    std::vector<std::uint32_t> origin;  // by_row: the old row of each row
    if (by_row) {
        old_start.swap(pairs_.start); old_j.swap(pairs_.j); old_hist.swap(pairs_.hist);
        old_wstart.swap(walls_.start); old_wseg.swap(walls_.segment);
        old_whist.swap(walls_.hist); old_wside.swap(walls_.side);
        hist_pairs_.clear();
        hist_walls_.clear();
        lists_valid_ = false;
        origin.resize(p_.size());
        std::iota(origin.begin(), origin.end(), 0u);
    } else {
        snapshot_history();
    }
    const std::vector<PairHistory> &old_pairs = hist_pairs_;
    const std::vector<WallHistory> &old_walls = hist_walls_;

    // 2. Remove discs that left the domain box (or became non-finite), counting them.
    const double xmin = opt_.domain_min[0], ymin = opt_.domain_min[1];
    const double xmax = opt_.domain_max[0], ymax = opt_.domain_max[1];
    {
        const std::size_t n = p_.size();
        std::vector<char> keep(n);
        bool any = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (in_guarded_run_ && !(finite(p_.x[i]) && finite(p_.y[i]) && finite(p_.vx[i]) && finite(p_.vy[i]))) {
                // The guard reports it (and restores the last good state) rather than losing it.
                instability_ = Instability{};
                instability_.cause = SEDEM_INSTABILITY_NON_FINITE;
                instability_.disc_id = p_.id[i];
                instability_.value = instability_.limit = NAN;
                throw Error(SEDEM_ERR_INSTABILITY, "non-finite disc");
            }
            keep[i] = p_.x[i] >= xmin && p_.x[i] <= xmax && p_.y[i] >= ymin && p_.y[i] <= ymax;
            if (!keep[i]) {
                any = true;
                if (p_.energy) dissipated_removed_ += p_.dissipated[i];
            }
        }
        if (any) {
            lost_ += p_.compact(keep);
            if (by_row) {
                std::size_t w = 0;
                for (std::size_t i = 0; i < n; ++i)
                    if (keep[i]) origin[w++] = static_cast<std::uint32_t>(i);
                origin.resize(w);
            }
        }
    }
    const std::size_t n = p_.size();

    // 3. Skin and cell grid. Cells are at least the largest possible pair cutoff 2 r_max + skin,
    //    so every pair within the cutoff lies in adjacent cells, for any size ratio.
    double rmax = 0.0, rsum = 0.0;
    for (double r : p_.radius) { rmax = std::max(rmax, r); rsum += r; }
    if (skin_ <= 0.0 && n > 0) skin_ = 0.2 * 2.0 * rsum / static_cast<double>(n);
    const double cutoff = 2.0 * rmax + skin_;
    // The grid covers the discs' bounding box, not the whole domain box: a deposit that fills a
    // small part of a large domain keeps cells of the cutoff size (a grid over the domain would
    // have to coarsen to stay within max_cells, and each disc would test thousands of others).
    double lo_x = 0.0, hi_x = 0.0, lo_y = 0.0, hi_y = 0.0;
    if (n > 0) {
        lo_x = hi_x = p_.x[0];
        lo_y = hi_y = p_.y[0];
        for (std::size_t i = 1; i < n; ++i) {
            lo_x = std::min(lo_x, p_.x[i]); hi_x = std::max(hi_x, p_.x[i]);
            lo_y = std::min(lo_y, p_.y[i]); hi_y = std::max(hi_y, p_.y[i]);
        }
    }
    const double Lx = std::max(hi_x - lo_x, cutoff), Ly = std::max(hi_y - lo_y, cutoff);
    const std::size_t max_cells = std::max<std::size_t>(4096, 4 * n);
    auto cells_along = [&](double L) {  // floor(L / cutoff), at least 1, computed without overflow
        const double c = cutoff > 0.0 ? L / cutoff : 1.0;
        return c >= static_cast<double>(max_cells) ? max_cells : std::max<std::size_t>(1, static_cast<std::size_t>(c));
    };
    std::size_t nx = cells_along(Lx), ny = cells_along(Ly);
    while (nx * ny > max_cells) {  // discs spread thinly over a large box: coarser cells, still >= cutoff
        nx = std::max<std::size_t>(1, nx / 2);
        ny = std::max<std::size_t>(1, ny / 2);
    }
    const double wx = Lx / static_cast<double>(nx), wy = Ly / static_cast<double>(ny);
    auto cell_x = [&](double x) {
        long c = static_cast<long>(std::floor((x - lo_x) / wx));
        return static_cast<std::size_t>(std::clamp<long>(c, 0, static_cast<long>(nx) - 1));
    };
    auto cell_y = [&](double y) {
        long c = static_cast<long>(std::floor((y - lo_y) / wy));
        return static_cast<std::size_t>(std::clamp<long>(c, 0, static_cast<long>(ny) - 1));
    };
    const std::size_t ncell = nx * ny;

    // 4. Cache order: counting sort of rows by cell, stable. Cells run along the short side of the
    //    discs' extent first, so a run of rows (a block of the force pass) is a slab across the
    //    deposit and few pairs cross from one block into the next.
    const bool along_x = hi_x - lo_x >= hi_y - lo_y;  // major index: x (a column's cells are consecutive)
    auto cell_key = [&](std::size_t gx, std::size_t gy) { return along_x ? gx * ny + gy : gy * nx + gx; };
    std::vector<std::uint32_t> cell_start(ncell + 1, 0);
    {
        std::vector<std::uint32_t> cell(n);
        for (std::size_t i = 0; i < n; ++i) {
            cell[i] = static_cast<std::uint32_t>(cell_key(cell_x(p_.x[i]), cell_y(p_.y[i])));
            ++cell_start[cell[i] + 1];
        }
        for (std::size_t c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
        std::vector<std::uint32_t> order(n), fill(cell_start.begin(), cell_start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
        p_.permute(order, team(static_cast<std::int64_t>(n)));
        if (by_row) {
            std::vector<std::uint32_t> moved(n);
            for (std::size_t k = 0; k < n; ++k) moved[k] = origin[order[k]];
            origin.swap(moved);
        }
    }

    // 5. Half pair list (rows in cell order, so i's partners are scanned in a fixed order and the
    //    list is the same for any thread count).
    const double *x = p_.x.data(), *y = p_.y.data(), *r = p_.radius.data();
    // Rows are in cell order, so every row of a cell with a smaller key than i's comes before i:
    // only i's own cell (from i on) and the neighbour cells of larger key can hold partners j > i.
    auto scan = [&](std::size_t i, auto &&emit) {
        const std::size_t cx = cell_x(x[i]), cy = cell_y(y[i]);
        const std::size_t own = cell_key(cx, cy);
        const std::size_t x0 = cx > 0 ? cx - 1 : 0, x1 = std::min(cx + 1, nx - 1);
        const std::size_t y0 = cy > 0 ? cy - 1 : 0, y1 = std::min(cy + 1, ny - 1);
        for (std::size_t gy = y0; gy <= y1; ++gy)
            for (std::size_t gx = x0; gx <= x1; ++gx) {
                const std::size_t c = cell_key(gx, gy);
                if (c < own) continue;
                const std::uint32_t first = c == own ? static_cast<std::uint32_t>(i) + 1 : cell_start[c];
                for (std::uint32_t j = first; j < cell_start[c + 1]; ++j) {
                    const double dx = x[j] - x[i], dy = y[j] - y[i], R = r[i] + r[j] + skin_;
                    if (dx * dx + dy * dy < R * R) emit(j);
                }
            }
    };
    // One scan: each thread takes a contiguous range of rows and keeps their partners in its own
    // buffer; the buffers are then joined in row order, so the list does not depend on the team.
    std::vector<std::uint32_t> count(n + 1, 0);
    const std::int64_t sn = static_cast<std::int64_t>(n);
    const int scan_team = team(sn);
    std::vector<std::vector<std::uint32_t>> found(static_cast<std::size_t>(scan_team));
    std::vector<std::size_t> range(static_cast<std::size_t>(scan_team) + 1, n);  // thread t: rows [range[t], range[t+1])
#pragma omp parallel num_threads(scan_team)
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
        range[t] = lo;
        std::vector<std::uint32_t> &mine = found[t];
        mine.reserve(4 * (hi - lo));
        for (std::size_t i = lo; i < hi; ++i) {
            const std::size_t before = mine.size();
            scan(i, [&](std::uint32_t j) { mine.push_back(j); });
            count[i + 1] = static_cast<std::uint32_t>(mine.size() - before);
        }
    }
    for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
    const std::size_t npairs = count[n];
    const bool rot = opt_.effects & effect::rotation, energy = opt_.effects & effect::energy_tracking;
    pairs_.i.resize(npairs);
    pairs_.j.resize(npairs);
    pairs_.start.assign(count.begin(), count.end());
    const std::size_t hn = pairs_.history_size;
    pairs_.hist.assign(npairs * hn, 0.0);
#pragma omp parallel for num_threads(scan_team) schedule(static)
    for (std::int64_t tt = 0; tt < scan_team; ++tt) {
        const std::size_t t = static_cast<std::size_t>(tt);
        if (found[t].empty()) continue;
        std::copy(found[t].begin(), found[t].end(), pairs_.j.begin() + count[range[t]]);
        for (std::size_t i = range[t]; i < range[t + 1]; ++i)
            std::fill(pairs_.i.begin() + count[i], pairs_.i.begin() + count[i + 1], static_cast<std::uint32_t>(i));
    }
    // 6. Disc-segment candidates: segments binned into the cells their box (grown by r_max + skin
    //    + the segment's capsule radius) touches; a disc checks the segments of its own cell.
    const std::size_t nseg = segments_.size();
    walls_.start.assign(n + 1, 0);
    walls_.segment.clear();
    if (nseg > 0 && n > 0) {
        std::vector<std::uint32_t> seg_start(ncell + 1, 0), seg_list;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> binned;  // (cell, segment)
        for (std::size_t s = 0; s < nseg; ++s) {
            const double grow = rmax + skin_ + segments_.radius[s];
            const double lx = std::min(segments_.ax[s], segments_.bx[s]) - grow, hx = std::max(segments_.ax[s], segments_.bx[s]) + grow;
            const double ly = std::min(segments_.ay[s], segments_.by[s]) - grow, hy = std::max(segments_.ay[s], segments_.by[s]) + grow;
            if (hx < lo_x || lx > lo_x + Lx || hy < lo_y || ly > lo_y + Ly) continue;  // beyond every disc
            for (std::size_t gy = cell_y(ly); gy <= cell_y(hy); ++gy)
                for (std::size_t gx = cell_x(lx); gx <= cell_x(hx); ++gx)
                    binned.push_back({static_cast<std::uint32_t>(gy * nx + gx), static_cast<std::uint32_t>(s)});
        }
        for (auto &b : binned) ++seg_start[b.first + 1];
        for (std::size_t c = 0; c < ncell; ++c) seg_start[c + 1] += seg_start[c];
        seg_list.resize(binned.size());
        {
            std::vector<std::uint32_t> fill(seg_start.begin(), seg_start.end() - 1);
            for (auto &b : binned) seg_list[fill[b.first]++] = b.second;
        }
        // Disc i is a candidate for segment s when its centre is within r + skin of the capsule.
        auto in_range = [&](std::size_t i, std::uint32_t s) {
            double cx, cy, u;
            closest_on_segment(segments_.ax[s], segments_.ay[s], segments_.bx[s], segments_.by[s], x[i], y[i], cx, cy, u);
            const double dx = x[i] - cx, dy = y[i] - cy, R = r[i] + skin_ + segments_.radius[s];
            return dx * dx + dy * dy < R * R;
        };
        auto wscan = [&](std::size_t i, std::vector<std::uint32_t> &live, auto &&emit) {
            const std::size_t c = cell_y(y[i]) * nx + cell_x(x[i]);
            for (std::uint32_t e = seg_start[c]; e < seg_start[c + 1]; ++e)
                if (in_range(i, seg_list[e])) emit(seg_list[e]);
            // A live contact stays a candidate however far the disc moved in one step: its side
            // memory is what stops a fast disc tunnelling through. (Every segment within range
            // is already in this cell's list, so these are never emitted twice.)
            if (by_row) {  // the old row's live contacts, in segment order as the id path gives them
                live.clear();
                const std::uint32_t o = origin[i];
                for (std::uint32_t w = old_wstart[o]; w < old_wstart[o + 1]; ++w)
                    if (old_wside[w] != 0 && !in_range(i, old_wseg[w])) live.push_back(old_wseg[w]);
                std::sort(live.begin(), live.end());
                for (std::uint32_t sgi : live) emit(sgi);
                return;
            }
            auto it = std::lower_bound(old_walls.begin(), old_walls.end(), WallHistory{p_.id[i], 0, {}, 0});
            for (; it != old_walls.end() && it->id == p_.id[i]; ++it)
                if (!in_range(i, it->seg)) emit(it->seg);
        };
        // One scan, as for the pairs: each thread keeps its rows' candidates, joined in row order.
        std::vector<std::vector<std::uint32_t>> wfound(static_cast<std::size_t>(scan_team));
        std::vector<std::size_t> wrange(static_cast<std::size_t>(scan_team) + 1, n);
#pragma omp parallel num_threads(scan_team)
        {
            const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
            const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
            const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
            wrange[t] = lo;
            std::vector<std::uint32_t> &mine = wfound[t], live;
            for (std::size_t i = lo; i < hi; ++i) {
                const std::size_t before = mine.size();
                wscan(i, live, [&](std::uint32_t sgi) { mine.push_back(sgi); });
                walls_.start[i + 1] = static_cast<std::uint32_t>(mine.size() - before);
            }
        }
        for (std::size_t i = 0; i < n; ++i) walls_.start[i + 1] += walls_.start[i];
        walls_.segment.resize(walls_.start[n]);
        for (std::size_t t = 0; t < wfound.size(); ++t)
            std::copy(wfound[t].begin(), wfound[t].end(), walls_.segment.begin() + walls_.start[wrange[t]]);
    }
    walls_.hist.assign(walls_.segment.size() * hn, 0.0);
    walls_.side.assign(walls_.segment.size(), 0);
    walls_.row.resize(walls_.segment.size());
    for (std::size_t i = 0; i + 1 < walls_.start.size(); ++i)
        for (std::uint32_t w = walls_.start[i]; w < walls_.start[i + 1]; ++w) walls_.row[w] = static_cast<std::uint32_t>(i);

    // 6b. Block layout of the force pass (stepper.hpp): blocks cut at equal estimated cost (after
    //     the wall candidates, which are part of it), the late rows with their cross-block
    //     pairs, and the threads' scratch for a block's pair forces and accumulators.
    pairs_.late_rows.clear();
    pairs_.late_start.assign(1, 0);
    pairs_.late_pair.clear();
    {
        const std::size_t nblocks = PairList::block_count_for(n);
        std::vector<std::uint32_t> &bs = pairs_.block_start;
        bs.assign(nblocks + 1, static_cast<std::uint32_t>(n));
        bs[0] = 0;
        // Estimated cost of rows [0, r), with late_before[r] late rows among them; block b ends at
        // the first multiple of 8 rows whose cost reaches b / nblocks of the whole. Which rows are
        // late depends on the cut, so the blocks are cut once without them, and once more with
        // the late rows that cut makes (they sit at the start of each block but the first, and
        // move little with the second cut).
        std::vector<std::uint32_t> late_before(n + 1, 0);
        auto cost_before = [&](std::size_t r) {
            return PairList::row_cost * static_cast<double>(r) + PairList::pair_cost * static_cast<double>(count[r]) +
                   PairList::wall_candidate_cost * static_cast<double>(walls_.start[r]) +
                   PairList::late_row_cost * static_cast<double>(late_before[r]);
        };
        auto cut_blocks = [&] {
            const double total = cost_before(n);
            std::size_t cut = 0;
            for (std::size_t b = 1; b < nblocks; ++b) {
                const double goal = total * static_cast<double>(b) / static_cast<double>(nblocks);
                while (cut < n && cost_before(cut) < goal) cut += 8;
                bs[b] = static_cast<std::uint32_t>(std::min(cut, n));
            }
        };
        cut_blocks();
        if (nblocks > 1) {
            std::vector<std::uint8_t> late(n, 0);
            for (std::size_t b = 0; b < nblocks; ++b)
                for (std::size_t k = count[bs[b]]; k < count[bs[b + 1]]; ++k)
                    if (pairs_.j[k] >= bs[b + 1]) late[pairs_.j[k]] = 1;
            for (std::size_t r = 0; r < n; ++r) late_before[r + 1] = late_before[r] + late[r];
            cut_blocks();
        }
        pairs_.max_block_rows = 0;
        for (std::size_t b = 0; b < nblocks; ++b) pairs_.max_block_rows = std::max(pairs_.max_block_rows, bs[b + 1] - bs[b]);
        // A pair whose partner lies beyond its row's block is a cross-block pair; its partner is late.
        std::vector<std::uint32_t> incoming(n + 1, 0);
        for (std::size_t b = 0; b < nblocks; ++b)
            for (std::size_t k = count[bs[b]]; k < count[bs[b + 1]]; ++k)
                if (pairs_.j[k] >= bs[b + 1]) ++incoming[pairs_.j[k] + 1];
        std::vector<std::uint32_t> slot(n, 0);
        for (std::size_t r = 0; r < n; ++r)
            if (incoming[r + 1] > 0) {
                slot[r] = pairs_.late_start.back();
                pairs_.late_rows.push_back(static_cast<std::uint32_t>(r));
                pairs_.late_start.push_back(pairs_.late_start.back() + incoming[r + 1]);
            }
        pairs_.late_pair.resize(pairs_.late_start.back());
        // Cross-block pairs numbered in pair order, block by block; the largest block sizes the
        // threads' scratch.
        pairs_.block_cross.assign(nblocks + 1, 0);
        std::uint32_t ncross = 0;
        std::size_t max_pairs = 0;
        for (std::size_t b = 0; b < nblocks; ++b) {
            pairs_.block_cross[b] = ncross;
            const std::size_t k0 = count[bs[b]], k1 = count[bs[b + 1]];
            max_pairs = std::max(max_pairs, k1 - k0);
            for (std::size_t k = k0; k < k1; ++k)
                if (pairs_.j[k] >= bs[b + 1]) pairs_.late_pair[slot[pairs_.j[k]]++] = ncross++;
        }
        pairs_.block_cross[nblocks] = ncross;
        // Each block's late rows (a run of late_rows, which is ascending).
        pairs_.block_late.assign(nblocks + 1, 0);
        for (std::size_t b = 0; b <= nblocks; ++b)
            pairs_.block_late[b] = static_cast<std::uint32_t>(
                std::lower_bound(pairs_.late_rows.begin(), pairs_.late_rows.end(), bs[b]) - pairs_.late_rows.begin());
        pairs_.cross_f.assign(2 * static_cast<std::size_t>(ncross), 0.0);
        pairs_.cross_tj.assign(rot ? ncross : 0, 0.0);
        // Per thread, per pair of a block: force (2), torques on i and j (rotation), dissipation
        // (energy); the block's wall candidates reuse the same space once the row sums have read
        // the pairs' terms (force (2), torque, dissipation); then the block's accumulators and its
        // late-row mask (stepper.hpp, step 4). Slices
        // are a multiple of 64 B long, so two threads share at most the cache line where one slice
        // ends (16-byte values stay aligned).
        const std::size_t per_pair = 2 + (rot ? 2 : 0) + (energy ? 1 : 0);
        const std::size_t per_wall = 2 + (rot ? 1 : 0) + (energy ? 1 : 0);
        std::size_t max_walls = 0;
        for (std::size_t b = 0; b < nblocks; ++b)
            max_walls = std::max<std::size_t>(max_walls, walls_.start[bs[b + 1]] - walls_.start[bs[b]]);
        pairs_.scratch_acc = (std::max(per_pair * max_pairs, per_wall * max_walls) + 7) / 8 * 8;
        pairs_.scratch_stride = (pairs_.scratch_acc + (rot ? 4 : 3) * static_cast<std::size_t>(pairs_.max_block_rows) + 7) / 8 * 8;
        pairs_.late_acc.assign(2 * pairs_.late_rows.size(), 0.0);
        pairs_.late_acc_t.assign(rot ? pairs_.late_rows.size() : 0, 0.0);
        pairs_.scratch.assign(pairs_.scratch_stride * static_cast<std::size_t>(std::max(threads_, 1)), 0.0);
    }

    // 7. Carry contact history over to the new lists.
    if (by_row) {
#pragma omp parallel for num_threads(team(sn)) schedule(static)
        for (std::int64_t ii = 0; ii < sn; ++ii) {
            const std::uint32_t a = origin[static_cast<std::size_t>(ii)];
            for (std::uint32_t k = pairs_.start[ii]; k < pairs_.start[ii + 1]; ++k) {
                const std::uint32_t b = origin[pairs_.j[k]];
                const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
                for (std::uint32_t e = old_start[lo]; e < old_start[lo + 1]; ++e)
                    if (old_j[e] == hi) {
                        for (std::size_t c = 0; c < hn; ++c) pairs_.history(k, c) = old_hist[c * old_j.size() + e];
                        break;
                    }
            }
        }
#pragma omp parallel for num_threads(team(sn)) schedule(static)
        for (std::int64_t ii = 0; ii < sn; ++ii) {
            const std::size_t i = static_cast<std::size_t>(ii);
            const std::uint32_t o = origin[i];
            for (std::uint32_t w = walls_.start[i]; w < walls_.start[i + 1]; ++w)
                for (std::uint32_t e = old_wstart[o]; e < old_wstart[o + 1]; ++e)
                    if (old_wseg[e] == walls_.segment[w] && old_wside[e] != 0) {
                        for (std::size_t c = 0; c < hn; ++c) walls_.history(w, c) = old_whist[c * old_wseg.size() + e];
                        walls_.side[w] = old_wside[e];
                        break;
                    }
        }
    }
    if (!old_pairs.empty())
        for (std::size_t k = 0; k < npairs; ++k) {
            const std::uint64_t a = p_.id[pairs_.i[k]], b = p_.id[pairs_.j[k]];
            const PairHistory key{std::min(a, b), std::max(a, b), {}};
            auto it = std::lower_bound(old_pairs.begin(), old_pairs.end(), key);
            if (it != old_pairs.end() && it->a == key.a && it->b == key.b)
                for (std::size_t c = 0; c < hn; ++c) pairs_.history(k, c) = it->h[c];
        }
    if (!old_walls.empty())
        for (std::size_t i = 0; i < n; ++i)
            for (std::uint32_t w = walls_.start[i]; w < walls_.start[i + 1]; ++w) {
                const WallHistory key{p_.id[i], walls_.segment[w], {}, 0};
                auto it = std::lower_bound(old_walls.begin(), old_walls.end(), key);
                if (it != old_walls.end() && it->id == key.id && it->seg == key.seg) {
                    for (std::size_t c = 0; c < hn; ++c) walls_.history(w, c) = it->h[c];
                    walls_.side[w] = it->side;
                }
            }

    p_.x_built = p_.x;
    p_.y_built = p_.y;
    segments_.mark_built();
    id_order_valid_ = false;
    lists_valid_ = true;
    ++rebuilds_;
    if (opt_.effects & effect::bonds) refresh_bonds();
}

// ---------------------------------------------------------------------------------------------
void Simulation::settle_bonds() {
    std::size_t found = 0;
    for (const auto &v : bonds_.pending) found += v.size();
    if (found == 0) return;
    const std::size_t first = bond_breaks_.size();
    for (auto &v : bonds_.pending) {
        bond_breaks_.insert(bond_breaks_.end(), v.begin(), v.end());
        v.clear();
    }
    // Threads share the bonds by the team size: sorted, the record does not depend on it.
    std::sort(bond_breaks_.begin() + static_cast<std::ptrdiff_t>(first), bond_breaks_.end());
    for (std::size_t k = first; k < bond_breaks_.size(); ++k) bond_released_ += bond_breaks_[k].energy;
    bonds_.compact([this](std::size_t k) { return bonds_.state[k] == bond::intact; });
    bonds_.index(p_.size(), p_.rotation);
}

void Simulation::refresh_bonds() {
    settle_bonds();
    if (bonds_.size() == 0) {
        if (!bonds_.row_start.empty()) bonds_.index(p_.size(), p_.rotation);
        return;
    }
    const std::size_t before = bonds_.size();
    std::vector<char> present(before);
    for (std::size_t k = 0; k < before; ++k) {
        const std::int64_t ra = row_of(bonds_.id_a[k]), rb = row_of(bonds_.id_b[k]);
        present[k] = ra >= 0 && rb >= 0;
        if (present[k]) {
            bonds_.row_a[k] = static_cast<std::uint32_t>(ra);
            bonds_.row_b[k] = static_cast<std::uint32_t>(rb);
        }
    }
    bonds_.compact([&present](std::size_t k) { return present[k] != 0; });
    bonds_dropped_ += before - bonds_.size();
    bonds_.order_by_rows();
    bonds_.index(p_.size(), p_.rotation);
}

void Simulation::bond_forces(std::vector<double> &tension, std::vector<double> &shear) const {
    tension.assign(bonds_.size(), 0.0);
    shear.assign(bonds_.size(), 0.0);
    if (bonds_.size() == 0) return;
    for (std::size_t k = 0; k < bonds_.size(); ++k) {
        const std::int64_t i = row_of(bonds_.id_a[k]), j = row_of(bonds_.id_b[k]);  // intact bonds' discs exist
        const double stretch = std::hypot(p_.x[j] - p_.x[i], p_.y[j] - p_.y[i]) - bonds_.rest[k];
        tension[k] = stretch > 0.0 ? bonds_.kn[k] * stretch : 0.0;
        shear[k] = bonds_.ks[k] * bonds_.us[k];
    }
}

bond::Params Simulation::resolve_bond(std::uint64_t ra, std::uint64_t rb, const bond::Params &spec) const {
    const ContactParams &cp = table_(p_.material[ra], p_.material[rb]);
    bond::Params q = spec;
    if (q.kn == 0) q.kn = cp.kn;
    if (q.ks == 0) q.ks = cp.ks;
    return q;
}

namespace {
void check_bond_spec(const bond::Params &p) {
    auto check = [](const char *name, double v, bool zero_ok) {
        if (!finite(v) || v < 0 || (!zero_ok && v == 0))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "bond ", name, " must be finite and ", zero_ok ? ">= 0 (0: the contact's)" : "> 0",
                 ", got ", v);
    };
    check("normal_stiffness (N/m)", p.kn, true);
    check("shear_stiffness (N/m)", p.ks, true);
    check("tensile_strength (N/m)", p.tensile, false);
    check("shear_strength (N/m)", p.shear, false);
}
}  // namespace

void Simulation::add_bonds(std::size_t n, const std::uint64_t *a, const std::uint64_t *b, const bond::Params &spec) {
    add_bonds_at(n, a, b, spec, false);
}

void Simulation::add_bonds_at(std::size_t n, const std::uint64_t *a, const std::uint64_t *b, const bond::Params &spec,
                              bool stress_free) {
    if (!(opt_.effects & effect::bonds)) fail(SEDEM_ERR_EFFECT_OFF, "bonds need SEDEM_EFFECT_BONDS");
    check_bond_spec(spec);
    if (n == 0) return;
    settle_bonds();
    auto known_row = [&](std::size_t k, std::uint64_t id) {
        const std::int64_t r = row_of(id);
        if (r < 0) fail(SEDEM_ERR_UNKNOWN_ID, "bond ", k, ": unknown disc id ", id);
        return static_cast<std::uint64_t>(r);
    };
    std::vector<std::pair<std::uint64_t, std::uint64_t>> keys(n);
    std::vector<bond::Params> params(n);
    std::vector<double> rest(n);
    double kn = bonds_.kn_max, ks = bonds_.ks_max;
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint64_t ra = known_row(k, a[k]), rb = known_row(k, b[k]);
        if (a[k] == b[k]) fail(SEDEM_ERR_INVALID_ARGUMENT, "bond ", k, ": disc ", a[k], " cannot bond to itself");
        keys[k] = {std::min(a[k], b[k]), std::max(a[k], b[k])};
        if (bonds_.find(keys[k].first, keys[k].second) < bonds_.size())
            fail(SEDEM_ERR_INVALID_ARGUMENT, "bond ", k, ": discs ", keys[k].first, " and ", keys[k].second, " are already bonded");
        params[k] = resolve_bond(ra, rb, spec);
        const double R = p_.radius[ra] + p_.radius[rb];
        rest[k] = stress_free ? std::max(R, std::hypot(p_.x[rb] - p_.x[ra], p_.y[rb] - p_.y[ra])) : R;
        kn = std::max(kn, params[k].kn);
        ks = std::max(ks, params[k].ks);
    }
    {
        auto sorted = keys;
        std::sort(sorted.begin(), sorted.end());
        auto dup = std::adjacent_find(sorted.begin(), sorted.end());
        if (dup != sorted.end())
            fail(SEDEM_ERR_INVALID_ARGUMENT, "bonds: the pair of discs ", dup->first, " and ", dup->second, " is given twice");
    }
    {  // the time-step bound with these bonds
        const double keep_kn = bonds_.kn_max, keep_ks = bonds_.ks_max;
        bonds_.kn_max = kn;
        bonds_.ks_max = ks;
        const double k = stiffness_bound();
        bonds_.kn_max = keep_kn;
        bonds_.ks_max = keep_ks;
        check_explicit_step(k, "these bonds would make");
    }
    for (std::size_t k = 0; k < n; ++k) bonds_.push(keys[k].first, keys[k].second, params[k], rest[k], time_);
    bonds_.rekey();
    if (lists_valid_) refresh_bonds();
    forces_valid_ = false;
}

std::uint64_t Simulation::bond_touching(std::size_t n, const std::uint64_t *ids, std::int32_t partner_material,
                                        double max_gap, const bond::Params &spec) {
    if (!(opt_.effects & effect::bonds)) fail(SEDEM_ERR_EFFECT_OFF, "bonds need SEDEM_EFFECT_BONDS");
    check_bond_spec(spec);
    if (partner_material < -1 || partner_material >= material_count())
        fail(SEDEM_ERR_UNKNOWN_ID, "bond_touching: unknown partner material id ", partner_material, " (", material_count(),
             " materials; -1 = any)");
    if (n == 0 || p_.size() == 0) return 0;
    std::vector<std::uint64_t> listed(ids, ids + n);
    std::sort(listed.begin(), listed.end());
    for (std::uint64_t id : listed)
        if (row_of(id) < 0) fail(SEDEM_ERR_UNKNOWN_ID, "bond_touching: unknown disc id ", id);
    auto is_listed = [&](std::uint32_t row) { return std::binary_search(listed.begin(), listed.end(), p_.id[row]); };
    return bond_touching_where(is_listed, [&](std::uint32_t row) {
        return partner_material < 0 || p_.material[row] == partner_material || is_listed(row);
    }, max_gap, spec);
}

std::uint64_t Simulation::bond_touching_where(const std::function<bool(std::uint32_t)> &first,
                                              const std::function<bool(std::uint32_t)> &second, double max_gap,
                                              const bond::Params &spec) {
    if (!(opt_.effects & effect::bonds)) fail(SEDEM_ERR_EFFECT_OFF, "bonds need SEDEM_EFFECT_BONDS");
    check_bond_spec(spec);
    if (!finite(max_gap) || max_gap < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "bond_touching: max_gap (m) must be finite and >= 0, got ", max_gap);
    // Fresh lists hold every pair closer than R + skin: a larger gap would miss pairs. (Before the
    // first build the skin is not known yet; that build sets it.)
    auto check_gap = [&] {
        if (max_gap > skin_)
            fail(SEDEM_ERR_INVALID_ARGUMENT, "bond_touching: max_gap ", max_gap, " m exceeds the neighbour skin ", skin_,
                 " m (sedem_options.neighbour_skin)");
    };
    if (skin_ > 0) check_gap();
    if (p_.size() == 0) return 0;
    settle_bonds();
    rebuild();
    check_gap();
    std::vector<std::uint64_t> a, b;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
        const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i], R = p_.radius[i] + p_.radius[j];
        if (dx * dx + dy * dy > (R + max_gap) * (R + max_gap)) continue;
        if (!((first(i) && second(j)) || (first(j) && second(i)))) continue;
        const std::uint64_t lo = std::min(p_.id[i], p_.id[j]), hi = std::max(p_.id[i], p_.id[j]);
        if (bonds_.find(lo, hi) < bonds_.size()) continue;
        a.push_back(lo);
        b.push_back(hi);
    }
    add_bonds_at(a.size(), a.data(), b.data(), spec, true);
    return a.size();
}

// ---------------------------------------------------------------------------------------------
struct Simulation::Checkpoint {
    ParticleStore p;
    PairList pairs;
    WallList walls;
    std::vector<Body> bodies;
    Segments segments;
    double time = 0, skin = 0, dissipated_removed = 0;
    std::uint64_t steps = 0, lost = 0, rebuilds = 0;
    bool lists_valid = false, forces_valid = false;
    std::vector<PairHistory> hist_pairs;
    std::vector<WallHistory> hist_walls;
    BondStore bonds;
    std::size_t bond_breaks = 0;
    double bond_released = 0;
    std::uint64_t bonds_dropped = 0;
    bool saved = false;  // holds a whole state (the first save of a run copies everything)
};

void Simulation::save_checkpoint(Checkpoint &c) const {
    // Between two checks of one run only stepping changes the state, and a step changes the
    // structure (rows, lists, block layout, the discs' fixed properties) only by rebuilding, which
    // counts itself. While the structure is the one saved, only what a step moves is copied: at
    // 10^4 discs about 0.7 of 1.9 MB (with the check, the whole copy every 100 steps had been
    // ~4% of a two-thread pass in Exp 1, on the main thread alone: docs/performance.md).
    const bool same_structure = c.saved && lists_valid_ && c.lists_valid && c.rebuilds == rebuilds_ &&
                                c.p.size() == p_.size() && c.pairs.size() == pairs_.size() && c.walls.size() == walls_.size();
    if (same_structure) {
        c.p.x = p_.x; c.p.y = p_.y; c.p.vx = p_.vx; c.p.vy = p_.vy; c.p.fx = p_.fx; c.p.fy = p_.fy;
        if (p_.rotation) { c.p.angle = p_.angle; c.p.omega = p_.omega; c.p.torque = p_.torque; }
        if (p_.energy) c.p.dissipated = p_.dissipated;
        c.pairs.hist = pairs_.hist;
        c.walls.hist = walls_.hist; c.walls.side = walls_.side;
    } else {
        c.p = p_; c.pairs = pairs_; c.walls = walls_;
        c.hist_pairs = hist_pairs_; c.hist_walls = hist_walls_;
    }
    c.saved = true;
    c.bodies = bodies_; c.segments = segments_;
    c.time = time_; c.skin = skin_; c.dissipated_removed = dissipated_removed_;
    c.steps = steps_; c.lost = lost_; c.rebuilds = rebuilds_;
    c.lists_valid = lists_valid_; c.forces_valid = forces_valid_;
    if (opt_.effects & effect::bonds) {
        c.bonds = bonds_;
        c.bond_breaks = bond_breaks_.size();
        c.bond_released = bond_released_;
        c.bonds_dropped = bonds_dropped_;
    }
}

void Simulation::restore_checkpoint(const Checkpoint &c) {
    p_ = c.p; pairs_ = c.pairs; walls_ = c.walls; bodies_ = c.bodies; segments_ = c.segments;
    time_ = c.time; skin_ = c.skin; dissipated_removed_ = c.dissipated_removed;
    steps_ = c.steps; lost_ = c.lost; rebuilds_ = c.rebuilds;
    lists_valid_ = c.lists_valid; forces_valid_ = c.forces_valid;
    hist_pairs_ = c.hist_pairs; hist_walls_ = c.hist_walls;
    if (opt_.effects & effect::bonds) {
        bonds_ = c.bonds;
        for (auto &v : bonds_.pending) v.clear();
        bond_breaks_.resize(c.bond_breaks);
        bond_released_ = c.bond_released;
        bonds_dropped_ = c.bonds_dropped;
    }
    id_order_valid_ = false;
}

double Simulation::max_speed() const {
    double v2 = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) v2 = std::max(v2, p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]);
    return std::sqrt(v2);
}

namespace {
// The first k in [lo, hi) with bad(k), or hi: tested 256 at a time by a loop that vectorises (a
// loop that stops at the first hit does not), and only a chunk with a hit is searched again.
template <class Bad> std::size_t first_bad(std::size_t lo, std::size_t hi, Bad &&bad) {
    constexpr std::size_t chunk = 256;
    for (std::size_t c0 = lo; c0 < hi; c0 += chunk) {
        const std::size_t c1 = std::min(hi, c0 + chunk);
        int hits = 0;
#pragma omp simd reduction(+ : hits)
        for (std::size_t k = c0; k < c1; ++k) hits += bad(k) ? 1 : 0;
        if (hits > 0)
            for (std::size_t k = c0; k < c1; ++k)
                if (bad(k)) return k;
    }
    return hi;
}
}  // namespace

// Non-finite state first (it would poison the other measures), then overlaps (pairs, then walls),
// then speeds; within each, the first disc, pair or candidate in row order. The guard runs every
// 100 steps, and on the main thread alone its scans were ~1% of Exp 1's time: each thread scans a
// share of the discs, pairs and wall candidates for the first failure of each kind, and the first
// over the threads is reported, so the report does not depend on the team. The largest speed
// (m/s) comes back in speed_max, the next check's reference.
bool Simulation::check_state(double speed_ref, Instability &f, double &speed_max) const {
    const std::size_t n = p_.size(), npairs = pairs_.size(), nwalls = walls_.size();
    double vlim = opt_.guard_max_speed;
    if (!(vlim > 0)) {
        double vb = 0.0;
        const double H = opt_.domain_max[1] - opt_.domain_min[1], W = opt_.domain_max[0] - opt_.domain_min[0];
        for (const Body &b : bodies_) vb = std::max(vb, std::hypot(b.vx, b.vy) + std::fabs(b.omega) * std::hypot(W, H));
        const double g = std::hypot(opt_.gravity[0], opt_.gravity[1]);
        vlim = 10.0 * (speed_ref + std::sqrt(2.0 * g * H) + vb + 1.0);
    }
    // Squares: std::hypot costs 4-11 ns a call here against ~1 ns.
    const double vlim2 = vlim * vlim, lim = opt_.guard_max_overlap_ratio;
    const double *x = p_.x.data(), *y = p_.y.data(), *vx = p_.vx.data(), *vy = p_.vy.data();
    const double *r = p_.radius.data(), *omega = p_.omega.data();
    const std::uint32_t *pi = pairs_.i.data(), *pj = pairs_.j.data();
    const bool rot = p_.rotation;
    struct First {
        std::size_t bad, pair, wall, fast;
        double v2;
    };
    const int nt = team(static_cast<std::int64_t>(n));
    std::vector<First> first(static_cast<std::size_t>(nt), First{n, npairs, nwalls, n, 0.0});
#pragma omp parallel num_threads(nt)
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()), m = static_cast<std::size_t>(omp_get_num_threads());
        First &mine = first[t];
        const std::size_t lo = n * t / m, hi = n * (t + 1) / m;
        // x - x is 0 for a finite x and NaN otherwise (no -ffast-math here), and vectorises.
        mine.bad = first_bad(lo, hi, [&](std::size_t i) {
            const double z = (x[i] - x[i]) + (y[i] - y[i]) + (vx[i] - vx[i]) + (vy[i] - vy[i]) + (rot ? omega[i] - omega[i] : 0.0);
            return !(z == 0.0);
        });
        if (mine.bad == hi) mine.bad = n;
        // The overlap exceeds lim rmin only if the distance is below R - lim rmin: squares first
        // (with a margin for rounding; no square root or division for the pairs that pass), the
        // exact ratio only for the rest.
        auto overlapping = [&](std::size_t k) {
            const std::uint32_t i = pi[k], j = pj[k];
            const double dx = x[j] - x[i], dy = y[j] - y[i];
            const double d2 = dx * dx + dy * dy, rmin = std::min(r[i], r[j]);
            const double cut = (r[i] + r[j] - lim * rmin) * (1.0 + 1e-9);
            return cut > 0.0 && d2 < cut * cut;
        };
        const std::size_t k_hi = npairs * (t + 1) / m;
        for (std::size_t k = npairs * t / m; k < k_hi; ++k) {
            k = first_bad(k, k_hi, overlapping);
            if (k == k_hi) break;
            const std::uint32_t i = pi[k], j = pj[k];
            const double dx = x[j] - x[i], dy = y[j] - y[i];
            if ((r[i] + r[j] - std::sqrt(dx * dx + dy * dy)) / std::min(r[i], r[j]) > lim) {
                mine.pair = k;
                break;
            }
        }
        const std::size_t w_hi = nwalls * (t + 1) / m;
        for (std::size_t w = nwalls * t / m; w < w_hi; ++w) {
            const std::uint32_t i = walls_.row[w];
            WallGeometry g;
            if (wall_geometry(segments_, walls_.segment[w], x[i], y[i], r[i], walls_.side[w], g) && g.overlap / r[i] > lim) {
                mine.wall = w;
                break;
            }
        }
        double v2max = 0.0;
#pragma omp simd reduction(max : v2max)
        for (std::size_t i = lo; i < hi; ++i) {
            const double v2 = vx[i] * vx[i] + vy[i] * vy[i];
            v2max = v2 > v2max ? v2 : v2max;
        }
        mine.v2 = v2max;
        if (v2max > vlim2) mine.fast = first_bad(lo, hi, [&](std::size_t i) { return vx[i] * vx[i] + vy[i] * vy[i] > vlim2; });
    }
    First all{n, npairs, nwalls, n, 0.0};
    for (const First &e : first) {
        all.bad = std::min(all.bad, e.bad); all.pair = std::min(all.pair, e.pair);
        all.wall = std::min(all.wall, e.wall); all.fast = std::min(all.fast, e.fast);
        all.v2 = std::max(all.v2, e.v2);
    }
    speed_max = std::sqrt(all.v2);
    if (all.bad < n) {
        f.cause = SEDEM_INSTABILITY_NON_FINITE;
        f.disc_id = p_.id[all.bad];
        f.value = NAN;
        f.limit = NAN;
        return false;
    }
    if (all.pair < npairs) {
        const std::uint32_t i = pi[all.pair], j = pj[all.pair];
        const double dx = x[j] - x[i], dy = y[j] - y[i];
        f.cause = SEDEM_INSTABILITY_OVERLAP;
        f.disc_id = std::min(p_.id[i], p_.id[j]);
        f.other_id = std::max(p_.id[i], p_.id[j]);
        f.value = (r[i] + r[j] - std::sqrt(dx * dx + dy * dy)) / std::min(r[i], r[j]);
        f.limit = lim;
        return false;
    }
    if (all.wall < nwalls) {
        const std::uint32_t i = walls_.row[all.wall];
        WallGeometry g;
        wall_geometry(segments_, walls_.segment[all.wall], x[i], y[i], r[i], walls_.side[all.wall], g);
        f.cause = SEDEM_INSTABILITY_OVERLAP;
        f.disc_id = p_.id[i];
        f.value = g.overlap / r[i];
        f.limit = lim;
        return false;
    }
    if (all.fast < n) {
        const std::size_t i = all.fast;
        f.cause = SEDEM_INSTABILITY_SPEED;
        f.disc_id = p_.id[i];
        f.value = std::hypot(vx[i], vy[i]);  // no overflow in the report
        f.limit = vlim;
        return false;
    }
    return true;
}

void Simulation::poll_cancel(double chunk_seconds, std::uint64_t chunk_steps) {
    // The next chunk takes about half the poll interval at the rate of this one.
    const double per_step = chunk_seconds / static_cast<double>(std::max<std::uint64_t>(chunk_steps, 1));
    const double want = per_step > 0 ? 0.5 * cancel_poll_s_ / per_step : 1e6;
    cancel_chunk_ = static_cast<std::uint64_t>(std::clamp(want, 1.0, 1e6));
    cancel_since_ += chunk_seconds;
    if (cancel_since_ < 0.5 * cancel_poll_s_) return;  // a small simulator's chunks are short
    cancel_since_ = 0.0;
    if (cancel_())
        fail(SEDEM_ERR_CANCELLED, "cancelled by the host at step ", steps_, " (t = ", time_, " s)");
}

void Simulation::run(std::uint64_t n, double dt) {
    const std::uint64_t every = opt_.guard_interval_steps;
    if (cancel_ && n > 0 && (every == 0 || p_.size() == 0)) {
        // Unguarded, in chunks between polls of the host's cancel test.
        std::uint64_t done = 0;
        while (done < n) {
            const std::uint64_t chunk = std::min(cancel_chunk_, n - done);
            const auto t0 = std::chrono::steady_clock::now();
            run_unguarded(chunk, dt);
            done += chunk;
            poll_cancel(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), chunk);
        }
        return;
    }
    if (every == 0 || n == 0 || p_.size() == 0) {
        run_unguarded(n, dt);
        return;
    }
    // Check in chunks; keep the state of the last check that passed to go back to.
    Checkpoint good;
    run_unguarded(0, dt);  // lists and forces of the starting state
    Instability found;
    double speed_ref = 0.0;
    if (!check_state(max_speed(), found, speed_ref)) {
        found.restored_step = steps_;
        found.step = steps_;
        found.time = time_;
        instability_ = found;
        fail(SEDEM_ERR_INSTABILITY, "instability guard: the state before stepping already fails the check (",
             found.cause == SEDEM_INSTABILITY_OVERLAP ? "overlap" : found.cause == SEDEM_INSTABILITY_SPEED ? "speed" : "non-finite",
             " at disc ", found.disc_id, ", value ", found.value, ", limit ", found.limit, ")");
    }
    save_checkpoint(good);
    std::uint64_t done = 0;
    while (done < n) {
        // With a cancel test, chunks end at its polls too (a check more often changes no result).
        const std::uint64_t chunk = std::min(cancel_ ? std::min(every, cancel_chunk_) : every, n - done);
        const auto t_chunk = std::chrono::steady_clock::now();
        found = Instability{};
        bool ok = true;
        in_guarded_run_ = true;
        try {
            run_unguarded(chunk, dt);
        } catch (const Error &e) {
            in_guarded_run_ = false;
            if (e.status != SEDEM_ERR_INSTABILITY) throw;
            found = instability_;  // set by rebuild(): a non-finite disc
            ok = false;
        }
        in_guarded_run_ = false;
        double speed_now = 0.0;
        if (ok) ok = check_state(speed_ref, found, speed_now);
        if (!ok) {
            found.step = steps_;
            found.time = time_;
            restore_checkpoint(good);
            found.restored_step = steps_;
            instability_ = found;
            const char *what = found.cause == SEDEM_INSTABILITY_NON_FINITE ? "a non-finite position or velocity"
                               : found.cause == SEDEM_INSTABILITY_OVERLAP ? "an overlap beyond the limit"
                                                                          : "a speed beyond the limit";
            std::ostringstream os;
            os.precision(6);
            os << "instability at step " << found.step << " (t = " << found.time << " s): " << what << " (disc "
               << found.disc_id;
            if (found.other_id != UINT64_MAX) os << " with disc " << found.other_id;
            else if (found.cause == SEDEM_INSTABILITY_OVERLAP) os << " with a boundary";
            if (found.cause == SEDEM_INSTABILITY_OVERLAP) os << ", overlap " << found.value << " of the smaller radius, limit " << found.limit;
            if (found.cause == SEDEM_INSTABILITY_SPEED) os << ", " << found.value << " m/s, limit " << found.limit << " m/s";
            os << "); the simulator is back at step " << found.restored_step
               << ", the last check that passed. Usual causes: a time step too close to the stability limit, "
                  "discs placed overlapping, or boundaries moving too fast";
            throw Error(SEDEM_ERR_INSTABILITY, os.str());
        }
        done += chunk;
        speed_ref = speed_now;
        if (cancel_) poll_cancel(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_chunk).count(), chunk);
        if (done < n) save_checkpoint(good);
    }
}

void Simulation::run_unguarded(std::uint64_t n, double dt) {
    // n = 0 still builds the lists and evaluates the forces of the current state.
    if (p_.size() > 0 && materials_.empty()) fail(SEDEM_ERR_WRONG_ORDER, "no materials");
    if (!lists_valid_) rebuild();
    if (!forces_valid_) {
        force_fn_(*this);
        forces_valid_ = true;
    }
    if (n > 0) step_fn_(*this, n, dt);
    if (opt_.effects & effect::bonds) settle_bonds();
}

void Simulation::step(std::uint64_t n) {
    if (p_.size() == 0) {  // nothing to integrate: time still passes, boundaries still move
        if (n == 0) return;  // nothing to prepare either
        const double dt = dt_explicit_ > 0 ? dt_explicit_ : 0.0;
        if (dt == 0) fail(SEDEM_ERR_WRONG_ORDER, "no discs and no explicit time step: nothing defines a step length");
        run(n, dt);
        return;
    }
    run(n, time_step());
}

void Simulation::step_unchecked(std::uint64_t n, double dt) { run(n, dt); }

void Simulation::advance(double duration) {
    if (!finite(duration) || !(duration > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "advance: duration (s) must be finite and > 0, got ", duration);
    if (p_.size() == 0 && dt_explicit_ == 0) {
        fail(SEDEM_ERR_WRONG_ORDER, "no discs and no explicit time step: nothing defines a step length");
    }
    const double dt = p_.size() > 0 ? time_step() : dt_explicit_;
    const double target = time_ + duration;
    const double full = std::floor(duration / dt);
    if (full >= 1.8e19) fail(SEDEM_ERR_INVALID_ARGUMENT, "advance: ", duration, " s is too many steps of ", dt, " s");
    run(static_cast<std::uint64_t>(full), dt);
    const double rest = target - time_;
    if (rest > 1e-9 * dt) run(1, rest);
    time_ = target;  // land exactly, whatever the rounding of the sum
}

void Simulation::advance_to(double target, bool land) {
    if (!finite(target) || target < time_)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "advance_to: target time (s) must be finite and >= the current time ", time_,
             ", got ", target);
    if (target == time_) return;
    if (p_.size() == 0 && dt_explicit_ == 0) {
        fail(SEDEM_ERR_WRONG_ORDER, "no discs and no explicit time step: nothing defines a step length");
    }
    const double dt = p_.size() > 0 ? time_step() : dt_explicit_;
    if (!((target - time_) / dt < 1.8e19)) fail(SEDEM_ERR_INVALID_ARGUMENT, "advance_to: ", target - time_, " s is too many steps of ", dt, " s");
    // The whole steps, counted as the steps accumulate the clock (time += dt each), so that the
    // decision to take a step depends only on the clock and the target, never on where a
    // previous call stopped.
    std::uint64_t n = 0;
    for (double t = time_; t + dt <= target; t += dt) ++n;
    run(n, dt);
    if (!land) return;
    const double rest = target - time_;
    if (rest > 1e-9 * dt) run(1, rest);
    time_ = target;
}

// ---------------------------------------------------------------------------------------------
Diagnostics Simulation::diagnostics() const {
    if (!lists_valid_ && p_.size() > 0) const_cast<Simulation *>(this)->rebuild();
    Diagnostics d;
    const std::size_t n = p_.size();
    for (std::size_t i = 0; i < n; ++i) {
        d.kinetic += 0.5 * p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]);
        if (p_.rotation) d.kinetic += 0.5 * p_.omega[i] * p_.omega[i] / p_.inv_inertia[i];
        d.gravitational -= p_.mass[i] * (opt_.gravity[0] * p_.x[i] + opt_.gravity[1] * p_.y[i]);
    }
    if (lists_valid_) {  // false only when there are no discs (then the lists may be stale)
        for (std::size_t k = 0; k < pairs_.size(); ++k) {
            const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
            const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i], R = p_.radius[i] + p_.radius[j];
            const double dd = std::sqrt(dx * dx + dy * dy);
            if (dd >= R) continue;
            const ContactParams &cp = table_(p_.material[i], p_.material[j]);
            ++d.contacts;
            d.elastic += elastic_energy_(cp, cp.mu_r, dd > 0 ? p_.radius[i] * p_.radius[j] / dd : 0.0, R - dd,
                                         pairs_.hist.data() + k, pairs_.size());
            d.max_overlap_ratio = std::max(d.max_overlap_ratio, (R - dd) / std::min(p_.radius[i], p_.radius[j]));
        }
        for (std::size_t i = 0; i < n; ++i)
            for (std::uint32_t w = walls_.start[i]; w < walls_.start[i + 1]; ++w) {
                WallGeometry g;
                if (!wall_geometry(segments_, walls_.segment[w], p_.x[i], p_.y[i], p_.radius[i], walls_.side[w], g)) continue;
                const ContactParams &cp = table_(p_.material[i], p_.material[i]);
                ++d.boundary_contacts;
                d.elastic += elastic_energy_(cp, bodies_[segments_.body[walls_.segment[w]]].rolling_friction, p_.radius[i],
                                             g.overlap, walls_.hist.data() + w, walls_.size());
                d.max_overlap_ratio = std::max(d.max_overlap_ratio, g.overlap / p_.radius[i]);
            }
    }
    for (std::size_t k = 0; k < bonds_.size(); ++k) {
        const std::uint32_t i = bonds_.row_a[k], j = bonds_.row_b[k];
        const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i];
        d.elastic += bond::energy(std::sqrt(dx * dx + dy * dy), bonds_.rest[k], bonds_.us[k], bonds_.params(k));
    }
    d.dissipation_tracked = p_.energy;
    if (p_.energy) {
        d.dissipated = dissipated_removed_ + bond_released_;
        for (double v : p_.dissipated) d.dissipated += v;
    } else {
        d.dissipated = NAN;
    }
    d.rebuilds = rebuilds_;
    d.memory_bytes = p_.memory_bytes() + pairs_.memory_bytes() + walls_.memory_bytes() + segments_.memory_bytes() + bonds_.memory_bytes();
    return d;
}

// ---------------------------------------------------------------------------------------------
// Checkpoint and restart. Everything a step reads is stored as it is, the neighbour lists and
// their block layout included: rebuilding them on load would sum forces in another order, and the
// continued run would drift from the one that was saved. Only scratch is left out (per-thread
// slices, zero between passes, sized again for the loading team) with what is derived from the
// stored state (the contact table, the pass's body arrays, the id order).

namespace {
// Several arrays of one type under one group.
template <class T>
void arrays(StateArchive &a, const char *group, std::initializer_list<std::pair<const char *, std::vector<T> *>> l) {
    for (const auto &[name, v] : l) a.array(std::string(group) + name, *v);
}
}  // namespace

void Simulation::walk_options(StateArchive &a, SimulationOptions &o) {
    a.value("options/effects", o.effects);
    a.value("options/threads", o.threads);
    for (int d = 0; d < 2; ++d) {
        const std::string k = std::to_string(d);
        a.value("options/domain_min_" + k, o.domain_min[d]);
        a.value("options/domain_max_" + k, o.domain_max[d]);
        a.value("options/gravity_" + k, o.gravity[d]);
    }
    a.value("options/viscous_damping", o.viscous_damping);
    a.value("options/neighbour_skin", o.neighbour_skin);
    a.value("options/time_step_safety", o.time_step_safety);
    a.value("options/guard_interval_steps", o.guard_interval_steps);
    a.value("options/guard_max_overlap_ratio", o.guard_max_overlap_ratio);
    a.value("options/guard_max_speed", o.guard_max_speed);
}

void Simulation::walk_state(StateArchive &a) {
    a.count("materials/count", materials_);
    a.column("materials/density", materials_, [](Material &m) -> double & { return m.density; });
    a.column("materials/normal_stiffness", materials_, [](Material &m) -> double & { return m.normal_stiffness; });
    a.column("materials/shear_stiffness", materials_, [](Material &m) -> double & { return m.shear_stiffness; });
    a.column("materials/friction", materials_, [](Material &m) -> double & { return m.friction; });
    a.column("materials/normal_damping_ratio", materials_, [](Material &m) -> double & { return m.normal_damping_ratio; });
    a.column("materials/rolling_friction", materials_, [](Material &m) -> double & { return m.rolling_friction; });
    a.column("materials/rolling_damping_ratio", materials_, [](Material &m) -> double & { return m.rolling_damping_ratio; });

    a.count("bodies/count", bodies_);
    a.column("bodies/friction", bodies_, [](Body &b) -> double & { return b.friction; });
    a.column("bodies/rolling_friction", bodies_, [](Body &b) -> double & { return b.rolling_friction; });
    a.column("bodies/vx", bodies_, [](Body &b) -> double & { return b.vx; });
    a.column("bodies/vy", bodies_, [](Body &b) -> double & { return b.vy; });
    a.column("bodies/omega", bodies_, [](Body &b) -> double & { return b.omega; });
    a.column("bodies/angle", bodies_, [](Body &b) -> double & { return b.angle; });
    a.column("bodies/pivot_x", bodies_, [](Body &b) -> double & { return b.pivot_x; });
    a.column("bodies/pivot_y", bodies_, [](Body &b) -> double & { return b.pivot_y; });
    a.column("bodies/pivot_ref_x", bodies_, [](Body &b) -> double & { return b.pivot_ref_x; });
    a.column("bodies/pivot_ref_y", bodies_, [](Body &b) -> double & { return b.pivot_ref_y; });

    Segments &s = segments_;
    arrays<double>(a, "segments/", {{"ax", &s.ax}, {"ay", &s.ay}, {"bx", &s.bx}, {"by", &s.by}, {"ref_ax", &s.ref_ax},
                           {"ref_ay", &s.ref_ay}, {"ref_bx", &s.ref_bx}, {"ref_by", &s.ref_by}, {"radius", &s.radius},
                           {"has_prev", &s.has_prev}, {"has_next", &s.has_next}, {"inv_len2", &s.inv_len2},
                           {"inv_len", &s.inv_len}, {"ax_built", &s.ax_built}, {"ay_built", &s.ay_built},
                           {"bx_built", &s.bx_built}, {"by_built", &s.by_built}});
    a.array("segments/body", s.body);
    a.array("segments/prev", s.prev);
    a.array("segments/next", s.next);
    a.array("segments/pred", s.pred);

    ParticleStore &p = p_;
    arrays<double>(a, "particles/", {{"x", &p.x}, {"y", &p.y}, {"vx", &p.vx}, {"vy", &p.vy}, {"fx", &p.fx}, {"fy", &p.fy},
                           {"radius", &p.radius}, {"inv_mass", &p.inv_mass}, {"mass", &p.mass}, {"created", &p.created},
                           {"x_built", &p.x_built}, {"y_built", &p.y_built}, {"angle", &p.angle}, {"omega", &p.omega},
                           {"torque", &p.torque}, {"inv_inertia", &p.inv_inertia}, {"dissipated", &p.dissipated}});
    a.array("particles/id", p.id);
    a.array("particles/material", p.material);

    PairList &q = pairs_;
    arrays<std::uint32_t>(a, "pairs/", {{"block_start", &q.block_start}, {"i", &q.i}, {"j", &q.j}, {"start", &q.start},
                           {"block_cross", &q.block_cross}, {"late_rows", &q.late_rows}, {"late_start", &q.late_start},
                           {"late_pair", &q.late_pair}, {"block_late", &q.block_late}});
    arrays<double>(a, "pairs/", {{"hist", &q.hist}, {"late_acc", &q.late_acc}, {"late_acc_t", &q.late_acc_t},
                           {"cross_f", &q.cross_f}, {"cross_tj", &q.cross_tj}});
    a.value("pairs/max_block_rows", q.max_block_rows);
    a.value("pairs/history_size", q.history_size);
    a.value("pairs/scratch_stride", q.scratch_stride);
    a.value("pairs/scratch_acc", q.scratch_acc);

    WallList &w = walls_;
    a.array("walls/start", w.start);
    a.array("walls/segment", w.segment);
    a.array("walls/row", w.row);
    a.array("walls/hist", w.hist);
    a.array("walls/side", w.side);
    a.value("walls/history_size", w.history_size);

    BondStore &b = bonds_;
    a.array("bonds/id_a", b.id_a);
    a.array("bonds/id_b", b.id_b);
    arrays<double>(a, "bonds/", {{"kn", &b.kn}, {"ks", &b.ks}, {"tensile", &b.tensile}, {"shear", &b.shear},
                           {"rest", &b.rest}, {"us", &b.us}, {"created", &b.created}, {"f", &b.f}, {"fs", &b.fs}});
    a.array("bonds/state", b.state);
    arrays<std::uint32_t>(a, "bonds/", {{"row_a", &b.row_a}, {"row_b", &b.row_b}, {"row_start", &b.row_start},
                           {"row_entry", &b.row_entry}, {"by_id", &b.by_id}});
    a.value("bonds/kn_max", b.kn_max);
    a.value("bonds/ks_max", b.ks_max);
    a.value("bonds/released", bond_released_);
    a.value("bonds/dropped", bonds_dropped_);
    auto &br = bond_breaks_;
    a.count("bond_breaks/count", br);
    a.column("bond_breaks/a", br, [](BondBreak &e) -> std::uint64_t & { return e.a; });
    a.column("bond_breaks/b", br, [](BondBreak &e) -> std::uint64_t & { return e.b; });
    a.column("bond_breaks/time", br, [](BondBreak &e) -> double & { return e.time; });
    a.column("bond_breaks/x", br, [](BondBreak &e) -> double & { return e.x; });
    a.column("bond_breaks/y", br, [](BondBreak &e) -> double & { return e.y; });
    a.column("bond_breaks/force", br, [](BondBreak &e) -> double & { return e.force; });
    a.column("bond_breaks/energy", br, [](BondBreak &e) -> double & { return e.energy; });
    a.column("bond_breaks/mode", br, [](BondBreak &e) -> std::uint8_t & { return e.mode; });

    a.count("carried_history/pairs/count", hist_pairs_);
    a.column("carried_history/pairs/a", hist_pairs_, [](PairHistory &e) -> std::uint64_t & { return e.a; });
    a.column("carried_history/pairs/b", hist_pairs_, [](PairHistory &e) -> std::uint64_t & { return e.b; });
    a.column("carried_history/pairs/h", hist_pairs_, [](PairHistory &e) -> ContactHistory & { return e.h; });
    a.count("carried_history/walls/count", hist_walls_);
    a.column("carried_history/walls/id", hist_walls_, [](WallHistory &e) -> std::uint64_t & { return e.id; });
    a.column("carried_history/walls/segment", hist_walls_, [](WallHistory &e) -> std::uint32_t & { return e.seg; });
    a.column("carried_history/walls/h", hist_walls_, [](WallHistory &e) -> ContactHistory & { return e.h; });
    a.column("carried_history/walls/side", hist_walls_, [](WallHistory &e) -> std::int8_t & { return e.side; });

    a.value("time/model_time_s", time_);
    a.value("time/steps", steps_);
    a.value("time/explicit_time_step_s", dt_explicit_);
    a.value("lists/skin_m", skin_);
    a.value("lists/valid", lists_valid_);
    a.value("lists/forces_valid", forces_valid_);
    a.value("counters/next_id", next_id_);
    a.value("counters/lost", lost_);
    a.value("counters/rebuilds", rebuilds_);
    a.value("counters/blocks_taken_over", blocks_taken_over_);
    a.value("counters/dissipated_removed", dissipated_removed_);
    a.value("instability/cause", instability_.cause);
    a.value("instability/step", instability_.step);
    a.value("instability/disc_id", instability_.disc_id);
    a.value("instability/other_id", instability_.other_id);
    a.value("instability/restored_step", instability_.restored_step);
    a.value("instability/time", instability_.time);
    a.value("instability/value", instability_.value);
    a.value("instability/limit", instability_.limit);
}

void Simulation::save_state(StateArchive &a) const {
    SimulationOptions o = opt_;
    walk_options(a, o);
    const_cast<Simulation *>(this)->walk_state(a);  // the walk only reads while saving
}

std::unique_ptr<Simulation> Simulation::load_state(StateArchive &a, int threads) {
    SimulationOptions o;
    walk_options(a, o);
    if (threads >= 0) o.threads = threads;
    auto s = std::make_unique<Simulation>(o);
    s->restore_state(a);
    return s;
}

void Simulation::restore_state(StateArchive &a) {
    SimulationOptions o;
    walk_options(a, o);
    if (o.effects != opt_.effects)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: the saved simulator has effects 0x", std::hex, o.effects,
             ", this one 0x", opt_.effects);
    const int threads = threads_;
    walk_state(a);
    auto bad = [](const char *what) { fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: inconsistent state (", what, ")"); };
    const std::size_t n = p_.size();
    const bool rot = (opt_.effects & effect::rotation) != 0, energy = (opt_.effects & effect::energy_tracking) != 0;
    for (const auto *v : {&p_.y, &p_.vx, &p_.vy, &p_.fx, &p_.fy, &p_.radius, &p_.inv_mass, &p_.mass, &p_.created,
                          &p_.x_built, &p_.y_built})
        if (v->size() != n) bad("particle arrays of different lengths");
    if (p_.id.size() != n || p_.material.size() != n) bad("particle arrays of different lengths");
    for (const auto *v : {&p_.angle, &p_.omega, &p_.torque, &p_.inv_inertia})
        if (v->size() != (rot ? n : 0)) bad("rotation arrays");
    if (p_.dissipated.size() != (energy ? n : 0)) bad("energy arrays");
    for (std::int32_t m : p_.material)
        if (m < 0 || static_cast<std::size_t>(m) >= materials_.size()) bad("a disc's material");
    const std::size_t ns = segments_.size();
    for (std::int32_t bd : segments_.body)
        if (bd < 0 || static_cast<std::size_t>(bd) >= bodies_.size()) bad("a segment's body");
    if (segments_.body.size() != ns || segments_.pred.size() != ns) bad("segment arrays of different lengths");
    if (pairs_.j.size() != pairs_.size() || pairs_.hist.size() != pairs_.size() * pairs_.history_size ||
        pairs_.history_size != contact_history_size(opt_.effects))
        bad("pair list");
    if (walls_.hist.size() != walls_.size() * walls_.history_size || walls_.side.size() != walls_.size() ||
        walls_.history_size != contact_history_size(opt_.effects))
        bad("wall list");
    const std::size_t nb = bonds_.size();
    for (const auto *v : {&bonds_.kn, &bonds_.ks, &bonds_.tensile, &bonds_.shear, &bonds_.rest, &bonds_.us, &bonds_.created})
        if (v->size() != nb) bad("bond arrays of different lengths");
    if (bonds_.id_b.size() != nb || bonds_.state.size() != nb || bonds_.row_a.size() != nb || bonds_.row_b.size() != nb ||
        bonds_.by_id.size() != nb)
        bad("bond arrays of different lengths");
    if (lists_valid_) {
        for (std::size_t k = 0; k < nb; ++k)
            if (bonds_.row_a[k] >= n || bonds_.row_b[k] >= n) bad("a bond's rows");
        if (pairs_.start.size() != n + 1 || walls_.start.size() != n + 1) bad("list starts");
        for (std::size_t k = 0; k < pairs_.size(); ++k)
            if (pairs_.i[k] >= n || pairs_.j[k] >= n) bad("a pair's rows");
        for (std::size_t k = 0; k < walls_.size(); ++k)
            if (walls_.segment[k] >= ns || walls_.row[k] >= n) bad("a wall candidate");
    }
    threads_ = threads;
    segments_.pose_cos.clear();
    segments_.pose_sin.clear();
    table_.rebuild(materials_);
    pairs_.scratch.assign(pairs_.scratch_stride * static_cast<std::size_t>(std::max(threads_, 1)), 0.0);
    bonds_.pending.assign((opt_.effects & effect::bonds) ? static_cast<std::size_t>(threads_) : 0, {});
    in_guarded_run_ = false;
    id_order_valid_ = false;
}

}  // namespace sedem
