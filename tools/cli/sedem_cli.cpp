// The `sedem` command: run a delta scene and write its HDF5 output, or calibrate a scene's
// material.
//
//   sedem run [SCENE.yaml] --out DIR [--quiet] [--threads N] [--checkpoint-every KA] [--until KA] [--vtk]
//             [--force]
//                                                                 (no scene: the built-in demo)
//   sedem resume DIR [--quiet] [--threads N] [--checkpoint-every KA] [--until KA]
//   sedem ensemble FILE [--workers N] [--scheduler ADDR] [--plot MEASURE] [--gather-only]
//   sedem analyse RUN.h5 [--csv FILE] [--write]
//   sedem calibrate repose [SCENE.yaml] [--discs N] [--mu MU] [--rolling-mu MU_R] [--rotation|--no-rotation]
//                          [--seed S] [--threads T] [--per-pour N] [--damping-ratio Z]
//                          [--viscous-damping NU] [--dump FILE.csv] [--seeds N] [--quiet]
//   sedem calibrate biaxial [SCENE.yaml] [--discs N] [--mu MU] [--rolling-mu MU_R] [--rotation|--no-rotation]
//                           [--pressures-mpa P,P,...] [--seed S] [--seeds N] [--threads T]
//                           [--time-step-safety F] [--max-strain E] [--csv FILE] [--quiet]
//
// run: a progress bar shows geological time, percent, discs, steps per second and the time left;
// --log (or a stderr that is not a terminal) prints a log line every tenth of the run instead,
// --quiet neither. Ctrl-C or SIGTERM stops within 0.1 s at a whole step (--until at a package),
// writes what the run has and a checkpoint; `sedem resume DIR` continues it,
// the run file ending as if the run had never stopped.
// analyse: measures the surface profile and the delta front (shoreline, brink, toe, foreset dip)
// of every snapshot of a run file with the settings of the scene stored in it, with --write stores
// them in the file (replacing earlier ones), prints a table with the brink-trajectory class of each interval
// and writes it as CSV (default: beside the file, <stem>.front.csv). Runs write these themselves;
// this is for files written before they did, or to measure again.
// calibrate repose: pours a half-heap of the scene's supply material and radius distribution
// against a wall (lib/delta/repose.hpp, docs/calibration.md) and prints its angle of repose;
// with --seeds N, for N seeds from the first, then their mean and spread.
// calibrate biaxial: biaxial compression of a sample of the scene's supply material at several
// confining pressures (lib/delta/biaxial.hpp), per seed, then the peak and critical-state friction
// angles and cohesion intercepts as mean and spread over the seeds.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <optional>
#include <iostream>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "analysis/front.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "delta/delta_run.hpp"
#include "delta/biaxial.hpp"
#include "delta/repose.hpp"
#include "io/run_output.hpp"
#include "io/state_file.hpp"
#include "scene/scene_yaml.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop = true; }

// Exit codes (documented in --help): 0 done, 1 bad command line (CLI11), 2 an error in the input
// or the environment (scene, files, paths), 3 out of memory, 4 an internal error, 130 stopped by
// SIGINT or SIGTERM with every snapshot so far written.
constexpr int kExitError = 2, kExitMemory = 3, kExitInternal = 4;

// Runs a subcommand and turns every exception into one message and an exit code, so no error
// ends in std::terminate (an abort and a core dump for a full disk or a bad --out path).
template <class F> int guarded(F &&body) {
    try {
        return body();
    } catch (const sedem::Error &e) {
        std::fprintf(stderr, "sedem: %s\n", e.what());
        return kExitError;
    } catch (const std::filesystem::filesystem_error &e) {
        std::fprintf(stderr, "sedem: %s\n", e.what());
        return kExitError;
    } catch (const std::bad_alloc &) {
        std::fprintf(stderr, "sedem: out of memory (a scene too large for this machine, or absurd values: thread "
                             "count, rates, durations)\n");
        return kExitMemory;
    } catch (const std::length_error &e) {
        std::fprintf(stderr, "sedem: out of memory: %s (absurd sizes in the input?)\n", e.what());
        return kExitMemory;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "sedem: internal error: %s\n", e.what());
        return kExitInternal;
    } catch (...) {
        std::fprintf(stderr, "sedem: internal error\n");
        return kExitInternal;
    }
}

std::string hms(double seconds) {
    if (!(seconds >= 0) || seconds > 1e7) return "--:--:--";
    const long s = static_cast<long>(seconds + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

struct ReposeArgs {
    std::string scene_path;
    std::size_t discs = 1600, per_pour = 10;
    double mu = -1.0, rolling_mu = -1.0, damping_ratio = -1.0, viscous = -1.0, time_step_safety = -1.0;
    bool rotation = false;
    CLI::Option *rotation_opt = nullptr, *seed_opt = nullptr;
    std::uint64_t seed = 1;
    int threads = -1;
    std::string dump;
    bool quiet = false;
    std::size_t seeds = 1;
};

// Mean, sample standard deviation, min and max of xs, printed as "mean +- sd (min-max)".
std::string spread(const std::vector<double> &xs, const char *fmt) {
    double m = 0, lo = INFINITY, hi = -INFINITY;
    for (double x : xs) { m += x; lo = std::min(lo, x); hi = std::max(hi, x); }
    m /= static_cast<double>(xs.size());
    double v = 0;
    for (double x : xs) v += (x - m) * (x - m);
    const double sd = xs.size() > 1 ? std::sqrt(v / static_cast<double>(xs.size() - 1)) : 0.0;
    char buf[160], f[96];
    std::snprintf(f, sizeof f, "%s +- %s (%s to %s)", fmt, fmt, fmt, fmt);
    std::snprintf(buf, sizeof buf, f, m, sd, lo, hi);
    return buf;
}

int calibrate_repose_one(const ReposeArgs &a, std::uint64_t seed, double &angle);

int calibrate_repose(const ReposeArgs &a) {
    const sedem::scene::SceneSpec spec =
        a.scene_path.empty() ? sedem::scene::demo_scene() : sedem::scene::parse_scene_file(a.scene_path);
    const std::uint64_t first = a.seed_opt->count() > 0 ? a.seed : spec.seed;
    std::vector<double> angles;
    int rc = 0;
    for (std::size_t k = 0; k < a.seeds; ++k) {
        double angle = NAN;
        if (a.seeds > 1) std::printf("-- seed %llu\n", static_cast<unsigned long long>(first + k));
        rc = std::max(rc, calibrate_repose_one(a, first + k, angle));
        angles.push_back(angle);
    }
    if (a.seeds > 1) std::printf("angle of repose over %zu seeds: %s deg\n", a.seeds, spread(angles, "%.1f").c_str());
    return rc;
}

int calibrate_repose_one(const ReposeArgs &a, std::uint64_t seed, double &angle) {
    const sedem::scene::SceneSpec spec =
        a.scene_path.empty() ? sedem::scene::demo_scene() : sedem::scene::parse_scene_file(a.scene_path);
    sedem::delta::ReposeOptions o = sedem::delta::repose_options_from_scene(spec);
    if (a.mu >= 0) o.material.friction = a.mu;
    if (a.rolling_mu >= 0) o.material.rolling_friction = a.rolling_mu;
    if (a.damping_ratio >= 0) o.material.normal_damping_ratio = a.damping_ratio;
    if (a.viscous >= 0) o.viscous_damping = a.viscous;
    if (a.time_step_safety > 0) o.time_step_safety = a.time_step_safety;
    if (a.rotation_opt->count() > 0) o.rotation = a.rotation;
    o.seed = seed;
    if (a.threads >= 0) o.threads = a.threads;
    o.discs = a.discs;
    o.discs_per_pour = a.per_pour;
    std::fprintf(stderr,
                 "sedem %s calibrate repose: %s, material '%s' (mu %g, rolling mu %g, K_n %g N/m, K_s %g N/m, density %g kg/m^3), "
                 "%s discs, radii %g-%g m (mean %g m), viscous damping %g kg/s/m, normal damping ratio %g, %zu discs, %zu per pour, seed %llu\n",
                 sedem::version_string().c_str(), a.scene_path.empty() ? "built-in demo" : a.scene_path.c_str(),
                 spec.supply.material.c_str(), o.material.friction, o.material.rolling_friction, o.material.normal_stiffness,
                 o.material.shear_stiffness, o.material.density, o.rotation ? "rotating" : "non-rotating",
                 o.radius.min(), o.radius.max(), o.radius.mean(), o.viscous_damping, o.material.normal_damping_ratio, o.discs, o.discs_per_pour,
                 static_cast<unsigned long long>(o.seed));
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t next_log = 0;
    o.progress = [&](const sedem::delta::ReposeProgress &p) {
        if (a.quiet) return;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!p.settling && p.discs_poured < next_log && p.discs_poured < p.discs_total) return;
        next_log = p.discs_poured + std::max<std::size_t>(1, p.discs_total / 10);
        if (p.settling)
            std::fprintf(stderr, "  settling: t %.1f s, %llu steps, KE/(M g d) %.2e, elapsed %s\n", p.model_time_s,
                         static_cast<unsigned long long>(p.steps), p.kinetic_ratio, hms(el).c_str());
        else
            std::fprintf(stderr, "  poured %zu/%zu: t %.1f s, %llu steps, fastest disc %.2f m/s, elapsed %s\n",
                         p.discs_poured, p.discs_total, p.model_time_s, static_cast<unsigned long long>(p.steps),
                         p.max_speed, hms(el).c_str());
    };
    const sedem::delta::ReposeResult r = sedem::delta::measure_repose(o);
    angle = r.angle_deg;
    std::printf("angle of repose   %.1f deg  (least squares on the surface over x = %.0f-%.0f m, %.0f-%.0f%% of the runout)\n",
                r.angle_deg, r.fit_x0, r.fit_x1, 100 * o.fit_from, 100 * o.fit_to);
    std::printf("bulk angle        %.1f deg  (atan height/runout)\n", r.bulk_angle_deg);
    std::printf("fit residual      %.2f m RMS (%.2f mean radii), %zu samples\n", r.fit_residual_m,
                r.fit_residual_m / r.mean_radius_m, r.fit_samples);
    std::printf("heap              %zu discs (%llu lost), runout %.0f m, height %.0f m\n", r.discs,
                static_cast<unsigned long long>(r.lost), r.runout_m, r.height_m);
    std::printf("settled           %s: KE/(M g d_mean) %.2e (criterion %.0e), max overlap %.2f%% of the radius\n",
                r.settled ? "yes" : "NO", r.kinetic_ratio, o.settle_ke_ratio, 100 * r.max_overlap_ratio);
    std::printf("pour              %zu batches, %zu still moving after the batch time limit\n", r.batches, r.batches_capped);
    std::printf("model time        %.1f s, %llu steps of %.4g s, wall time %s (%.1f s)\n", r.model_time_s,
                static_cast<unsigned long long>(r.steps), r.time_step_s, hms(r.wall_time_s).c_str(), r.wall_time_s);
    if (!a.dump.empty()) {
        std::FILE *f = std::fopen(a.dump.c_str(), "w");
        if (!f) {
            std::fprintf(stderr, "sedem: cannot write %s\n", a.dump.c_str());
            return 2;
        }
        std::fprintf(f, "# sedem calibrate repose: final heap, x z r (m); fit z = %.9g + %.9g x over x in [%.6g, %.6g]\n",
                     r.intercept, r.slope, r.fit_x0, r.fit_x1);
        std::fprintf(f, "x,z,r\n");
        for (std::size_t i = 0; i < r.x.size(); ++i) std::fprintf(f, "%.6f,%.6f,%.6f\n", r.x[i], r.z[i], r.r[i]);
        std::fclose(f);
    }
    return r.settled && std::isfinite(r.angle_deg) ? 0 : 1;
}
struct BiaxialArgs {
    std::string scene_path;
    std::size_t discs = 1000, seeds = 3;
    double mu = -1.0, rolling_mu = -1.0, time_step_safety = -1.0, max_strain = 0.15, compaction_mu = -1.0;
    std::vector<double> pressures_mpa = {1.0, 5.0, 20.0};
    bool rotation = false;
    CLI::Option *rotation_opt = nullptr, *seed_opt = nullptr;
    std::uint64_t seed = 1;
    int threads = -1;
    std::string csv;
    bool quiet = false;
};

int calibrate_biaxial(const BiaxialArgs &a) {
    const sedem::scene::SceneSpec spec =
        a.scene_path.empty() ? sedem::scene::demo_scene() : sedem::scene::parse_scene_file(a.scene_path);
    sedem::delta::BiaxialOptions o = sedem::delta::biaxial_options_from_scene(spec);
    if (a.mu >= 0) o.material.friction = a.mu;
    if (a.rolling_mu >= 0) o.material.rolling_friction = a.rolling_mu;
    if (a.compaction_mu >= 0) o.compaction_friction = a.compaction_mu;
    if (a.time_step_safety > 0) o.time_step_safety = a.time_step_safety;
    if (a.rotation_opt->count() > 0) o.rotation = a.rotation;
    if (a.threads >= 0) o.threads = a.threads;
    o.discs = a.discs;
    o.max_axial_strain = a.max_strain;
    o.critical_from = 2.0 / 3.0 * a.max_strain;
    o.confining_pa.clear();
    for (double p : a.pressures_mpa) o.confining_pa.push_back(p * 1e6);
    const std::uint64_t first = a.seed_opt->count() > 0 ? a.seed : spec.seed;
    std::fprintf(stderr,
                 "sedem %s calibrate biaxial: %s, material '%s' (mu %g, rolling mu %g, K_n %g N/m, K_s %g N/m, density %g kg/m^3), %s discs, "
                 "radii %g-%g m (mean %g m), viscous damping %g kg/s/m, normal damping ratio %g, time-step factor %g, %zu discs, "
                 "compaction mu %g, seeds %llu-%llu\n",
                 sedem::version_string().c_str(), a.scene_path.empty() ? "built-in demo" : a.scene_path.c_str(),
                 spec.supply.material.c_str(), o.material.friction, o.material.rolling_friction, o.material.normal_stiffness,
                 o.material.shear_stiffness, o.material.density, o.rotation ? "rotating" : "non-rotating", o.radius.min(), o.radius.max(), o.radius.mean(),
                 o.viscous_damping, o.material.normal_damping_ratio, o.time_step_safety, o.discs, o.compaction_friction,
                 static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + a.seeds - 1));
    const auto t0 = std::chrono::steady_clock::now();
    double next_log = 0.0;
    o.progress = [&](const sedem::delta::BiaxialProgress &p) {
        if (a.quiet) return;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (std::string(p.stage) != "shear") {
            std::fprintf(stderr, "  %5.1f MPa: %s, elapsed %s\n", p.confining_pa / 1e6, p.stage, hms(el).c_str());
            next_log = 0.0;
        } else if (p.axial_strain >= next_log - 1e-12) {
            std::fprintf(stderr, "  %5.1f MPa: shear, axial strain %.3f, mobilised friction angle %.1f deg, elapsed %s\n",
                         p.confining_pa / 1e6, p.axial_strain, p.friction_angle_deg, hms(el).c_str());
            next_log = p.axial_strain + 0.025;
        }
    };
    std::FILE *csv = nullptr;
    if (!a.csv.empty()) {
        csv = std::fopen(a.csv.c_str(), "w");
        if (!csv) {
            std::fprintf(stderr, "sedem: cannot write %s\n", a.csv.c_str());
            return 2;
        }
        std::fprintf(csv, "seed,confining_pa,axial_strain,sigma1_pa,sigma3_pa,volumetric_strain\n");
    }
    std::vector<double> peak, peak_c, crit, crit_c, mu;
    bool all_compacted = true;
    std::printf("seed  sigma3 (MPa)  porosity  peak phi  at strain  critical phi\n");
    for (std::size_t k = 0; k < a.seeds; ++k) {
        o.seed = first + k;
        const sedem::delta::BiaxialResult r = sedem::delta::measure_biaxial(o);
        for (const auto &t : r.tests) {
            all_compacted = all_compacted && t.compacted;
            std::printf("%4llu  %12.1f  %8.3f  %6.1f deg  %9.3f  %8.1f deg%s\n", static_cast<unsigned long long>(o.seed),
                        t.confining_pa / 1e6, t.porosity, t.peak_angle_deg, t.peak_axial_strain, t.critical_angle_deg,
                        t.compacted ? "" : "  (compaction did not reach its tolerance)");
            if (csv)
                for (const auto &rec : t.records)
                    std::fprintf(csv, "%llu,%.6g,%.6g,%.6g,%.6g,%.6g\n", static_cast<unsigned long long>(o.seed), t.confining_pa,
                                 rec.axial_strain, rec.sigma1_pa, rec.sigma3_pa, rec.volumetric_strain);
        }
        std::printf("seed %llu: peak phi %.1f +- %.1f deg (mu %.3f), cohesion %.3f +- %.3f MPa; critical phi %.1f +- %.1f deg, "
                    "cohesion %.3f +- %.3f MPa; %.1f s\n",
                    static_cast<unsigned long long>(o.seed), r.peak.friction_angle_deg, r.peak.friction_angle_se_deg, r.peak.mu,
                    r.peak.cohesion_pa / 1e6, r.peak.cohesion_se_pa / 1e6, r.critical.friction_angle_deg,
                    r.critical.friction_angle_se_deg, r.critical.cohesion_pa / 1e6, r.critical.cohesion_se_pa / 1e6, r.wall_time_s);
        peak.push_back(r.peak.friction_angle_deg);
        peak_c.push_back(r.peak.cohesion_pa / 1e6);
        crit.push_back(r.critical.friction_angle_deg);
        crit_c.push_back(r.critical.cohesion_pa / 1e6);
        mu.push_back(r.peak.mu);
    }
    if (csv) std::fclose(csv);
    std::printf("over %zu seeds (mean +- sd (min to max)):\n", a.seeds);
    std::printf("peak friction angle       %s deg\n", spread(peak, "%.1f").c_str());
    std::printf("bulk friction (tan peak)  %s\n", spread(mu, "%.3f").c_str());
    std::printf("peak cohesion intercept   %s MPa\n", spread(peak_c, "%.3f").c_str());
    std::printf("critical friction angle   %s deg\n", spread(crit, "%.1f").c_str());
    std::printf("critical cohesion         %s MPa\n", spread(crit_c, "%.3f").c_str());
    return all_compacted ? 0 : 1;
}

const char *class_name(std::int32_t c) {
    switch (c) {
        case sedem::analysis::progradation: return "progradation";
        case sedem::analysis::aggradation: return "aggradation";
        case sedem::analysis::retrogradation: return "retrogradation";
        case sedem::analysis::fall: return "fall";
        default: return "stationary";
    }
}

int analyse_run(const std::string &path, std::string csv, bool write, double band_strain) {
    const sedem::io::RunMetadata meta = sedem::io::read_metadata(path);
    const sedem::scene::SceneSpec spec = sedem::scene::parse_scene_text(meta.scene_text, path + " (/run/scene_text)");
    sedem::delta::AnalysisSettings a = sedem::delta::analysis_settings(spec);
    if (band_strain > 0) a.failure.band_strain = band_strain;
    const std::size_t n = sedem::io::snapshot_count(path);
    std::vector<sedem::io::SnapshotData::Front> fronts;
    std::vector<std::optional<sedem::io::SnapshotData::Failure>> failures;
    std::vector<double> times, brinks;
    for (std::size_t k = 0; k < n; ++k) {
        sedem::io::SnapshotData s = sedem::io::read_snapshot(path, k);
        s.failure.reset();
        sedem::delta::add_profile_and_front(a, s);
        sedem::delta::add_failure(a, s);
        if (write) sedem::io::replace_profile_and_front(path, k, s);
        fronts.push_back(*s.front);
        failures.push_back(s.failure);
        times.push_back(s.time_ka);
    }
    // Trajectory classes between successive snapshots that have a brink; tolerance one mean diameter.
    std::vector<std::size_t> with_brink;
    for (std::size_t k = 0; k < n; ++k)
        if (fronts[k].flags & sedem::analysis::front_flag::brink) {
            with_brink.push_back(k);
            brinks.push_back(fronts[k].brink_x_m);
            brinks.push_back(fronts[k].brink_z_m);
        }
    const double tol = 2.0 * sedem::delta::radius_sampler(spec.supply.radius).mean();
    const auto classes = sedem::analysis::classify_trajectory(with_brink.size(), brinks.data(), a.front.direction, tol);
    std::vector<std::string> cls(n, "");
    for (std::size_t q = 0; q + 1 < with_brink.size(); ++q) cls[with_brink[q + 1]] = class_name(classes[q]);

    if (csv.empty()) csv = std::filesystem::path(path).replace_extension(".front.csv").string();
    std::FILE *f = std::fopen(csv.c_str(), "w");
    if (!f) sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "cannot write '", csv, "'");
    std::fprintf(f, "time_ka,flags,shoreline_x_m,brink_x_m,brink_z_m,toe_x_m,toe_z_m,foreset_dip_deg,foreset_fit_rms_m,"
                    "front_height_m,trajectory_since_previous,failure_depth_m,failure_depth_fraction,failure_bands\n");
    std::printf("%8s %10s %10s %9s %10s %9s %9s %9s %8s  %s\n", "time ka", "shore x m", "brink x m", "brink z m", "toe x m",
                "height m", "dip deg", "fail. m", "fraction", "trajectory since previous");
    for (std::size_t k = 0; k < n; ++k) {
        const auto &fr = fronts[k];
        // No strain in the snapshot: the failure columns are empty, not NaN (NaN: no band found).
        std::string fd, ff, fb;
        if (failures[k]) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.4f", failures[k]->depth_m);
            fd = buf;
            std::snprintf(buf, sizeof buf, "%.4f", failures[k]->depth_fraction);
            ff = buf;
            fb = std::to_string(failures[k]->bands);
        }
        std::fprintf(f, "%.6g,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%s,%s,%s,%s\n", times[k], fr.flags,
                     fr.shoreline_x_m, fr.brink_x_m, fr.brink_z_m, fr.toe_x_m, fr.toe_z_m, fr.foreset_dip_deg,
                     fr.foreset_fit_rms_m, fr.front_height_m, cls[k].c_str(), fd.c_str(), ff.c_str(), fb.c_str());
        std::printf("%8.1f %10.1f %10.1f %9.1f %10.1f %9.1f %9.1f %9.1f %8.2f  %s\n", times[k], fr.shoreline_x_m,
                    fr.brink_x_m, fr.brink_z_m, fr.toe_x_m, fr.front_height_m, fr.foreset_dip_deg,
                    failures[k] ? failures[k]->depth_m : NAN, failures[k] ? failures[k]->depth_fraction : NAN,
                    cls[k].c_str());
    }
    std::fclose(f);
    std::printf("(NaN: not found; trajectory tolerance %.1f m = one mean diameter; failure: bands of max shear >= %g,"
                " needs the strain_tracking effect)\nwrote %s%s\n",
                tol, a.failure.band_strain, csv.c_str(),
                write ? " and the profile/front/failure of every snapshot into the run file" : "");
    return 0;
}
// `sedem ensemble ARGS`: the ensemble layer is Python (sedem.ensemble, on Dask); run it with the
// interpreter the bindings were built for, this sedem as the member command, and the build's
// package on the path when it is not installed.
int run_ensemble(const std::vector<std::string> &args) {
#ifndef SEDEM_PYTHON
    (void)args;
    sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "this sedem was built without the Python bindings, which the ensemble layer needs");
#else
    std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    const char *python = std::getenv("SEDEM_PYTHON");
    std::string py = python && *python ? python : SEDEM_PYTHON;
    std::string path = SEDEM_PYTHON_PATH;
    if (const char *old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("SEDEM_CLI", self.c_str(), 0);
    std::vector<std::string> argv_s = {py, "-m", "sedem.ensemble"};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char *> argv;
    for (auto &a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, "cannot run ", py, ": ", std::strerror(errno), " (set SEDEM_PYTHON)");
#endif
}
}  // namespace

int main(int argc, char **argv) {
    CLI::App app{"sedem " + sedem::version_string() + ": discrete element models of Gilbert-type deltas"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "sedem " + sedem::version_string());
    app.footer("Exit codes: 0 done; 1 bad command line; 2 an error in the input or the environment (scene, files, "
               "paths); 3 out of memory; 4 internal error; 130 stopped by Ctrl-C or SIGTERM (every snapshot so far "
               "is written).");
    auto *run_cmd = app.add_subcommand("run", "Run a scene (YAML); with no scene, the built-in demo");
    std::string scene_path, out_dir = "out";
    bool quiet = false;
    int threads = -1;
    run_cmd->add_option("scene", scene_path, "Scene file (docs/scene-format.md)");
    run_cmd->add_option("--out", out_dir, "Output directory (run.h5, run.xdmf)")->capture_default_str();
    bool log_lines = false;
    run_cmd->add_flag("--quiet", quiet, "No progress, only the summary at the end");
    run_cmd->add_flag("--log", log_lines, "A log line every tenth of the run instead of a progress bar");
    run_cmd->add_option("--threads", threads, "OpenMP threads (overrides the scene)");
    double checkpoint_every = 0.0, until_ka = INFINITY;
    run_cmd->add_option("--checkpoint-every", checkpoint_every,
                        "Write DIR/checkpoint.h5 every KA of geological time (at package boundaries; 0: only when stopped)")
        ->check(CLI::NonNegativeNumber);
    run_cmd->add_option("--until", until_ka, "Stop at this geological time (ka), with a checkpoint to resume from")
        ->check(CLI::NonNegativeNumber);
    bool overwrite = false;
    run_cmd->add_flag("--force,--overwrite", overwrite, "Replace a run already in DIR (default: refuse)");
    bool vtk = false;
    run_cmd->add_flag("--vtk", vtk, "Also write a VTK series (DIR/run_vtk/*.vtu, DIR/run.pvd) that meshio and ParaView read");

    auto *resume_cmd = app.add_subcommand("resume", "Continue a stopped run from DIR/checkpoint.h5, appending to DIR/run.h5");
    std::string resume_dir;
    resume_cmd->add_option("dir", resume_dir, "The run's output directory")->required();
    resume_cmd->add_flag("--quiet", quiet, "No progress, only the summary at the end");
    resume_cmd->add_flag("--log", log_lines, "A log line every tenth of the run instead of a progress bar");
    resume_cmd->add_option("--threads", threads, "OpenMP threads (default: the scene's)");
    auto *resume_every = resume_cmd->add_option("--checkpoint-every", checkpoint_every,
                                                "Checkpoint interval (ka; default: the one the run was started with)")
                             ->check(CLI::NonNegativeNumber);
    resume_cmd->add_option("--until", until_ka, "Stop again at this geological time (ka)")->check(CLI::NonNegativeNumber);

    auto *ens_cmd = app.add_subcommand("ensemble", "Run an ensemble (seeds x a sweep of scene keys) on Dask: "
                                                   "python -m sedem.ensemble (docs/ensembles.md)");
    ens_cmd->allow_extras();
    ens_cmd->prefix_command();

    auto *check_cmd = app.add_subcommand("check", "Validate a scene file without running it (every error, at its file:line:column)");
    std::string check_path;
    check_cmd->add_option("scene", check_path, "Scene file (docs/scene-format.md)")->required();

    auto *an_cmd = app.add_subcommand("analyse", "Measure the surface profile and delta front of every snapshot of a run file");
    std::string an_path, an_csv;
    bool an_no_write = false;
    an_cmd->add_option("run", an_path, "Run file (HDF5) written by sedem run")->required();
    an_cmd->add_option("--csv", an_csv, "Table to write (default: <run stem>.front.csv beside the file)");
    bool an_write = false;
    an_cmd->add_flag("--write", an_write, "Store the profiles, fronts and failure depths in the run file (default: leave it unchanged)");
    an_cmd->add_flag("--no-write", an_no_write, "Leave the run file unchanged (the default)");
    double an_band_strain = 0;
    an_cmd->add_option("--band-strain", an_band_strain,
                       "Incremental max shear strain of a localised disc for the failure depth (default 0.01)")
        ->check(CLI::PositiveNumber);

    auto *cal_cmd = app.add_subcommand("calibrate", "Calibrate a scene's material");
    cal_cmd->require_subcommand(1);
    auto *repose_cmd = cal_cmd->add_subcommand(
        "repose", "Pour a heap of the scene's supply material and radii against a wall and report its angle of repose");
    ReposeArgs ra;
    repose_cmd->add_option("scene", ra.scene_path, "Scene file (default: the built-in demo)");
    repose_cmd->add_option("--discs", ra.discs, "Discs in the heap")->capture_default_str()->check(CLI::PositiveNumber);
    repose_cmd->add_option("--mu", ra.mu, "Interparticle friction (overrides the scene's material)")->check(CLI::NonNegativeNumber);
    repose_cmd->add_option("--rolling-mu", ra.rolling_mu,
                           "Rolling friction mu_r of discs and floor (overrides the scene's material; > 0 needs --rotation)")
        ->check(CLI::NonNegativeNumber);
    ra.rotation_opt = repose_cmd->add_flag("--rotation,!--no-rotation", ra.rotation, "Rotating discs or not (default: the scene's effects)");
    ra.seed_opt = repose_cmd->add_option("--seed", ra.seed, "Random seed (default: the scene's)");
    repose_cmd->add_option("--threads", ra.threads, "OpenMP threads (overrides the scene)");
    repose_cmd->add_option("--per-pour", ra.per_pour, "Discs per pour")->capture_default_str()->check(CLI::PositiveNumber);
    repose_cmd->add_option("--damping-ratio", ra.damping_ratio,
                           "Normal dashpot damping ratio (default: the scene's, if its effects include normal_dashpot, else none)")
        ->check(CLI::Range(0.0, 0.999));
    repose_cmd->add_option("--viscous-damping", ra.viscous, "Viscous damping, kg/s per metre (default: the scene's)")
        ->check(CLI::NonNegativeNumber);
    repose_cmd->add_option("--time-step-safety", ra.time_step_safety,
                           "Time-step factor: dt = factor sqrt(m_min/K_n) (default: the scene's time.time_step_safety)")
        ->check(CLI::Range(1e-6, 1.41));
    repose_cmd->add_option("--dump", ra.dump, "Write the final heap (x,z,r) to this CSV file");
    repose_cmd->add_flag("--quiet", ra.quiet, "No progress lines");
    repose_cmd->add_option("--seeds", ra.seeds, "Heaps with seeds S, S+1, ... (then their mean and spread)")
        ->capture_default_str()->check(CLI::PositiveNumber);
    auto *biax_cmd = cal_cmd->add_subcommand(
        "biaxial", "Biaxial compression of the scene's supply material: peak and critical-state friction angle, cohesion");
    BiaxialArgs ba;
    biax_cmd->add_option("scene", ba.scene_path, "Scene file (default: the built-in demo)");
    biax_cmd->add_option("--discs", ba.discs, "Discs in the sample")->capture_default_str()->check(CLI::Range(16, 10000000));
    biax_cmd->add_option("--mu", ba.mu, "Interparticle friction (overrides the scene's material)")->check(CLI::NonNegativeNumber);
    biax_cmd->add_option("--rolling-mu", ba.rolling_mu,
                         "Rolling friction mu_r between discs (overrides the scene's material; > 0 needs --rotation)")
        ->check(CLI::NonNegativeNumber);
    ba.rotation_opt = biax_cmd->add_flag("--rotation,!--no-rotation", ba.rotation, "Rotating discs or not (default: the scene's effects)");
    biax_cmd->add_option("--pressures-mpa", ba.pressures_mpa, "Confining pressures (MPa)")
        ->delimiter(',')->capture_default_str()->check(CLI::PositiveNumber);
    ba.seed_opt = biax_cmd->add_option("--seed", ba.seed, "First seed (default: the scene's)");
    biax_cmd->add_option("--seeds", ba.seeds, "Samples with seeds S, S+1, ...")->capture_default_str()->check(CLI::PositiveNumber);
    biax_cmd->add_option("--threads", ba.threads, "OpenMP threads (overrides the scene)");
    biax_cmd->add_option("--time-step-safety", ba.time_step_safety,
                         "Time-step factor: dt = factor sqrt(m_min/K_n) (default: the scene's time.time_step_safety)")
        ->check(CLI::Range(1e-6, 1.41));
    biax_cmd->add_option("--compaction-mu", ba.compaction_mu,
                         "Interparticle friction while the sample is compacted (default 0.1: the deposits' porosity)")
        ->check(CLI::NonNegativeNumber);
    biax_cmd->add_option("--max-strain", ba.max_strain, "Axial strain at the end of the shear (critical state over its last third)")
        ->capture_default_str()->check(CLI::Range(0.01, 0.49));
    biax_cmd->add_option("--csv", ba.csv, "Write every test's stress-strain records to this CSV file");
    biax_cmd->add_flag("--quiet", ba.quiet, "No progress lines");
    CLI11_PARSE(app, argc, argv);

    if (*ens_cmd) return guarded([&] { return run_ensemble(ens_cmd->remaining()); });
    if (*check_cmd)
        return guarded([&] {
            const sedem::scene::SceneSpec spec = sedem::scene::parse_scene_file(check_path);  // parsing validates
            // What a run would build beyond the file's own checks (radii, schedule, materials).
            sedem::delta::DeltaRun probe(spec);
            std::printf("%s: a valid scene: %zu materials, %zu bodies, %.6g ka, a package every %.6g ka, dt %.6g s\n",
                        check_path.c_str(), spec.materials.size(), spec.bodies.size(), spec.time.duration_ka,
                        spec.supply.package_interval_ka, probe.simulation().time_step());
            return 0;
        });
    if (*an_cmd) return guarded([&] { return analyse_run(an_path, an_csv, an_write && !an_no_write, an_band_strain); });
    if (*cal_cmd) return guarded([&] { return *biax_cmd ? calibrate_biaxial(ba) : calibrate_repose(ra); });

    return guarded([&] {
        const bool resuming = static_cast<bool>(*resume_cmd);
        if (resuming) out_dir = resume_dir;
        sedem::scene::SceneSpec spec;
        double start_ka = 0.0;
        if (!resuming) {
            spec = scene_path.empty() ? sedem::scene::demo_scene() : sedem::scene::parse_scene_file(scene_path);
            if (threads >= 0) spec.threads = threads;
            const std::string existing = out_dir + "/run.h5";
            std::error_code ec;
            if (std::filesystem::exists(existing, ec)) {
                if (!overwrite) {
                    std::string status = "not a sedem run file";
                    try {
                        const auto meta = sedem::io::read_metadata(existing);
                        status = meta.status.empty() ? "a run" : "a run, " + meta.status;
                    } catch (const sedem::Error &) {
                    }
                    sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, existing, " exists (", status,
                                "): pass --force to replace it, or `sedem resume ", out_dir, "` to continue a stopped run");
                }
                std::filesystem::remove(sedem::delta::checkpoint_path(out_dir), ec);  // of the run replaced
            }
        } else {
            const sedem::io::CheckpointHeader h = sedem::io::read_checkpoint_header(sedem::delta::checkpoint_path(out_dir));
            if (h.kind != "scene")
                sedem::fail(SEDEM_ERR_INVALID_ARGUMENT, sedem::delta::checkpoint_path(out_dir), " holds a ", h.kind,
                            ", not a delta run");
        }
        std::signal(SIGINT, on_sigint);
        std::signal(SIGTERM, on_sigint);
        const bool bar = !quiet && !log_lines && isatty(STDERR_FILENO);
        const bool lines = !quiet && !bar;
        const auto t0 = std::chrono::steady_clock::now();
        double duration = spec.time.duration_ka;
        if (!resuming)
            std::fprintf(stderr, "sedem %s: %s, %.0f ka, output in %s/run.h5\n", sedem::version_string().c_str(),
                         scene_path.empty() ? "built-in demo" : scene_path.c_str(), duration, out_dir.c_str());
        double next_log = 0.0, last_el = 0.0;
        std::uint64_t first_steps = 0, last_steps = 0, last_rebuilds = 0, eta_steps = 0;
        bool first = true;
        // The time left from the work left: a step costs about the same per disc, and discs
        // accumulate with the supply, so the work done so far (disc-steps) and its cost give a rate,
        // and the work left is the steps left times the mean disc count over them (the count
        // extrapolated linearly from its growth so far).
        double work_done = 0.0, first_ka = 0.0, first_discs = 0.0;
        auto progress = [&](const sedem::delta::DeltaRun &r) {
            const double n_now = static_cast<double>(r.simulation().disc_count());
            if (first) {  // a resumed run counts its rate and time left from where it started again
                first = false;
                duration = r.spec().time.duration_ka;
                first_steps = last_steps = eta_steps = r.simulation().step_count();
                last_rebuilds = r.simulation().rebuild_count();
                next_log = std::ceil((r.time_ka() - 1e-9) / (duration / 10)) * (duration / 10);
                first_ka = start_ka;
                first_discs = n_now;
            }
            const std::uint64_t steps_now = r.simulation().step_count();
            work_done += n_now * static_cast<double>(steps_now - eta_steps);
            eta_steps = steps_now;
            const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double frac = r.time_ka() / duration;
            const double sps = el > 0 ? static_cast<double>(steps_now - first_steps) / el : 0.0;
            double eta = -1;
            const double ka_done = r.time_ka() - first_ka;
            if (ka_done > 0 && work_done > 0) {
                const double steps_per_ka = static_cast<double>(steps_now - first_steps) / ka_done;
                const double ka_left = duration - r.time_ka();
                const double n_end = n_now + std::max(0.0, (n_now - first_discs) / ka_done) * ka_left;
                eta = el / work_done * steps_per_ka * ka_left * 0.5 * (n_now + n_end);
            }
            if (bar) {
                const int w = 30, filled = static_cast<int>(frac * w);
                std::fprintf(stderr, "\r[%.*s%*s] %6.1f ka %5.1f%%  %6zu discs  %8.0f steps/s  ETA %s ",
                             filled, "##############################", w - filled, "", r.time_ka(), 100 * frac,
                             r.simulation().disc_count(), sps, hms(eta).c_str());
            } else if (lines && r.time_ka() >= next_log - 1e-9) {
                // The rate since the last line (the mean since the start hides how the cost grows
                // with the deposit) and how often the neighbour lists were rebuilt in between.
                const std::uint64_t steps = r.simulation().step_count(), rebuilds = r.simulation().rebuild_count();
                const double dsteps = static_cast<double>(steps - last_steps);
                const double rate = el > last_el ? dsteps / (el - last_el) : 0.0;
                const double per_k = dsteps > 0 ? 1000.0 * static_cast<double>(rebuilds - last_rebuilds) / dsteps : 0.0;
                std::fprintf(stderr,
                             "%8.1f ka  %5.1f%%  %zu discs  %.0f steps/s overall (%.0f since the last line, %.2f "
                             "rebuilds per 1000 steps)  elapsed %s  ETA %s\n",
                             r.time_ka(), 100 * frac, r.simulation().disc_count(), sps, rate, per_k, hms(el).c_str(),
                             hms(eta).c_str());
                last_steps = steps;
                last_rebuilds = rebuilds;
                last_el = el;
                next_log += duration / 10;
            }
        };
        sedem::delta::RunControl ctl;
        ctl.checkpoint_every_ka = checkpoint_every;
        ctl.until_ka = until_ka;
        ctl.vtk_series = vtk;
        sedem::delta::RunOutcome outcome;
        auto stop = [] { return g_stop.load(); };
        std::unique_ptr<sedem::delta::DeltaRun> run;
        if (resuming) {
            if (!*resume_every) ctl.checkpoint_every_ka = -1.0;  // as the run was started
            // The checkpoint's time, for the progress line, before the run goes on.
            auto loaded = [&](const sedem::delta::DeltaRun &r) {
                start_ka = r.time_ka();
                duration = r.spec().time.duration_ka;
                std::fprintf(stderr, "sedem %s: resuming %s at %.1f ka of %.0f ka\n", sedem::version_string().c_str(),
                             out_dir.c_str(), start_ka, duration);
            };
            run = sedem::delta::resume_run(out_dir, threads, progress, stop, ctl, &outcome, loaded);
            if (outcome.snapshots_dropped > 0)
                std::fprintf(stderr, "removed %zu snapshot(s) of %s/run.h5 written after the checkpoint (the interrupted "
                                     "state)\n", outcome.snapshots_dropped, out_dir.c_str());
        } else {
            run = sedem::delta::run_scene(spec, out_dir, progress, stop, ctl, &outcome);
        }
        if (bar) std::fprintf(stderr, "\n");
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "%s at %.1f ka: %zu discs (%llu left the domain), %llu steps, wall time %s\n",
                     outcome.stopped ? "stopped" : "done", run->time_ka(), run->simulation().disc_count(),
                     static_cast<unsigned long long>(run->simulation().lost_count()),
                     static_cast<unsigned long long>(run->simulation().step_count()), hms(el).c_str());
        if (outcome.stopped)
            std::fprintf(stderr, "checkpoint written: continue with `sedem resume %s`\n", out_dir.c_str());
        const std::uint64_t nreb = run->simulation().rebuild_count();
        std::fprintf(stderr, "neighbour lists rebuilt %llu times (every %.0f steps on average)\n",
                     static_cast<unsigned long long>(nreb),
                     nreb > 0 ? static_cast<double>(run->simulation().step_count()) / static_cast<double>(nreb) : 0.0);
        std::fprintf(stderr, "area supplied %.0f m^2, placed %.0f m^2, unplaced (no accommodation) %.0f m^2\n",
                     run->area_supplied_m2(), run->area_placed_m2(), run->area_unplaced_m2());
        for (const auto &p : run->packages())
            if (!p.complete)
                std::fprintf(stderr, "warning: package %d at %.1f ka placed %.0f of %.0f m^2: no accommodation left\n",
                             p.index, p.time_ka, p.area_placed_m2, p.area_target_m2);
        return g_stop ? 130 : 0;
    });
}
