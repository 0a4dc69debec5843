// Biaxial compression test (see biaxial.hpp for the procedure).
#include "delta/biaxial.hpp"
#include "delta/delta_run.hpp"
#include "delta/repose.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "core/simulation.hpp"

namespace sedem::delta {

namespace {
bool finite(double v) { return std::isfinite(v); }

// The four walls, one body and one segment each, in this order.
enum Wall { left = 0, right = 1, bottom = 2, top = 3 };

struct WallLoad {
    double force[4] = {0, 0, 0, 0};  // N per metre, normal, pushing the wall outwards
    int contacts[4] = {0, 0, 0, 0};
};

struct Box {
    double xl, xr, yb, yt;
    double width() const { return xr - xl; }
    double height() const { return yt - yb; }
};

Box box_of(const Simulation &sim) {
    const Segments &s = sim.segments();
    return {s.ax[left], s.ax[right], s.ay[bottom], s.ay[top]};
}

// Normal forces of the frictionless walls from the discs' overlaps (K_n x overlap, the wall
// contact's spring; the material's damping ratio adds a dashpot only while discs move).
WallLoad wall_load(const Simulation &sim, double kn) {
    const ParticleStore &p = sim.particles();
    const Box b = box_of(sim);
    WallLoad w;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = p.radius[i];
        const double o[4] = {r - (p.x[i] - b.xl), r - (b.xr - p.x[i]), r - (p.y[i] - b.yb), r - (b.yt - p.y[i])};
        for (int k = 0; k < 4; ++k)
            if (o[k] > 0) { w.force[k] += kn * o[k]; ++w.contacts[k]; }
    }
    return w;
}

double kinetic(const ParticleStore &p) {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    return e;
}

SimulationOptions sim_options(const BiaxialOptions &o, double extent, bool rotation, bool dashpot, bool rolling) {
    SimulationOptions so;
    so.effects = effect::body_motion | (rotation ? effect::rotation : 0u) | (o.viscous_damping > 0 ? effect::viscous_damping : 0u) |
                 (dashpot ? effect::normal_dashpot : 0u) | (rolling ? effect::rolling_resistance : 0u);
    so.threads = o.threads;
    so.domain_min[0] = so.domain_min[1] = -extent;
    so.domain_max[0] = so.domain_max[1] = 2.0 * extent;
    so.gravity[0] = so.gravity[1] = 0.0;
    so.viscous_damping = o.viscous_damping;
    so.time_step_safety = o.time_step_safety;
    return so;
}

void add_walls(Simulation &sim, const Box &b) {
    const double w = b.width(), h = b.height();
    const double seg[4][4] = {{b.xl, b.yb - 0.5 * h, b.xl, b.yt + 0.5 * h},
                              {b.xr, b.yb - 0.5 * h, b.xr, b.yt + 0.5 * h},
                              {b.xl - 0.5 * w, b.yb, b.xr + 0.5 * w, b.yb},
                              {b.xl - 0.5 * w, b.yt, b.xr + 0.5 * w, b.yt}};
    for (const auto &s : seg) {
        const int body = sim.add_body(0.0);
        sim.add_polyline(body, s, 2, false);
    }
}

// One servo update: wall k moves inwards at the velocity that closes its force gap (biaxial.hpp),
// or at `fixed[k]` (m/s inwards) where that is not NaN. The gap's running sum (integral[k]) adds
// the velocity a steadily dilating or contracting sample needs, which a proportional law alone
// would only reach with a standing force error.
struct Servo {
    double integral[4] = {0, 0, 0, 0};  // m/s
    void update(Simulation &sim, const WallLoad &w, const double target[4], const double fixed[4], double kn, double dt_ctrl,
                double alpha, const double vmax[4]) {
        for (int k = 0; k < 4; ++k) {
            double v = fixed[k];
            if (std::isnan(v)) {
                const double p = alpha * (target[k] - w.force[k]) / (kn * std::max(1, w.contacts[k]) * dt_ctrl);
                integral[k] = std::clamp(integral[k] + 0.05 * p, -vmax[k], vmax[k]);
                v = std::clamp(p + integral[k], -vmax[k], vmax[k]);
            }
            const double sign = (k == left || k == bottom) ? 1.0 : -1.0;  // inwards
            const bool vertical = k == left || k == right;
            sim.set_body_motion(k, vertical ? sign * v : 0.0, vertical ? 0.0 : sign * v, 0.0, 0.0, 0.0);
        }
    }
};

double angle_of(double s1, double s3) { return std::asin(std::clamp((s1 - s3) / (s1 + s3), -1.0, 1.0)) * 180.0 / M_PI; }
}  // namespace

BiaxialOptions biaxial_options_from_scene(const scene::SceneSpec &spec) {
    // The same reading of the scene as the repose test's, so both calibrate one material.
    const ReposeOptions r = repose_options_from_scene(spec);
    BiaxialOptions o;
    o.material = r.material;
    o.radius = r.radius;
    o.rotation = r.rotation;
    o.viscous_damping = r.viscous_damping;
    o.seed = r.seed;
    o.threads = r.threads;
    o.time_step_safety = r.time_step_safety;
    return o;
}

MohrCoulombFit fit_mohr_coulomb(const std::vector<double> &p, const std::vector<double> &q) {
    const std::size_t n = p.size();
    if (n < 2 || q.size() != n) fail(SEDEM_ERR_INVALID_ARGUMENT, "Mohr-Coulomb fit: need >= 2 (p, q) points, got ", n);
    double pm = 0, qm = 0;
    for (std::size_t k = 0; k < n; ++k) { pm += p[k]; qm += q[k]; }
    pm /= n; qm /= n;
    double sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < n; ++k) { sxx += (p[k] - pm) * (p[k] - pm); sxy += (p[k] - pm) * (q[k] - qm); }
    if (!(sxx > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "Mohr-Coulomb fit: the points need different mean stresses");
    const double b = sxy / sxx, a = qm - b * pm;
    MohrCoulombFit f;
    const double sinphi = std::clamp(b, -1.0, 1.0), cosphi = std::sqrt(std::max(1e-300, 1.0 - sinphi * sinphi));
    f.friction_angle_deg = std::asin(sinphi) * 180.0 / M_PI;
    f.mu = std::tan(std::asin(sinphi));
    f.cohesion_pa = a / cosphi;
    if (n >= 3) {
        double ssr = 0;
        for (std::size_t k = 0; k < n; ++k) ssr += (q[k] - a - b * p[k]) * (q[k] - a - b * p[k]);
        const double s2 = ssr / static_cast<double>(n - 2);
        const double se_b = std::sqrt(s2 / sxx), se_a = std::sqrt(s2 * (1.0 / n + pm * pm / sxx));
        // Delta method: d(asin b)/db = 1 / cos(phi); the cohesion's error from the intercept's alone.
        f.friction_angle_se_deg = se_b / cosphi * 180.0 / M_PI;
        f.cohesion_se_pa = se_a / cosphi;
    }
    return f;
}

BiaxialResult measure_biaxial(const BiaxialOptions &o) {
    const auto wall_t0 = std::chrono::steady_clock::now();
    if (o.discs < 16) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: discs must be >= 16, got ", o.discs);
    if (o.threads < 0) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: threads must be >= 0");
    if (o.confining_pa.empty()) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: at least one confining pressure is needed");
    for (double s : o.confining_pa)
        if (!finite(s) || !(s > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: confining pressures must be > 0 Pa, got ", s);
    const auto positive = [](double v) { return finite(v) && v > 0; };
    if (!positive(o.aspect)) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: aspect must be > 0, got ", o.aspect);
    if (!positive(o.inertial_number)) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: inertial_number must be > 0, got ", o.inertial_number);
    if (!positive(o.max_axial_strain) || o.max_axial_strain >= 0.5)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: max_axial_strain must be in (0, 0.5), got ", o.max_axial_strain);
    if (!(o.critical_from >= 0 && o.critical_from < o.max_axial_strain))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: critical_from must be in [0, max_axial_strain), got ", o.critical_from);
    if (!positive(o.record_every) || o.record_every > o.max_axial_strain - o.critical_from)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: record_every must be > 0 and leave records in the critical-state window");
    if (!(std::isfinite(o.peak_window) && o.peak_window >= 0 && o.peak_window < o.max_axial_strain))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: peak_window must be finite, >= 0 and below max_axial_strain, got ", o.peak_window);
    if (!(std::isfinite(o.compaction_friction) && o.compaction_friction >= 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: compaction_friction must be finite and >= 0, got ", o.compaction_friction);
    if (!positive(o.tolerance) || !positive(o.settle_ke_ratio) || !positive(o.compaction_max_strain) || !positive(o.hold_time_units))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: tolerance, settle_ke_ratio, compaction_max_strain and hold_time_units must be > 0");
    if (!(o.servo_alpha > 0 && o.servo_alpha <= 1)) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: servo_alpha must be in (0, 1]");
    if (!finite(o.max_wall_strain_rate) || o.max_wall_strain_rate < 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: max_wall_strain_rate must be >= 0 (0 = default)");
    if (o.control_every < 1) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: control_every must be >= 1");
    const double rmin = o.radius.min(), rmax = o.radius.max(), rmean = o.radius.mean();
    if (!(rmin > 0) || !(rmax >= rmin) || !finite(rmax)) fail(SEDEM_ERR_INVALID_ARGUMENT, "biaxial: radius distribution needs 0 < min <= max");
    const double kn = o.material.normal_stiffness;

    // ---- the loose sample: rows of discs side by side (radii drawn in turn), a row as high as
    // its largest disc, in a box as wide as a sample of packing 0.5 and the given aspect would be
    std::mt19937_64 rng(o.seed);
    std::vector<double> xy0, r0;
    double disc_area = 0.0, m_mean = 0.0;
    for (std::size_t k = 0; k < o.discs; ++k) {
        r0.push_back(o.radius(rng));
        disc_area += M_PI * r0.back() * r0.back();
    }
    m_mean = o.material.density * disc_area / static_cast<double>(o.discs);
    const double width0 = std::max(4.4 * rmax, std::sqrt(disc_area / 0.5 / o.aspect)), gap = 0.02 * rmin;
    double height0 = 0.0;
    {
        double x = 0.0, row_y = 0.0, row_h = 0.0;
        std::vector<std::size_t> row;
        const auto close_row = [&] {
            for (std::size_t k : row) xy0[2 * k + 1] = row_y + 0.5 * row_h;
            row_y += row_h + gap;
            row.clear();
            x = 0.0;
            row_h = 0.0;
        };
        xy0.assign(2 * o.discs, 0.0);
        for (std::size_t k = 0; k < o.discs; ++k) {
            const double r = r0[k];
            if (x + 2.0 * r + gap > width0) close_row();
            xy0[2 * k] = x + gap + r;
            x += 2.0 * r + gap;
            row_h = std::max(row_h, 2.0 * r);
            row.push_back(k);
        }
        close_row();
        height0 = row_y;
    }
    const Box box0{0.0, width0, 0.0, height0};
    const double extent = 2.0 * std::max(box0.width(), box0.height());
    const double m_min = o.material.density * M_PI * rmin * rmin;
    const double rate_min = o.inertial_number / (2.0 * rmean * std::sqrt(o.material.density / *std::min_element(o.confining_pa.begin(), o.confining_pa.end())));

    // Stage 2 runs on one sample for all pressures, each compaction going on from the previous
    // one's end (ascending pressures make each a short step).
    Material slick = o.material;
    slick.friction = o.compaction_friction;
    slick.rolling_friction = 0.0;  // compaction runs without rotation
    Simulation prep(sim_options(o, extent, false, o.material.normal_damping_ratio > 0, false));
    const int mat0 = prep.add_material(slick);
    add_walls(prep, box0);
    {
        const std::vector<std::int32_t> mats(o.discs, mat0);
        prep.add_discs(o.discs, xy0.data(), r0.data(), mats.data(), nullptr, nullptr);
    }
    prep.set_time_step(prep.time_step_for_mass(m_min));
    const double dt = prep.time_step(), dt_ctrl = dt * o.control_every;
    const double nan = NAN;
    const double free_walls[4] = {nan, nan, nan, nan};

    BiaxialResult res;
    std::vector<double> pp, pq, cp, cq;
    for (double s3 : o.confining_pa) {
        BiaxialTest t;
        t.confining_pa = s3;
        const double rate = o.inertial_number / (2.0 * rmean * std::sqrt(o.material.density / s3));
        t.axial_strain_rate = rate;
        const double wall_rate = o.max_wall_strain_rate > 0 ? o.max_wall_strain_rate : 2.0 * rate;
        BiaxialProgress prog;
        prog.confining_pa = s3;
        const auto report = [&](const char *stage) {
            prog.stage = stage;
            if (o.progress) o.progress(prog);
        };
        // Servo to sigma_3 on every wall until the wall stresses, averaged over 50 updates, are
        // within the tolerance and the discs are nearly still.
        const auto hold = [&](Simulation &sim, double max_time, double strain_rate) {
            const double t_end = sim.time() + max_time;
            Servo sv;
            const int window = 50;
            double sum[4] = {0, 0, 0, 0};
            int count = 0;
            while (sim.time() < t_end) {
                const Box b = box_of(sim);
                const WallLoad w = wall_load(sim, kn);
                const double target[4] = {s3 * b.height(), s3 * b.height(), s3 * b.width(), s3 * b.width()};
                const double vmax[4] = {0.5 * strain_rate * b.width(), 0.5 * strain_rate * b.width(), 0.5 * strain_rate * b.height(),
                                        0.5 * strain_rate * b.height()};
                sv.update(sim, w, target, free_walls, kn, dt_ctrl, o.servo_alpha, vmax);
                sim.step(static_cast<std::uint64_t>(o.control_every));
                for (int k = 0; k < 4; ++k) sum[k] += w.force[k] / target[k];
                if (++count < window) continue;
                bool ok = true;
                for (int k = 0; k < 4; ++k) ok = ok && std::fabs(sum[k] / count - 1.0) <= o.tolerance;
                const double ke_scale = s3 * s3 * b.width() * b.height() / kn;
                ok = ok && kinetic(sim.particles()) < o.settle_ke_ratio * ke_scale;
                if (ok) return true;
                count = 0;
                for (double &v : sum) v = 0.0;
            }
            return false;
        };
        report("compaction");
        // The compaction closes the walls up to 10 x the lowest pressure's shear rate.
        const std::uint64_t prep_steps = prep.step_count();
        t.compacted = hold(prep, o.compaction_max_strain / (2.0 * rate_min), 10.0 * rate_min);
        t.steps += prep.step_count() - prep_steps;

        // Stage 3: the same discs with the material's friction.
        Simulation sim(sim_options(o, extent, o.rotation, o.material.normal_damping_ratio > 0,
                                   o.material.rolling_friction > 0));
        const int mat = sim.add_material(o.material);
        const Box bc = box_of(prep);
        add_walls(sim, bc);
        {
            const ParticleStore &p = prep.particles();
            std::vector<double> xy(2 * p.size());
            for (std::size_t i = 0; i < p.size(); ++i) { xy[2 * i] = p.x[i]; xy[2 * i + 1] = p.y[i]; }
            const std::vector<std::int32_t> mats(p.size(), mat);
            sim.add_discs(p.size(), xy.data(), p.radius.data(), mats.data(), nullptr, nullptr);
        }
        sim.set_time_step(dt);
        report("hold");
        hold(sim, o.hold_time_units * 1000.0 * std::sqrt(m_mean / kn), wall_rate);
        const Box b0 = box_of(sim);
        t.width_m = b0.width();
        t.height_m = b0.height();
        t.porosity = 1.0 - disc_area / (b0.width() * b0.height());

        // Stage 4: shear at a constant axial strain rate, the sides at sigma_3.
        const double h0 = b0.height(), a0 = b0.width() * b0.height();
        const double v_axial = 0.5 * rate * h0;
        const double fixed[4] = {nan, nan, v_axial, v_axial};
        // Each record holds the stresses averaged over the updates since the previous one: without
        // a contact dashpot the force chains ring, and a single update's stress is noise.
        double next_record = o.record_every, s1_sum = 0, s3_sum = 0;
        int n_sum = 0;
        Servo sv;
        report("shear");
        for (;;) {
            const Box b = box_of(sim);
            const double ea = (h0 - b.height()) / h0;
            const WallLoad w = wall_load(sim, kn);
            s1_sum += 0.5 * (w.force[bottom] + w.force[top]) / b.width();
            s3_sum += 0.5 * (w.force[left] + w.force[right]) / b.height();
            ++n_sum;
            if (ea >= next_record - 1e-12) {
                BiaxialRecord rec;
                rec.axial_strain = ea;
                rec.sigma1_pa = s1_sum / n_sum;
                rec.sigma3_pa = s3_sum / n_sum;
                rec.volumetric_strain = (a0 - b.width() * b.height()) / a0;
                t.records.push_back(rec);
                s1_sum = s3_sum = 0.0;
                n_sum = 0;
                prog.axial_strain = ea;
                prog.friction_angle_deg = angle_of(rec.sigma1_pa, rec.sigma3_pa);
                report("shear");
                next_record += o.record_every;
                if (ea >= o.max_axial_strain - 1e-12) break;
            }
            const double target[4] = {s3 * b.height(), s3 * b.height(), 0.0, 0.0};
            const double vmax[4] = {0.5 * wall_rate * b.width(), 0.5 * wall_rate * b.width(), 0.0, 0.0};
            sv.update(sim, w, target, fixed, kn, dt_ctrl, o.servo_alpha, vmax);
            sim.step(static_cast<std::uint64_t>(o.control_every));
        }
        t.steps += sim.step_count();

        // Peak and critical state.
        double csum = 0, c1 = 0, c3 = 0;
        int cn = 0;
        // The peak is the largest angle of the stresses averaged over peak_window of axial strain
        // centred on a record: a column of discs that jams between the platens for a few records
        // spikes sigma_1 without being the sample's strength.
        const std::size_t nr = t.records.size();
        for (std::size_t k = 0; k < nr; ++k) {
            const double ek = t.records[k].axial_strain;
            double s1 = 0, s3m = 0;
            int m = 0;
            for (std::size_t j = 0; j < nr; ++j)
                if (std::fabs(t.records[j].axial_strain - ek) <= 0.5 * o.peak_window + 1e-12) {
                    s1 += t.records[j].sigma1_pa;
                    s3m += t.records[j].sigma3_pa;
                    ++m;
                }
            s1 /= m;
            s3m /= m;
            const double phi = angle_of(s1, s3m);
            if (phi > t.peak_angle_deg) {
                t.peak_angle_deg = phi;
                t.peak_axial_strain = ek;
                t.peak_sigma1_pa = s1;
                t.peak_sigma3_pa = s3m;
            }
        }
        for (const auto &rec : t.records) {
            const double phi = angle_of(rec.sigma1_pa, rec.sigma3_pa);
            if (rec.axial_strain >= o.critical_from - 1e-12) { csum += phi; c1 += rec.sigma1_pa; c3 += rec.sigma3_pa; ++cn; }
        }
        t.critical_angle_deg = csum / cn;
        t.critical_sigma1_pa = c1 / cn;
        t.critical_sigma3_pa = c3 / cn;
        pp.push_back(0.5 * (t.peak_sigma1_pa + t.peak_sigma3_pa));
        pq.push_back(0.5 * (t.peak_sigma1_pa - t.peak_sigma3_pa));
        cp.push_back(0.5 * (t.critical_sigma1_pa + t.critical_sigma3_pa));
        cq.push_back(0.5 * (t.critical_sigma1_pa - t.critical_sigma3_pa));
        res.time_step_s = dt;
        res.tests.push_back(std::move(t));
    }
    if (res.tests.size() >= 2) {
        res.peak = fit_mohr_coulomb(pp, pq);
        res.critical = fit_mohr_coulomb(cp, cq);
    } else {
        // One pressure: the angle through the origin (no cohesion can be told apart).
        const auto &t = res.tests.front();
        res.peak.friction_angle_deg = t.peak_angle_deg;
        res.critical.friction_angle_deg = t.critical_angle_deg;
        res.peak.mu = std::tan(t.peak_angle_deg * M_PI / 180.0);
        res.critical.mu = std::tan(t.critical_angle_deg * M_PI / 180.0);
    }
    res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_t0).count();
    return res;
}

}  // namespace sedem::delta
