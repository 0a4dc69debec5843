// DeltaRun: packages, settle pauses, fault and tilt schedules, sea level, outputs.
#include "delta/delta_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "analysis/strain.hpp"
#include "analysis/surface.hpp"
#include "boundaries/elements.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "deposition/packages.hpp"
#include "io/state_file.hpp"
#include "scene/scene_check.hpp"
#include "scene/scene_yaml.hpp"
#include <ctime>

namespace sedem::delta {

namespace {
constexpr double kEps = 1e-9;  // ka: times closer than this are the same event

}  // namespace

deposition::RadiusSampler radius_sampler(const scene::RadiusSpec &r) {
    if (!(r.min > 0) || !(r.max >= r.min)) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: supply.radius needs 0 < min <= max");
    if (r.distribution == "uniform") return deposition::RadiusSampler::uniform(r.min, r.max);
    if (r.distribution == "truncated_exponential") {
        if (!(r.mean > r.min && r.mean < 0.5 * (r.min + r.max)))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: supply.radius.mean_m must lie between min_m and (min_m + max_m)/2, got ", r.mean);
        return deposition::RadiusSampler::truncated_exponential(r.min, r.max, r.mean);
    }
    if (r.distribution == "discrete") {
        if (r.radii.empty() || r.radii.size() != r.weights.size())
            fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: supply.radius discrete needs radii_m and weights of equal length");
        return deposition::RadiusSampler::discrete(r.radii, r.weights);
    }
    fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: unknown radius distribution '", r.distribution, "'");
}

DeltaRun::DeltaRun(const scene::SceneSpec &spec) : spec_(spec), radius_(radius_sampler(spec.supply.radius)), rng_(spec.seed) {
    const auto &sp = spec_;
    if (!(sp.time.model_seconds_per_ka > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: time.model_seconds_per_ka must be > 0");
    if (!(sp.supply.package_interval_ka > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: supply.package_interval_ka must be > 0");
    if (!(sp.time.packet_ka > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: time.packet_ka must be > 0");
    SimulationOptions o;
    o.effects = scene::effect_mask(sp);
    if (!(o.effects & effect::bonds)) {
        for (const auto &m : sp.materials)
            if (m.cohesive) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: material '", m.name, "' has a bond but the bonds effect is off");
        if (sp.lithification.enabled) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: lithification needs the bonds effect");
    }
    if (sp.fault.enabled || sp.tilt.enabled) o.effects |= effect::body_motion;
    o.threads = sp.threads;
    for (int d = 0; d < 2; ++d) {
        o.domain_min[d] = sp.domain_min[d];
        o.domain_max[d] = sp.domain_max[d];
        o.gravity[d] = sp.gravity[d];
    }
    o.viscous_damping = sp.viscous_damping;
    o.neighbour_skin = sp.neighbour_skin_m;
    o.time_step_safety = sp.time.time_step_safety;
    sim_ = std::make_unique<Simulation>(o);

    int supply_material = -1;
    double density_min = INFINITY;  // of the materials the supply delivers
    auto supplied = [&sp](const std::string &name) {
        if (name == sp.supply.material) return true;
        for (const auto &w : sp.supply.material_windows)
            if (w.material == name) return true;
        return false;
    };
    for (const auto &m : sp.materials) {
        Material mm;
        mm.density = m.density;
        mm.normal_stiffness = m.normal_stiffness;
        mm.shear_stiffness = m.shear_stiffness;
        mm.friction = m.friction;
        mm.normal_damping_ratio = m.normal_damping_ratio;
        mm.rolling_friction = m.rolling_friction;
        mm.rolling_damping_ratio = m.rolling_damping_ratio;
        const int id = sim_->add_material(mm);
        if (m.name == sp.supply.material) supply_material = id;
        if (supplied(m.name)) density_min = std::min(density_min, m.density);
    }
    if (supply_material < 0) fail(SEDEM_ERR_UNKNOWN_ID, "scene: supply.material '", sp.supply.material, "' is not a material");
    material_ = supply_material;

    for (const auto &b : sp.bodies) {
        const int id = sim_->add_body(b.friction);
        if (b.rolling_friction > 0) sim_->set_body_rolling_friction(id, b.rolling_friction);
        body_ids_.push_back(id);
        body_names_.push_back(b.name);
        for (std::size_t k = 0; k < b.polylines.size(); ++k) {
            std::vector<double> xy;
            for (const auto &pt : b.polylines[k]) { xy.push_back(pt[0]); xy.push_back(pt[1]); }
            const bool closed = k < b.closed.size() && b.closed[k];
            const std::size_t before = sim_->segments().size();
            if (b.element_radius_m > 0) {
                const std::vector<double> c = element_centres(b.polylines[k], closed, b.element_radius_m);
                const std::vector<double> radii(c.size() / 2, b.element_radius_m);
                sim_->add_elements(id, c.data(), radii.data(), radii.size());
            } else {
                sim_->add_polyline(id, xy.data(), b.polylines[k].size(), closed);
            }
            for (std::size_t s = before; s < sim_->segments().size(); ++s) segment_body_.push_back(id);
        }
        if (sp.fault.enabled && b.name == sp.fault.hanging_wall) fault_body_ = id;
        if (sp.tilt.enabled && b.name == sp.tilt.body) tilt_body_ = id;
    }
    // Fix the time step from the smallest disc the supply can deliver, so the run has a step
    // before the first package and keeps it as discs arrive.
    const double m_min = density_min * M_PI * radius_.min() * radius_.min();
    sim_->set_time_step(sim_->time_step_for_mass(m_min));
    if (sp.fault.enabled && fault_body_ < 0) fail(SEDEM_ERR_UNKNOWN_ID, "scene: fault.hanging_wall '", sp.fault.hanging_wall, "' is not a body");
    if (sp.tilt.enabled && tilt_body_ < 0) fail(SEDEM_ERR_UNKNOWN_ID, "scene: tilt.body '", sp.tilt.body, "' is not a body");
    if (fault_body_ >= 0 && fault_body_ == tilt_body_) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: one body cannot both slip on the fault and tilt");
    if (sp.fault.enabled) {
        if (sp.fault.slip_rate.empty() || sp.fault.slip_rate.front().from_ka != 0.0)
            fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: fault.slip_rate must start at from_ka 0");
        if (!(sp.fault.dip_deg > 0 && sp.fault.dip_deg < 90)) fail(SEDEM_ERR_INVALID_ARGUMENT, "scene: fault.dip_deg must be in (0, 90)");
    }
    strain_tracking_ = scene::has_strain_tracking(sp);
    if (scene::has_cumulative_strain(sp)) cumulative_.emplace();
    analysis_ = analysis_settings(sp);
}

AnalysisSettings analysis_settings(const scene::SceneSpec &spec) {
    const deposition::RadiusSampler radius = radius_sampler(spec.supply.radius);
    const auto &an = spec.analysis;
    AnalysisSettings a;
    a.neighbour_radius_m = an.strain_neighbour_radius_m > 0 ? an.strain_neighbour_radius_m : 4.0 * radius.mean();
    a.profile_spacing_m = an.profile_spacing_m > 0 ? an.profile_spacing_m : radius.min();
    a.front.direction = spec.supply.direction >= 0 ? 1 : -1;
    a.front.window_m = an.front_window_m > 0 ? an.front_window_m : 6.0 * radius.mean();
    a.front.brink_slope_deg = an.brink_slope_deg;
    a.front.toe_slope_deg = an.toe_slope_deg;
    a.front.foreset_low_fraction = an.foreset_fractions[0];
    a.front.foreset_high_fraction = an.foreset_fractions[1];
    // Disc-scale roughness is not a front: bridge the gaps between discs (one mean diameter) and
    // require a front to drop at least two mean diameters.
    a.front.gap_fill_m = 2.0 * radius.mean();
    a.front.min_front_height_m = 4.0 * radius.mean();
    a.failure.direction = a.front.direction;
    return a;
}

namespace {
// A snapshot's disc centres as the x z pairs the analysis functions take.
std::vector<double> disc_centres(const io::SnapshotData &s) {
    std::vector<double> xz(2 * s.id.size());
    for (std::size_t i = 0; i < s.id.size(); ++i) { xz[2 * i] = s.x[i]; xz[2 * i + 1] = s.z[i]; }
    return xz;
}
}  // namespace

void add_failure(const AnalysisSettings &a, io::SnapshotData &s) {
    if (!s.strain || !s.profile || !s.front) return;
    const std::size_t n = s.id.size();
    const std::vector<double> xz = disc_centres(s);
    analysis::FailureInput in;
    in.n_discs = n;
    in.disc_xz = xz.data();
    in.radii = s.radius.data();
    in.shear_strain = s.strain->max_shear.data();
    in.n_profile = s.profile->x.size();
    in.profile_x = s.profile->x.data();
    in.profile_z = s.profile->z.data();
    const bool front = (s.front->flags & analysis::front_flag::brink) && (s.front->flags & analysis::front_flag::toe);
    in.brink_x_m = front ? s.front->brink_x_m : NAN;
    in.toe_x_m = front ? s.front->toe_x_m : NAN;
    in.front_height_m = front ? s.front->front_height_m : NAN;
    const analysis::Failure f = analysis::measure_failure_depth(in, a.failure);
    io::SnapshotData::Failure out;
    out.flags = static_cast<std::int32_t>(f.flags);
    out.band_strain = a.failure.band_strain;
    out.depth_m = f.depth_m;
    out.depth_fraction = f.depth_fraction;
    out.deepest_x_m = f.deepest_x_m;
    out.deepest_z_m = f.deepest_z_m;
    out.band_x_min_m = f.band_x_min_m;
    out.band_x_max_m = f.band_x_max_m;
    out.band_discs = static_cast<std::int64_t>(f.band_discs);
    out.bands = static_cast<std::int64_t>(f.bands);
    out.localised_discs = static_cast<std::int64_t>(f.localised_discs);
    s.failure = out;
}

void add_profile_and_front(const AnalysisSettings &a, io::SnapshotData &s) {
    const std::size_t n = s.id.size(), m = s.segment_body.size();
    io::SnapshotData::Profile prof;
    if (m > 0) {
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t k = 0; k < m; ++k) {
            lo = std::min({lo, s.segments[4 * k], s.segments[4 * k + 2]});
            hi = std::max({hi, s.segments[4 * k], s.segments[4 * k + 2]});
        }
        for (double x = lo + 0.5 * a.profile_spacing_m; x < hi; x += a.profile_spacing_m) prof.x.push_back(x);
    }
    const std::vector<double> xz = disc_centres(s);
    analysis::SurfaceInput in;
    in.n_discs = n;
    in.disc_xz = xz.data();
    in.radii = s.radius.data();
    in.n_segments = m;
    in.segments = s.segments.data();
    in.segment_radii = s.segment_radius.empty() ? nullptr : s.segment_radius.data();
    prof.z.resize(prof.x.size());
    analysis::surface_profile(in, prof.x.size(), prof.x.data(), prof.z.data());

    analysis::FrontOptions o = a.front;
    o.sea_level_m = s.sea_level_m;
    // The front is measured on the profile up to the seaward end of the deposit (plus half a
    // window): beyond it lies bare basement, which on a tilted floor (Exp 2, 3) is steeper than the
    // toe slope and would carry the "toe" down to the far wall.
    std::vector<double> fx, fz;
    {
        const int dir = o.direction;
        double end = -INFINITY;
        for (std::size_t i = 0; i < n; ++i) end = std::max(end, dir * s.x[i] + s.radius[i]);
        for (std::size_t k = 0; k < prof.x.size(); ++k)
            if (n == 0 || dir * prof.x[k] <= end + 0.5 * o.window_m) {
                fx.push_back(prof.x[k]);
                fz.push_back(prof.z[k]);
            }
    }
    io::SnapshotData::Front out;
    if (fx.size() >= 2) {
        const analysis::Front f = analysis::measure_front(fx.size(), fx.data(), fz.data(), o);
        out.flags = static_cast<std::int32_t>(f.flags);
        out.shoreline_x_m = f.shoreline_x_m;
        out.brink_x_m = f.brink_x_m;
        out.brink_z_m = f.brink_z_m;
        out.toe_x_m = f.toe_x_m;
        out.toe_z_m = f.toe_z_m;
        out.foreset_dip_deg = f.foreset_dip_deg;
        out.foreset_fit_rms_m = f.foreset_fit_rms_m;
        out.front_height_m = f.front_height_m;
    } else {
        out.shoreline_x_m = out.brink_x_m = out.brink_z_m = out.toe_x_m = out.toe_z_m = NAN;
        out.foreset_dip_deg = out.foreset_fit_rms_m = out.front_height_m = NAN;
    }
    s.profile = std::move(prof);
    s.front = out;
}

void DeltaRun::capture_strain_reference() {
    const double w = spec_.analysis.strain_window_ka;
    for (double o : spec_.time.output_ka) {
        if (std::fabs(o - w - t_ka_) > kEps) continue;
        if (std::any_of(references_.begin(), references_.end(), [&](const Reference &r) { return std::fabs(r.output_ka - o) <= kEps; }))
            continue;
        Reference r{o, {}, {}};
        copy_state(r.ids, r.xz);
        references_.push_back(std::move(r));
    }
}

void DeltaRun::copy_state(std::vector<std::uint64_t> &ids, std::vector<double> &xz) const {
    const ParticleStore &p = sim_->particles();
    ids.clear();
    xz.clear();
    ids.reserve(p.size());
    xz.reserve(2 * p.size());
    for (std::uint32_t row : sim_->id_order()) {
        ids.push_back(p.id[row]);
        xz.push_back(p.x[row]);
        xz.push_back(p.y[row]);
    }
}

void DeltaRun::update_cumulative_strain() {
    std::vector<std::uint64_t> ids;
    std::vector<double> xz;
    copy_state(ids, xz);
    analysis::StrainOptions so;
    so.neighbour_radius_m = analysis_.neighbour_radius_m;
    so.min_neighbours = spec_.analysis.strain_min_neighbours;
    cumulative_->update({ids.size(), ids.data(), xz.data()}, so);
}

double DeltaRun::sea_level_at(double t_ka) const {
    if (sea_level_held_) return sea_level_held_m_;
    return spec_.sea_level.initial + spec_.sea_level.rate * t_ka;
}

void DeltaRun::set_sea_level(double z) {
    if (!std::isfinite(z)) fail(SEDEM_ERR_INVALID_ARGUMENT, "sea level (m) must be finite, got ", z);
    sea_level_held_ = true;
    sea_level_held_m_ = z;
}

void DeltaRun::set_supply_rate(double a) {
    if (!std::isfinite(a) || a < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "supply rate (m^2 of disc area per ka) must be finite and >= 0, got ", a);
    spec_.supply.area_per_ka = a;
    supply_held_ = true;
}

void DeltaRun::set_slip_rate(double r) {
    if (fault_body_ < 0) fail(SEDEM_ERR_WRONG_ORDER, "the scene has no fault: no slip rate to set");
    if (!std::isfinite(r) || r < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "slip rate (m/ka along dip) must be finite and >= 0, got ", r);
    auto &pieces = spec_.fault.slip_rate;
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [&](const scene::RatePiece &p) { return p.from_ka >= t_ka_ - kEps; }),
                 pieces.end());
    pieces.push_back({pieces.empty() ? 0.0 : t_ka_, r});
}

void DeltaRun::set_tilt_rate(double r) {
    if (tilt_body_ < 0) fail(SEDEM_ERR_WRONG_ORDER, "the scene has no tilt: no tilt rate to set");
    if (!std::isfinite(r)) fail(SEDEM_ERR_INVALID_ARGUMENT, "tilt rate (degrees/ka) must be finite, got ", r);
    spec_.tilt.rate_deg_per_ka = r;
}

double DeltaRun::slip_rate_at(double t_ka) const {
    double rate = 0.0;
    for (const auto &p : spec_.fault.slip_rate)
        if (p.from_ka <= t_ka + kEps) rate = p.rate;
    return rate;
}

void DeltaRun::set_motion(bool moving, double t_ka) {
    const double spk = spec_.time.model_seconds_per_ka;
    if (fault_body_ >= 0) {
        const double th = spec_.fault.dip_deg * M_PI / 180.0;
        const double v = moving ? slip_rate_at(t_ka) / spk : 0.0;  // m per model second, down dip
        const Body &b = sim_->body(fault_body_);
        sim_->set_body_motion(fault_body_, v * spec_.fault.dip_direction * std::cos(th), -v * std::sin(th), 0.0,
                              b.pivot_x, b.pivot_y);
    }
    if (tilt_body_ >= 0) {
        // + rate tilts the +x side down: clockwise, negative omega; the hinge stays put.
        const double omega = moving ? -spec_.tilt.rate_deg_per_ka * M_PI / 180.0 / spk : 0.0;
        sim_->set_body_motion(tilt_body_, 0.0, 0.0, omega, spec_.tilt.hinge[0], spec_.tilt.hinge[1]);
    }
}

void DeltaRun::advance_motion(double from_ka, double to_ka, bool land) {
    if (to_ka - from_ka <= kEps) return;
    settling_ = false;
    set_motion(true, from_ka);  // the caller stops at every rate change, so the rate is constant here
    sim_->advance_to(std::max(sim_->time(), model_time_at(to_ka)), land);
}

namespace {
bond::Params bond_params(const scene::BondSpec &b) {
    return {b.normal_stiffness, b.shear_stiffness, b.tensile_strength, b.shear_strength};
}
}  // namespace

void DeltaRun::bond_after_settle() {
    const ParticleStore &p = sim_->particles();
    const int mat = last_package_ids_.empty() ? -1 : package_material(packages_.back().time_ka);
    if (mat >= 0 && spec_.materials[static_cast<std::size_t>(mat)].cohesive) {
        std::vector<std::uint64_t> pkg = last_package_ids_;
        std::sort(pkg.begin(), pkg.end());
        sim_->bond_touching_where(
            [&](std::uint32_t row) { return std::binary_search(pkg.begin(), pkg.end(), p.id[row]); },
            [&](std::uint32_t row) { return p.material[row] == mat; },
            spec_.materials[static_cast<std::size_t>(mat)].bond.max_gap_m,
            bond_params(spec_.materials[static_cast<std::size_t>(mat)].bond));
    }
    const scene::LithificationSpec &lith = spec_.lithification;
    if (!lith.enabled || p.size() == 0) return;
    std::vector<double> depth;  // burial depth per row: the surface above the disc's centre
    if (lith.burial_depth_m > 0) {
        depth.resize(p.size());
        surface_of(*sim_, p.size(), p.x.data(), depth.data());
        for (std::size_t i = 0; i < p.size(); ++i) depth[i] -= p.y[i];
    }
    std::vector<char> fresh(p.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::uint64_t id = p.id[i];
        if (lithified_.size() <= id) lithified_.resize(id + 1, 0);
        if (lithified_[id]) continue;
        const double born = id < records_.size() ? records_[id].deposition_time_ka : NAN;
        const bool old = lith.age_ka > 0 && std::isfinite(born) && t_ka_ - born >= lith.age_ka - kEps;
        const bool deep = lith.burial_depth_m > 0 && depth[i] >= lith.burial_depth_m;
        if (old || deep) fresh[i] = any = 1;
    }
    if (!any) return;
    // Rows before bonding (bond_touching_where may rebuild, which reorders rows): by id.
    std::vector<std::uint64_t> fresh_ids;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (fresh[i]) {
            fresh_ids.push_back(p.id[i]);
            lithified_[p.id[i]] = 1;
        }
    std::sort(fresh_ids.begin(), fresh_ids.end());
    sim_->bond_touching_where(
        [&](std::uint32_t row) { return std::binary_search(fresh_ids.begin(), fresh_ids.end(), p.id[row]); },
        [&](std::uint32_t row) { return p.id[row] < lithified_.size() && lithified_[p.id[row]] != 0; },
        lith.bond.max_gap_m, bond_params(lith.bond));
}

void surface_of(const Simulation &sim, std::size_t n, const double *x, double *z) {
    const ParticleStore &p = sim.particles();
    const Segments &s = sim.segments();
    std::vector<double> xz(2 * p.size()), segs(4 * s.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
        xz[2 * k] = p.x[k];
        xz[2 * k + 1] = p.y[k];
    }
    for (std::size_t k = 0; k < s.size(); ++k) {
        segs[4 * k] = s.ax[k]; segs[4 * k + 1] = s.ay[k];
        segs[4 * k + 2] = s.bx[k]; segs[4 * k + 3] = s.by[k];
    }
    analysis::SurfaceInput in;
    in.n_discs = p.size();
    in.disc_xz = xz.data();
    in.radii = p.radius.data();
    in.n_segments = s.size();
    in.segments = segs.data();
    in.segment_radii = s.radius.data();
    analysis::surface_profile(in, n, x, z);
}

int DeltaRun::package_material(double t_ka) const {
    // The scene's materials were added in order to a new simulator, so material m has id m.
    const std::string &name = spec_.supply.material_at(t_ka);
    for (std::size_t m = 0; m < spec_.materials.size(); ++m)
        if (spec_.materials[m].name == name) return static_cast<int>(m);
    fail(SEDEM_ERR_UNKNOWN_ID, "scene: material '", name, "' of the supply is not a material");
}

void DeltaRun::place_package(int k) {
    last_package_ids_.clear();
    const double t = k * spec_.supply.package_interval_ka;
    const double sl = sea_level_at(t);
    const int dir = spec_.supply.direction >= 0 ? 1 : -1;
    deposition::PackageRequest req;
    const double supplied = spec_.supply.area_per_ka * spec_.supply.package_interval_ka;
    req.area = supplied + debt_;
    if (!(req.area > 0)) {
        // Nothing to place (a host set the supply to 0, or the last package's overshoot covers
        // this one): the overshoot carries on to later packages.
        debt_ = req.area;
        supplied_ += supplied;
        packages_.push_back({k, t, sl, NAN, req.area, 0.0, 0, true, supplied, 0.0});
        return;
    }
    req.radius = radius_;
    req.sea_level = sl;
    req.direction = dir;
    req.wave_base_rule = spec_.supply.placement == "wave_base";
    req.wave_base = spec_.supply.wave_base;
    req.x0 = spec_.supply.x_range[0];
    req.x1 = spec_.supply.x_range[1];
    const deposition::PackageOutcome out = deposition::add_package(*sim_, req, package_material(t), rng_);
    const deposition::PackageResult &res = out.result;
    const double shore = out.shoreline_x;
    const std::vector<std::uint64_t> &ids = out.ids;
    last_package_ids_ = ids;
    for (std::size_t q = 0; q < ids.size(); ++q) {
        if (records_.size() <= ids[q]) records_.resize(ids[q] + 1, DiscRecord{NAN, -1, -1, NAN, NAN});
        records_[ids[q]] = {t, k, static_cast<std::int32_t>(std::floor(t / spec_.time.packet_ka + kEps)),
                            sl - res.placed[q].z, (res.placed[q].x - shore) * dir};
    }
    supplied_ += supplied;
    placed_ += res.area_placed;
    if (res.complete) {
        debt_ = req.area - res.area_placed;  // <= 0: the last disc's overshoot is taken from the next package
    } else {
        unplaced_ += req.area - res.area_placed;
        debt_ = 0.0;
    }
    packages_.push_back({k, t, sl, shore, req.area, res.area_placed, res.placed.size(), res.complete, supplied,
                         res.complete ? 0.0 : req.area - res.area_placed});
}

void DeltaRun::finish_settle() {
    set_motion(false, t_ka_);
    if (settle_end_s_ > sim_->time()) sim_->advance_to(settle_end_s_, true);
    settle_end_s_ = NAN;
    base_model_s_ = sim_->time();
    base_ka_ = t_ka_;
    if (sim_->effects() & effect::bonds) bond_after_settle();
    if (cumulative_) update_cumulative_strain();
}

void DeltaRun::run_until(double t_end, const std::function<void(double)> &on_output) {
    const double duration = spec_.time.duration_ka;
    if (!(t_end <= duration + kEps)) fail(SEDEM_ERR_INVALID_ARGUMENT, "run_until: ", t_end, " ka is beyond the duration ", duration, " ka");
    const double interval = spec_.supply.package_interval_ka;
    auto output_due = [&](double t) {
        for (double o : spec_.time.output_ka)
            if (std::fabs(o - t) <= kEps &&
                std::none_of(outputs_done_.begin(), outputs_done_.end(), [&](double d) { return std::fabs(d - o) <= kEps; })) {
                outputs_done_.push_back(o);
                if (on_output) on_output(o);
                break_mark_ = sim_->bond_breaks().size();  // the next output lists the breaks after this one
            }
    };
    const double window = spec_.analysis.strain_window_ka;
    while (true) {
        if (!std::isnan(settle_end_s_)) {  // a settle pause a cancelled call left unfinished
            finish_settle();
            continue;
        }
        if (strain_tracking_) capture_strain_reference();  // before a package placed at the same time
        const double t_pkg = next_package_ * interval;
        const bool package_due = std::fabs(t_pkg - t_ka_) <= kEps && t_pkg < duration - kEps;
        // Finite strain composed up to every package (after its settle, so a package's own
        // landing is not counted) and every output.
        if (cumulative_ && !settling_ &&
            (package_due || std::any_of(spec_.time.output_ka.begin(), spec_.time.output_ka.end(),
                                        [&](double o) { return std::fabs(o - t_ka_) <= kEps; })))
            update_cumulative_strain();
        output_due(t_ka_);
        if (package_due) {
            place_package(next_package_++);
            settling_ = true;
            set_motion(false, t_ka_);
            settle_end_s_ = sim_->time() + spec_.time.settle_model_seconds;
            finish_settle();
            continue;
        }
        if (t_ka_ >= t_end - kEps) break;
        // Next event of the scene: package, output, strain window, slip-rate change, or its end.
        // The clock lands on events exactly; a caller's own t_end between them is reached on the
        // step grid (geological time is then exactly t_end, the clock up to a step short), so
        // cutting a run into calls at any times takes the same steps (a host's coupling interval
        // does not change the physics).
        double t_event = std::min(duration, next_package_ * interval);
        for (double o : spec_.time.output_ka) {
            if (o > t_ka_ + kEps) t_event = std::min(t_event, o);
            if (strain_tracking_ && o - window > t_ka_ + kEps) t_event = std::min(t_event, o - window);
        }
        if (fault_body_ >= 0)
            for (const auto &pc : spec_.fault.slip_rate)
                if (pc.from_ka > t_ka_ + kEps) t_event = std::min(t_event, pc.from_ka);
        const bool land = t_event <= t_end + kEps;
        const double t_next = land ? t_event : t_end;
        advance_motion(t_ka_, t_next, land);
        t_ka_ = t_next;
    }
    if (supply_held_ && !final_supply_counted_ && t_ka_ >= duration - kEps) {
        // No package follows the last interval: its supply at the host's rate is owed, not lost.
        const double last = next_package_ > 0 ? (next_package_ - 1) * interval : 0.0;
        const double area = spec_.supply.area_per_ka * std::max(0.0, duration - last);
        supplied_ += area;
        debt_ += area;
        final_supply_counted_ = true;
    }
}

io::SnapshotData snapshot_of(const Simulation &sim, double time_ka, double sea_level_m) {
    io::SnapshotData s;
    s.time_ka = time_ka;
    s.model_time_s = sim.time();
    s.sea_level_m = sea_level_m;
    s.step = sim.step_count();
    s.discs_lost = sim.lost_count();
    const ParticleStore &p = sim.particles();
    for (std::uint32_t row : sim.id_order()) {
        s.id.push_back(p.id[row]);
        s.x.push_back(p.x[row]);
        s.z.push_back(p.y[row]);
        s.radius.push_back(p.radius[row]);
        s.vx.push_back(p.vx[row]);
        s.vz.push_back(p.vy[row]);
        s.material.push_back(p.material[row]);
    }
    s.deposition_time_ka.assign(s.id.size(), NAN);
    s.package.assign(s.id.size(), -1);
    s.packet.assign(s.id.size(), -1);
    const Segments &sg = sim.segments();
    for (std::size_t k = 0; k < sg.size(); ++k) {
        s.segments.insert(s.segments.end(), {sg.ax[k], sg.ay[k], sg.bx[k], sg.by[k]});
        s.segment_body.push_back(sg.body[k]);
    }
    // Written only when the basement has fixed elements, so files of line basements stay as they were.
    if (std::any_of(sg.radius.begin(), sg.radius.end(), [](double r) { return r > 0.0; })) s.segment_radius = sg.radius;
    for (int b = 0; b < sim.body_count(); ++b) s.body_names.push_back("body " + std::to_string(b));
    return s;
}

io::SnapshotData DeltaRun::snapshot() const {
    io::SnapshotData s = snapshot_of(*sim_, t_ka_, sea_level_at(t_ka_));
    for (std::size_t i = 0; i < s.id.size(); ++i) {
        const std::uint64_t id = s.id[i];
        const DiscRecord rec = id < records_.size() ? records_[id] : DiscRecord{NAN, -1, -1, NAN, NAN};
        s.deposition_time_ka[i] = rec.deposition_time_ka;
        s.package[i] = rec.package;
        s.packet[i] = rec.packet;
        s.deposition_depth_m.push_back(rec.depth_m);
        s.deposition_shoreline_distance_m.push_back(rec.shoreline_distance_m);
    }
    s.body_names = body_names_;

    add_profile_and_front(analysis_, s);
    if (spec_.lithification.enabled)
        for (std::uint64_t id : s.id) s.lithified.push_back(id < lithified_.size() && lithified_[id] ? 1 : 0);
    if (sim_->effects() & effect::bonds) {
        io::SnapshotData::Bonds e;
        const BondStore &b = sim_->bonds();
        std::vector<double> tension, shear;
        sim_->bond_forces(tension, shear);
        for (std::uint32_t k : b.by_id) {  // ascending ids
            e.pairs.insert(e.pairs.end(), {b.id_a[k], b.id_b[k]});
            e.tension.push_back(tension[k]);
            e.shear_force.push_back(shear[k]);
        }
        const auto &br = sim_->bond_breaks();
        for (std::size_t k = std::min(break_mark_, br.size()); k < br.size(); ++k) {
            e.break_pairs.insert(e.break_pairs.end(), {br[k].a, br[k].b});
            e.break_time_s.push_back(br[k].time);
            e.break_xz.insert(e.break_xz.end(), {br[k].x, br[k].y});
            e.break_force.push_back(br[k].force);
            e.break_mode.push_back(br[k].mode);
        }
        e.broken_total = br.size();
        e.dropped_total = sim_->bonds_dropped();
        s.bonds = std::move(e);
    }
    if (cumulative_) {
        io::SnapshotData::CumulativeStrain e;
        e.neighbour_radius_m = analysis_.neighbour_radius_m;
        for (std::uint64_t id : s.id) {
            const auto *a = cumulative_->find(id);
            if (!a) {  // added since the last update (a host's disc): not tracked yet
                e.max_shear.push_back(NAN); e.dilation.push_back(NAN); e.rotation.push_back(NAN);
                e.increments.push_back(0); e.skipped.push_back(0);
                continue;
            }
            const analysis::Strain2 g = analysis::decompose(a->f.data());
            e.max_shear.push_back(g.max_shear);
            e.dilation.push_back(g.dilation);
            e.rotation.push_back(g.rotation);
            e.increments.push_back(static_cast<std::int32_t>(a->increments));
            e.skipped.push_back(static_cast<std::int32_t>(a->skipped));
        }
        s.cumulative_strain = std::move(e);
    }
    if (strain_tracking_) {
        auto ref = std::find_if(references_.begin(), references_.end(),
                                [&](const Reference &r) { return std::fabs(r.output_ka - t_ka_) <= kEps; });
        // No reference: the output is earlier than one window into the run, or the state has
        // no disc yet; the snapshot then carries no strain block.
        if (ref != references_.end() && !ref->ids.empty() && !s.id.empty()) {
            const std::vector<double> cur_xz = disc_centres(s);
            analysis::StrainOptions so;
            so.neighbour_radius_m = analysis_.neighbour_radius_m;
            so.min_neighbours = spec_.analysis.strain_min_neighbours;
            const auto v = analysis::incremental_strain({ref->ids.size(), ref->ids.data(), ref->xz.data()},
                                                        {s.id.size(), s.id.data(), cur_xz.data()}, so);
            io::SnapshotData::Strain e;
            e.window_ka = spec_.analysis.strain_window_ka;
            e.neighbour_radius_m = analysis_.neighbour_radius_m;
            const int nc = analysis::strain_component_count;
            for (std::size_t i = 0; i < s.id.size(); ++i) {
                const double *row = &v[i * nc];
                e.max_shear.push_back(row[analysis::max_shear]);
                e.dilation.push_back(row[analysis::dilation]);
                e.rotation.push_back(row[analysis::rotation]);
                e.extension.push_back(row[analysis::extension]);
                e.shortening.push_back(row[analysis::shortening]);
                e.neighbours.push_back(static_cast<std::int32_t>(row[analysis::neighbours]));
            }
            s.strain = std::move(e);
        }
    }
    add_failure(analysis_, s);
    return s;
}

void DeltaRun::walk(StateArchive &a) {
    a.value("run/time_ka", t_ka_);
    a.value("run/next_package", next_package_);
    a.value("run/base_model_time_s", base_model_s_);
    a.value("run/base_time_ka", base_ka_);
    a.value("run/settle_end_s", settle_end_s_);
    a.value("run/settling", settling_);
    a.value("run/sea_level_held", sea_level_held_);
    a.value("run/sea_level_held_m", sea_level_held_m_);
    a.value("run/supply_held", supply_held_);
    a.value("run/final_supply_counted", final_supply_counted_);
    a.value("run/area_carried_m2", debt_);
    a.value("run/area_supplied_m2", supplied_);
    a.value("run/area_placed_m2", placed_);
    a.value("run/area_unplaced_m2", unplaced_);
    a.value("run/break_mark", break_mark_);
    a.array("run/outputs_done_ka", outputs_done_);
    a.array("run/last_package_ids", last_package_ids_);
    {
        std::string rng;
        if (!a.loading()) {
            std::ostringstream os;
            os << rng_;
            rng = os.str();
        }
        a.text("run/rng_state", rng);
        if (a.loading()) {
            std::istringstream is(rng);
            is >> rng_;
            if (!is) fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: run/rng_state is not a std::mt19937_64 state");
        }
    }
    {
        std::vector<std::uint8_t> lith(lithified_.begin(), lithified_.end());
        a.array("run/lithified", lith);
        if (a.loading()) lithified_.assign(lith.begin(), lith.end());
    }
    a.count("packages/count", packages_);
    a.column("packages/index", packages_, [](PackageLog &e) -> int & { return e.index; });
    a.column("packages/time_ka", packages_, [](PackageLog &e) -> double & { return e.time_ka; });
    a.column("packages/sea_level_m", packages_, [](PackageLog &e) -> double & { return e.sea_level_m; });
    a.column("packages/shoreline_x_m", packages_, [](PackageLog &e) -> double & { return e.shoreline_x_m; });
    a.column("packages/area_target_m2", packages_, [](PackageLog &e) -> double & { return e.area_target_m2; });
    a.column("packages/area_placed_m2", packages_, [](PackageLog &e) -> double & { return e.area_placed_m2; });
    a.column("packages/discs", packages_, [](PackageLog &e) -> std::size_t & { return e.discs; });
    a.column("packages/complete", packages_, [](PackageLog &e) -> bool & { return e.complete; });
    a.column("packages/area_supplied_m2", packages_, [](PackageLog &e) -> double & { return e.area_supplied_m2; });
    a.column("packages/area_unplaced_m2", packages_, [](PackageLog &e) -> double & { return e.area_unplaced_m2; });
    a.count("records/count", records_);
    a.column("records/deposition_time_ka", records_, [](DiscRecord &e) -> double & { return e.deposition_time_ka; });
    a.column("records/package", records_, [](DiscRecord &e) -> std::int32_t & { return e.package; });
    a.column("records/packet", records_, [](DiscRecord &e) -> std::int32_t & { return e.packet; });
    a.column("records/depth_m", records_, [](DiscRecord &e) -> double & { return e.depth_m; });
    a.column("records/shoreline_distance_m", records_, [](DiscRecord &e) -> double & { return e.shoreline_distance_m; });
    {
        // Strain references: one run of ids and centres each, concatenated.
        std::vector<double> out_ka, xz;
        std::vector<std::uint64_t> ids, start{0};
        if (!a.loading())
            for (const Reference &r : references_) {
                out_ka.push_back(r.output_ka);
                ids.insert(ids.end(), r.ids.begin(), r.ids.end());
                xz.insert(xz.end(), r.xz.begin(), r.xz.end());
                start.push_back(ids.size());
            }
        a.array("strain_references/output_ka", out_ka);
        a.array("strain_references/start", start);
        a.array("strain_references/ids", ids);
        a.array("strain_references/xz", xz);
        if (a.loading()) {
            if (start.size() != out_ka.size() + 1 || start.front() != 0 || start.back() != ids.size() || xz.size() != 2 * ids.size())
                fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: strain_references of inconsistent lengths");
            references_.clear();
            for (std::size_t k = 0; k < out_ka.size(); ++k) {
                if (start[k] > start[k + 1]) fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: strain_references/start not ascending");
                Reference r{out_ka[k], {ids.begin() + start[k], ids.begin() + start[k + 1]},
                            {xz.begin() + 2 * start[k], xz.begin() + 2 * start[k + 1]}};
                references_.push_back(std::move(r));
            }
        }
    }
    bool cumulative = cumulative_.has_value();
    a.value("cumulative_strain/present", cumulative);
    if (cumulative != cumulative_.has_value())
        fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: cumulative strain ", cumulative ? "saved" : "not saved",
             " but the scene's effects ", cumulative ? "do not track it" : "track it");
    if (cumulative) {
        analysis::StrainAccumulator::Arrays c;
        if (!a.loading()) c = cumulative_->arrays();
        a.array("cumulative_strain/ids", c.ids);
        a.array("cumulative_strain/xz", c.xz);
        a.array("cumulative_strain/f", c.f);
        a.array("cumulative_strain/increments", c.increments);
        a.array("cumulative_strain/skipped", c.skipped);
        if (a.loading()) cumulative_->assign(c);
    }
}

void DeltaRun::save_state(StateArchive &a) const {
    // A rate a host set at the end of the run never acts, and a scene may not name one.
    scene::SceneSpec now = spec_;
    auto &pieces = now.fault.slip_rate;
    pieces.erase(std::remove_if(pieces.begin() + (pieces.empty() ? 0 : 1), pieces.end(),
                                [&](const scene::RatePiece &p) { return p.from_ka >= now.time.duration_ka - kEps; }),
                 pieces.end());
    std::string effective = scene::scene_to_yaml(now), source = spec_.source_text, path = spec_.source_path;
    a.text("scene/effective", effective);
    a.text("scene/source_text", source);
    a.text("scene/source_path", path);
    const_cast<DeltaRun *>(this)->walk(a);  // the walk only reads while saving
    sim_->save_state(a);
}

std::unique_ptr<DeltaRun> DeltaRun::load_state(StateArchive &a, int threads) {
    std::string effective, source, path;
    a.text("scene/effective", effective);
    a.text("scene/source_text", source);
    a.text("scene/source_path", path);
    scene::SceneSpec spec = scene::parse_scene_text(effective, "checkpoint /state/scene/effective");
    spec.source_text = source;
    spec.source_path = path;
    if (threads >= 0) spec.threads = threads;
    auto run = std::make_unique<DeltaRun>(spec);
    run->walk(a);
    run->sim_->restore_state(a);
    return run;
}

io::RunMetadata DeltaRun::metadata(const std::string &library_version, const std::string &start_time_utc) const {
    io::RunMetadata m;
    m.scene_text = spec_.source_text;
    m.scene_path = spec_.source_path;
    m.library_version = library_version;
    m.start_time_utc = start_time_utc;
    m.seed = spec_.seed;
    m.model_seconds_per_ka = spec_.time.model_seconds_per_ka;
    m.packet_ka = spec_.time.packet_ka;
    m.duration_ka = spec_.time.duration_ka;
    return m;
}

std::string checkpoint_path(const std::string &out_dir) { return out_dir + "/checkpoint.h5"; }

void save_checkpoint(const DeltaRun &run, const std::string &path, double checkpoint_every_ka) {
    io::write_checkpoint(path, "scene", [&](StateArchive &a) {
        run.save_state(a);
        double every = checkpoint_every_ka;
        a.value("control/checkpoint_every_ka", every);
    });
}

std::unique_ptr<DeltaRun> load_checkpoint(const std::string &path, int threads, double *checkpoint_every_ka) {
    std::unique_ptr<DeltaRun> run;
    io::read_checkpoint(path, [&](StateArchive &a, const io::CheckpointHeader &h) {
        if (h.kind != "scene")
            fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint '", path, "' holds a ", h.kind, ", not a delta run (a scene)");
        run = DeltaRun::load_state(a, threads);
        double every = 0.0;
        if (checkpoint_every_ka) {
            a.value("control/checkpoint_every_ka", every);
            *checkpoint_every_ka = every;
        }
    });
    return run;
}

namespace {
// The package loop of run_scene and resume_run, from the run's current time.
void continue_run(DeltaRun &run, io::RunWriter &writer, const std::string &out_dir, const RunControl &ctl,
                  const std::function<void(const DeltaRun &)> &progress, const std::function<bool()> &stop_requested,
                  RunOutcome &outcome) {
    const scene::SceneSpec &spec = run.spec();
    const double interval = spec.supply.package_interval_ka, duration = spec.time.duration_ka;
    auto write = [&](double) { writer.write(run.snapshot()); };
    const double every = ctl.checkpoint_every_ka;
    double next_checkpoint = every > 0 ? (std::floor(run.time_ka() / every + kEps) + 1) * every : INFINITY;
    double t = run.time_ka();
    // A stop request also cancels the stepping inside a package interval (polled every 0.1 s), so
    // Ctrl-C stops at once; the run then stands at a whole step and resumes from there.
    if (stop_requested) run.simulation().set_cancel(stop_requested);
    struct Uncancel {
        Simulation &s;
        ~Uncancel() { s.set_cancel({}); }
    } uncancel{run.simulation()};
    while (t < duration - kEps) {
        t = std::min(duration, t + interval);
        bool cancelled = false;
        try {
            run.run_until(t, write);
        } catch (const Error &e) {
            if (e.status != SEDEM_ERR_CANCELLED) throw;
            cancelled = true;
        }
        if (progress) progress(run);
        const bool stop = cancelled || (t < duration - kEps && ((stop_requested && stop_requested()) || t >= ctl.until_ka - kEps));
        if (stop) {
            outcome.stopped = true;
            writer.write(run.snapshot(), true);  // what it has, at the time it stopped
        }
        if (stop || t >= next_checkpoint - kEps) {
            save_checkpoint(run, checkpoint_path(out_dir), every);
            ++outcome.checkpoints;
            while (next_checkpoint <= t + kEps) next_checkpoint += every;
        }
        if (stop) break;
    }
}
}  // namespace

namespace {
// The package loop with the run file's status kept: "failed: ..." for an error (then rethrown),
// else "stopped at T ka" or "completed".
void continue_run_with_status(DeltaRun &run, io::RunWriter &writer, const std::string &out_dir, const RunControl &ctl,
                              const std::function<void(const DeltaRun &)> &progress,
                              const std::function<bool()> &stop_requested, RunOutcome &outcome) {
    try {
        continue_run(run, writer, out_dir, ctl, progress, stop_requested, outcome);
    } catch (const std::exception &e) {
        try {
            writer.set_status(std::string("failed: ") + e.what());
        } catch (...) {  // a file that cannot take its status (a full disk) keeps "running"
        }
        throw;
    }
    std::ostringstream st;
    if (outcome.stopped) st << "stopped at " << run.time_ka() << " ka";
    else st << "completed";
    writer.set_status(st.str());
}
}  // namespace

std::unique_ptr<DeltaRun> run_scene(const scene::SceneSpec &spec, const std::string &out_dir,
                                    const std::function<void(const DeltaRun &)> &progress,
                                    const std::function<bool()> &stop_requested, const RunControl &ctl,
                                    RunOutcome *outcome) {
    if (!(ctl.checkpoint_every_ka >= 0) || !std::isfinite(ctl.checkpoint_every_ka))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint interval (ka) must be finite and >= 0 (0: none), got ", ctl.checkpoint_every_ka);
    auto run = std::make_unique<DeltaRun>(spec);
    std::filesystem::create_directories(out_dir);
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    io::RunWriter writer(out_dir + "/run.h5", run->metadata(version_string(), stamp), ctl.vtk_series);
    RunOutcome local;
    continue_run_with_status(*run, writer, out_dir, ctl, progress, stop_requested, outcome ? *outcome : local);
    writer.close();
    return run;
}



std::unique_ptr<DeltaRun> resume_run(const std::string &out_dir, int threads,
                                     const std::function<void(const DeltaRun &)> &progress,
                                     const std::function<bool()> &stop_requested, RunControl ctl, RunOutcome *outcome,
                                     const std::function<void(const DeltaRun &)> &on_loaded) {
    double every = 0.0;
    auto run = load_checkpoint(checkpoint_path(out_dir), threads, &every);
    if (on_loaded) on_loaded(*run);
    if (ctl.checkpoint_every_ka < 0) ctl.checkpoint_every_ka = every;
    if (!std::isfinite(ctl.checkpoint_every_ka))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint interval (ka) must be finite and >= 0 (0: none), got ", ctl.checkpoint_every_ka);
    io::RunWriter writer(out_dir + "/run.h5", run->time_ka());
    RunOutcome local;
    RunOutcome &o = outcome ? *outcome : local;
    o.snapshots_dropped = writer.snapshots_dropped();
    o.resumed_from_ka = run->time_ka();
    continue_run_with_status(*run, writer, out_dir, ctl, progress, stop_requested, o);
    writer.close();
    return run;
}

}  // namespace sedem::delta
