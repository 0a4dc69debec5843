// Angle-of-repose calibration (see repose.hpp for the procedure).
#include "delta/repose.hpp"
#include "delta/delta_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "core/simulation.hpp"

namespace sedem::delta {

namespace {
bool finite(double v) { return std::isfinite(v); }

double max_speed(const ParticleStore &p) {
    double v2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    return std::sqrt(v2);
}
}  // namespace

ReposeOptions repose_options_from_scene(const scene::SceneSpec &spec) {
    ReposeOptions o;
    const scene::MaterialSpec *m = nullptr;
    for (const auto &mm : spec.materials)
        if (mm.name == spec.supply.material) m = &mm;
    if (!m) fail(SEDEM_ERR_UNKNOWN_ID, "scene: supply.material '", spec.supply.material, "' is not a material");
    o.material.density = m->density;
    o.material.normal_stiffness = m->normal_stiffness;
    o.material.shear_stiffness = m->shear_stiffness;
    o.material.friction = m->friction;
    const bool dashpot = std::find(spec.effects.begin(), spec.effects.end(), "normal_dashpot") != spec.effects.end();
    o.material.normal_damping_ratio = dashpot ? m->normal_damping_ratio : 0.0;
    const bool rolling = std::find(spec.effects.begin(), spec.effects.end(), "rolling_resistance") != spec.effects.end();
    o.material.rolling_friction = rolling ? m->rolling_friction : 0.0;
    o.material.rolling_damping_ratio = m->rolling_damping_ratio;
    o.radius = radius_sampler(spec.supply.radius);
    o.rotation = std::find(spec.effects.begin(), spec.effects.end(), "rotation") != spec.effects.end();
    const bool viscous = std::find(spec.effects.begin(), spec.effects.end(), "viscous_damping") != spec.effects.end();
    o.viscous_damping = viscous ? spec.viscous_damping : 0.0;
    o.gravity = std::hypot(spec.gravity[0], spec.gravity[1]);
    o.seed = spec.seed;
    o.threads = spec.threads;
    o.time_step_safety = spec.time.time_step_safety;  // calibrate at the numerics the scene runs with
    return o;
}

ReposeResult measure_repose(const ReposeOptions &opt) {
    const auto wall_t0 = std::chrono::steady_clock::now();
    // ---- validate everything first
    if (opt.discs < 1) fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: discs must be >= 1");
    if (opt.discs_per_pour < 1) fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: discs_per_pour must be >= 1");
    if (opt.threads < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: threads must be >= 0");
    if (!finite(opt.gravity) || !(opt.gravity > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: gravity must be > 0, got ", opt.gravity);
    if (!finite(opt.floor_roughness) || opt.floor_roughness < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: floor_roughness must be >= 0, got ", opt.floor_roughness);
    for (double v : {opt.pour_width, opt.drop_gap, opt.rest_speed, opt.batch_max_time, opt.settle_max_time})
        if (!finite(v) || v < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: pour_width, drop_gap, rest_speed, batch_max_time and settle_max_time must be >= 0 (0 = default)");
    if (!finite(opt.settle_ke_ratio) || !(opt.settle_ke_ratio > 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: settle_ke_ratio must be > 0");
    if (!(opt.fit_from >= 0 && opt.fit_from < opt.fit_to && opt.fit_to <= 1))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: need 0 <= fit_from < fit_to <= 1, got ", opt.fit_from, ", ", opt.fit_to);
    const double rmin = opt.radius.min(), rmax = opt.radius.max(), rmean = opt.radius.mean();
    if (!(rmin > 0) || !(rmax >= rmin) || !finite(rmax)) fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: radius distribution needs 0 < min <= max");
    const double g = opt.gravity, dmean = 2.0 * rmean;
    const double pour_width = opt.pour_width > 0 ? opt.pour_width : 12.0 * rmean;
    if (pour_width < 2.2 * rmax)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "repose: pour_width ", pour_width, " m must hold the largest disc (>= 2.2 r_max = ", 2.2 * rmax, " m)");
    const double drop_gap = opt.drop_gap > 0 ? opt.drop_gap : 2.0 * rmean;
    const double rest_speed = opt.rest_speed > 0 ? opt.rest_speed : 0.1 * std::sqrt(g * dmean);
    const double tunit = std::sqrt(dmean / g);
    const double batch_max = opt.batch_max_time > 0 ? opt.batch_max_time : 10.0 * tunit;
    const double settle_max = opt.settle_max_time > 0 ? opt.settle_max_time : 300.0 * tunit;

    // ---- size of the box from the heap the discs can make (bulk area at packing 0.75)
    std::mt19937_64 rng(opt.seed);
    double r2 = 0.0;
    {
        std::mt19937_64 probe(12345);
        for (int k = 0; k < 20000; ++k) { const double r = opt.radius(probe); r2 += r * r; }
        r2 /= 20000;
    }
    const double bulk = static_cast<double>(opt.discs) * M_PI * r2 / 0.75;
    const double deg = M_PI / 180.0;
    const double runout_max = std::sqrt(2.0 * bulk / std::tan(10.0 * deg));
    const double height_max = std::sqrt(2.0 * bulk * std::tan(80.0 * deg));
    const double tooth = opt.floor_roughness * rmin, period = 4.0 * tooth;
    const double floor_len = 1.5 * runout_max + 10.0 * rmax + pour_width;
    const double batch_rows = std::ceil(static_cast<double>(opt.discs_per_pour) * 2.2 * rmax / (pour_width - 0.2 * rmin));
    const double top_max = tooth + height_max + drop_gap + batch_rows * (2.0 * rmax + 0.2 * rmin) + 10.0 * rmax;

    SimulationOptions so;
    // A material with rolling friction brings rolling resistance (which the simulator refuses
    // without rotation, saying so).
    so.effects = (opt.rotation ? effect::rotation : 0u) | (opt.viscous_damping > 0 ? effect::viscous_damping : 0u) |
                 (opt.material.normal_damping_ratio > 0 ? effect::normal_dashpot : 0u) |
                 (opt.material.rolling_friction > 0 ? effect::rolling_resistance : 0u);
    so.threads = opt.threads;
    so.domain_min[0] = -4.0 * rmax;
    so.domain_min[1] = -4.0 * rmax;
    so.domain_max[0] = floor_len + 4.0 * rmax;
    so.domain_max[1] = top_max;
    so.gravity[0] = 0.0;
    so.gravity[1] = -g;
    so.viscous_damping = opt.viscous_damping;
    so.time_step_safety = opt.time_step_safety;
    Simulation sim(so);  // validates the options
    const int mat = sim.add_material(opt.material);  // validates the material
    const int body = sim.add_body(opt.material.friction);
    if (opt.material.rolling_friction > 0) sim.set_body_rolling_friction(body, opt.material.rolling_friction);
    {
        std::vector<double> xy = {0.0, top_max - rmax, 0.0, 0.0};
        if (tooth > 0) {
            const long teeth = static_cast<long>(std::ceil(floor_len / period));
            for (long k = 0; k < teeth; ++k) {
                xy.push_back((k + 0.5) * period); xy.push_back(tooth);
                xy.push_back((k + 1.0) * period); xy.push_back(0.0);
            }
        } else {
            xy.push_back(floor_len); xy.push_back(0.0);
        }
        sim.add_polyline(body, xy.data(), xy.size() / 2, false);
    }
    const double m_min = opt.material.density * M_PI * rmin * rmin;
    sim.set_time_step(sim.time_step_for_mass(m_min));
    const double floor_top = tooth;

    ReposeProgress prog;
    prog.discs_total = opt.discs;
    auto report = [&] {
        prog.model_time_s = sim.time();
        prog.steps = sim.step_count();
        if (opt.progress) opt.progress(prog);
    };

    ReposeResult res;

    // ---- pour
    std::vector<double> xy, rad;
    std::vector<std::int32_t> mats;
    std::size_t poured = 0;
    while (poured < opt.discs) {
        const std::size_t n = std::min(opt.discs_per_pour, opt.discs - poured);
        const ParticleStore &p = sim.particles();
        double top = floor_top;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.x[i] - p.radius[i] < pour_width) top = std::max(top, p.y[i] + p.radius[i]);
        // Rows between the wall and pour_width, each shifted by a random part of its free width.
        xy.clear(); rad.clear();
        const double gap = 0.1 * rmin;
        double row_z = top + drop_gap + rmax, cursor = gap;
        std::size_t row_start = 0;
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        auto close_row = [&] {
            const double shift = u01(rng) * std::max(0.0, pour_width - cursor);
            for (std::size_t k = row_start; k < rad.size(); ++k) xy[2 * k] += shift;
            row_start = rad.size();
        };
        for (std::size_t k = 0; k < n; ++k) {
            const double r = opt.radius(rng);
            if (cursor + 2.0 * r > pour_width && rad.size() > row_start) {
                close_row();
                row_z += 2.0 * rmax + 2.0 * gap;
                cursor = gap;
            }
            xy.push_back(cursor + r);
            xy.push_back(row_z);
            rad.push_back(r);
            cursor += 2.0 * r + gap;
        }
        close_row();
        mats.assign(n, mat);
        sim.add_discs(n, xy.data(), rad.data(), mats.data(), nullptr, nullptr);
        poured += n;
        // Fall to the heap top, then run on until everything has (nearly) stopped.
        const double fall = std::sqrt(2.0 * (row_z + rmax - top) / g);
        sim.advance(fall);
        const double chunk = 0.5 * tunit;
        double t = 0.0, vmax = max_speed(sim.particles());
        for (; t < batch_max && vmax > rest_speed; t += chunk) {
            sim.advance(chunk);
            vmax = max_speed(sim.particles());
        }
        ++res.batches;
        if (vmax > rest_speed) ++res.batches_capped;
        prog.max_speed = vmax;
        prog.discs_poured = poured;
        report();
    }

    // ---- settle
    double mass = 0.0;
    for (double m : sim.particles().mass) mass += m;
    const double ke_scale = mass * g * dmean;
    const double settle_chunk = 5.0 * tunit;
    prog.settling = true;
    for (double t = 0.0;; t += settle_chunk) {
        const Diagnostics d = sim.diagnostics();
        prog.kinetic_ratio = d.kinetic / ke_scale;
        report();
        if (prog.kinetic_ratio < opt.settle_ke_ratio) { res.settled = true; break; }
        if (t >= settle_max) break;
        sim.advance(settle_chunk);
    }
    {
        const Diagnostics d = sim.diagnostics();
        mass = 0.0;
        for (double m : sim.particles().mass) mass += m;
        res.kinetic_ratio = mass > 0 ? d.kinetic / (mass * g * dmean) : 0.0;
        res.max_overlap_ratio = d.max_overlap_ratio;
    }

    // ---- measure
    const ParticleStore &p = sim.particles();
    res.discs = p.size();
    res.lost = sim.lost_count();
    res.floor_top_m = floor_top;
    res.mean_radius_m = rmean;
    double xmax = 0.0;
    for (auto row : sim.id_order()) {
        res.x.push_back(p.x[row]); res.z.push_back(p.y[row]); res.r.push_back(p.radius[row]);
        xmax = std::max(xmax, p.x[row] + p.radius[row]);
    }
    const double dx = 0.25 * rmin;
    const std::size_t ns = static_cast<std::size_t>(std::ceil(xmax / dx)) + 1;
    const double ninf = -std::numeric_limits<double>::infinity();
    res.envelope_x.resize(ns);
    res.envelope_z.assign(ns, ninf);
    for (std::size_t k = 0; k < ns; ++k) res.envelope_x[k] = k * dx;
    for (std::size_t i = 0; i < res.x.size(); ++i) {
        const double xi = res.x[i], zi = res.z[i], ri = res.r[i];
        const long k0 = std::max(0L, static_cast<long>(std::ceil((xi - ri) / dx)));
        const long k1 = std::min(static_cast<long>(ns) - 1, static_cast<long>(std::floor((xi + ri) / dx)));
        for (long k = k0; k <= k1; ++k) {
            const double h = ri * ri - (k * dx - xi) * (k * dx - xi);
            if (h >= 0) res.envelope_z[k] = std::max(res.envelope_z[k], zi + std::sqrt(h));
        }
    }
    const double toe_level = floor_top + std::max(2.0 * dmean, 2.0 * rmax);
    std::size_t k_toe = ns;
    for (std::size_t k = static_cast<std::size_t>(std::ceil(rmax / dx)); k < ns; ++k)
        if (!(res.envelope_z[k] >= toe_level)) { k_toe = k; break; }
    res.runout_m = k_toe < ns ? res.envelope_x[k_toe] : xmax;
    double zmax = floor_top;
    for (std::size_t k = 0; k < std::min(k_toe, ns); ++k) zmax = std::max(zmax, res.envelope_z[k]);
    res.height_m = zmax - floor_top;
    res.bulk_angle_deg = res.runout_m > 0 ? std::atan2(res.height_m, res.runout_m) / deg : NAN;
    res.fit_x0 = opt.fit_from * res.runout_m;
    res.fit_x1 = opt.fit_to * res.runout_m;
    double sx = 0, sz = 0, sxx = 0, sxz = 0;
    std::size_t m = 0;
    for (std::size_t k = 0; k < ns; ++k) {
        const double x = res.envelope_x[k], z = res.envelope_z[k];
        if (x < res.fit_x0 || x > res.fit_x1 || !finite(z)) continue;
        sx += x; sz += z; sxx += x * x; sxz += x * z; ++m;
    }
    res.fit_samples = m;
    if (m >= 3) {
        const double mx = sx / m, mz = sz / m;
        const double vxx = sxx / m - mx * mx, cxz = sxz / m - mx * mz;
        res.slope = vxx > 0 ? cxz / vxx : NAN;
        res.intercept = mz - res.slope * mx;
        double ss = 0;
        for (std::size_t k = 0; k < ns; ++k) {
            const double x = res.envelope_x[k], z = res.envelope_z[k];
            if (x < res.fit_x0 || x > res.fit_x1 || !finite(z)) continue;
            const double e = z - (res.intercept + res.slope * x);
            ss += e * e;
        }
        res.fit_residual_m = std::sqrt(ss / m);
        res.angle_deg = std::atan(-res.slope) / deg;
    } else {
        res.slope = res.intercept = res.fit_residual_m = res.angle_deg = NAN;
    }
    res.model_time_s = sim.time();
    res.steps = sim.step_count();
    res.time_step_s = sim.time_step();
    res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_t0).count();
    return res;
}

}  // namespace sedem::delta
