// The `sedem` command: run a delta scene and write its HDF5 output.
//
//   sedem run [SCENE.yaml] --out DIR [--quiet] [--threads N]   (no scene: the built-in demo)
//
// A progress line shows geological time, percent, discs, steps per second and the time left;
// --quiet prints a log line per output time instead. Ctrl-C stops after the current package and
// writes what the run has.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "core/error.hpp"
#include "core/version.hpp"
#include "delta/delta_run.hpp"
#include "scene/scene_yaml.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop = true; }

std::string hms(double seconds) {
    if (!(seconds >= 0) || seconds > 1e7) return "--:--:--";
    const long s = static_cast<long>(seconds + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}
}  // namespace

int main(int argc, char **argv) {
    CLI::App app{"sedem " + sedem::version_string() + ": discrete element models of Gilbert-type deltas"};
    app.require_subcommand(1);
    auto *run_cmd = app.add_subcommand("run", "Run a scene (YAML); with no scene, the built-in demo");
    std::string scene_path, out_dir = "out";
    bool quiet = false;
    int threads = -1;
    run_cmd->add_option("scene", scene_path, "Scene file (docs/scene-format.md)");
    run_cmd->add_option("--out", out_dir, "Output directory (run.h5, run.xdmf)")->capture_default_str();
    run_cmd->add_flag("--quiet", quiet, "Log lines instead of a progress bar");
    run_cmd->add_option("--threads", threads, "OpenMP threads (overrides the scene)");
    CLI11_PARSE(app, argc, argv);

    try {
        sedem::scene::SceneSpec spec =
            scene_path.empty() ? sedem::scene::demo_scene() : sedem::scene::parse_scene_file(scene_path);
        if (threads >= 0) spec.threads = threads;
        std::signal(SIGINT, on_sigint);
        const bool bar = !quiet && isatty(STDERR_FILENO);
        const auto t0 = std::chrono::steady_clock::now();
        const double duration = spec.time.duration_ka;
        std::fprintf(stderr, "sedem %s: %s, %.0f ka, output in %s/run.h5\n", sedem::version_string().c_str(),
                     scene_path.empty() ? "built-in demo" : scene_path.c_str(), duration, out_dir.c_str());
        double next_log = 0.0;
        auto progress = [&](const sedem::delta::DeltaRun &r) {
            const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double frac = r.time_ka() / duration;
            const double sps = el > 0 ? r.simulation().step_count() / el : 0.0;
            const double eta = frac > 0 ? el * (1 - frac) / frac : -1;
            if (bar) {
                const int w = 30, filled = static_cast<int>(frac * w);
                std::fprintf(stderr, "\r[%.*s%*s] %6.1f ka %5.1f%%  %6zu discs  %8.0f steps/s  ETA %s ",
                             filled, "##############################", w - filled, "", r.time_ka(), 100 * frac,
                             r.simulation().disc_count(), sps, hms(eta).c_str());
            } else if (r.time_ka() >= next_log - 1e-9) {
                std::fprintf(stderr, "%8.1f ka  %5.1f%%  %zu discs  %.0f steps/s  elapsed %s  ETA %s\n", r.time_ka(),
                             100 * frac, r.simulation().disc_count(), sps, hms(el).c_str(), hms(eta).c_str());
                next_log += duration / 10;
            }
        };
        auto run = sedem::delta::run_scene(spec, out_dir, progress, [] { return g_stop.load(); });
        if (bar) std::fprintf(stderr, "\n");
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "%s at %.1f ka: %zu discs (%llu left the domain), %llu steps, wall time %s\n",
                     g_stop ? "stopped" : "done", run->time_ka(), run->simulation().disc_count(),
                     static_cast<unsigned long long>(run->simulation().lost_count()),
                     static_cast<unsigned long long>(run->simulation().step_count()), hms(el).c_str());
        std::fprintf(stderr, "area supplied %.0f m^2, placed %.0f m^2, unplaced (no accommodation) %.0f m^2\n",
                     run->area_supplied_m2(), run->area_placed_m2(), run->area_unplaced_m2());
        for (const auto &p : run->packages())
            if (!p.complete)
                std::fprintf(stderr, "warning: package %d at %.1f ka placed %.0f of %.0f m^2: no accommodation left\n",
                             p.index, p.time_ka, p.area_placed_m2, p.area_target_m2);
        return g_stop ? 130 : 0;
    } catch (const sedem::Error &e) {
        std::fprintf(stderr, "sedem: %s\n", e.what());
        return 2;
    }
}
