// Angle-of-repose calibration: pour a half-heap of discs against a vertical wall onto a rough
// floor, let it come to rest, and measure the slope of its free surface (docs/calibration.md).
//
// Procedure (measure_repose):
//   1. Geometry: one rigid body, friction = the material's friction, made of a vertical wall at
//      x = 0 and a sawtooth floor (triangular teeth of height `floor_roughness` x r_min and
//      period 4 x that height, valleys at z = 0) running far enough that no plausible heap reaches
//      its end. Discs that roll off the end fall out of the domain and are counted as lost.
//   2. Pour: batches of `discs_per_pour` discs, radii drawn from `radius`, are placed at rest in
//      rows between the wall and x = pour_width, the lowest row `drop_gap` above the current heap
//      top there (highest disc top with x - r < pour_width; the floor's peaks before the first
//      batch). A batch falls for its free-fall time to the heap top, then runs on until every disc
//      moves slower than `rest_speed` or for at most `batch_max_time` more, and the next batch
//      is poured.
//   3. Settle: the whole heap runs in chunks until its kinetic energy is below
//      settle_ke_ratio x (sum of disc masses) x g x (mean diameter), i.e. a typical disc speed of
//      sqrt(2 settle_ke_ratio g d_mean) (a few mm/s for the paper's radii at 1e-7, the LAMMPS
//      peer's criterion), or `settle_max_time` has passed (then `settled` is false).
//   4. Measure: the upper envelope z_top(x) of the discs (max of z + sqrt(r^2 - (x - x_i)^2))
//      sampled every r_min/4; the runout L is the first x beyond r_max from the wall where z_top
//      falls below the floor's peaks + max(2 mean diameters, largest diameter) (the heap is there
//      less than about two discs thick); the height H is the highest z_top above the floor's
//      peaks. The angle is atan(-slope) of a least-squares line through z_top over
//      [fit_from L, fit_to L], which leaves out the crest at the wall (where the pour lands) and
//      the toe. atan(H / L) is reported too as a cross-check.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "deposition/planner.hpp"
#include "physics/materials.hpp"
#include "scene/scene_spec.hpp"

namespace sedem::delta {

struct ReposeProgress {
    std::size_t discs_poured = 0, discs_total = 0;
    bool settling = false;          // true once every disc is poured
    double model_time_s = 0.0;
    std::uint64_t steps = 0;
    double kinetic_ratio = 0.0;     // settling only: KE / (sum m g d_mean)
    double max_speed = 0.0;         // fastest disc at the end of the batch (m/s)
};

struct ReposeOptions {
    Material material;              // discs; the wall and floor take its friction
    deposition::RadiusSampler radius = deposition::RadiusSampler::truncated_exponential(6.25, 15.625, 7.71);
    bool rotation = false;          // the paper's discs do not rotate
    std::size_t discs = 1600;
    std::size_t discs_per_pour = 10;
    std::uint64_t seed = 1;
    int threads = 1;                // 0: OpenMP default
    double viscous_damping = 1e5;   // nu, kg/s per metre (0: none)
    double gravity = 9.81;          // m/s^2, downwards
    double floor_roughness = 1.0;   // tooth height / r_min (0: a flat floor)
    double time_step_safety = 0.1;  // SimulationOptions::time_step_safety
    // 0 picks the default given in brackets.
    double pour_width = 0.0;        // m [12 mean radii]
    double drop_gap = 0.0;          // m [2 mean radii]
    double rest_speed = 0.0;        // m/s [0.1 sqrt(g d_mean)]
    double batch_max_time = 0.0;    // s after the fall time [10 sqrt(d_mean / g)]
    double settle_ke_ratio = 1e-7;
    double settle_max_time = 0.0;   // s [300 sqrt(d_mean / g)]
    double fit_from = 0.2, fit_to = 0.8;  // fractions of the runout
    std::function<void(const ReposeProgress &)> progress;  // after every batch and settle chunk
};

struct ReposeResult {
    double angle_deg = 0.0;         // atan(-slope of the least-squares line), degrees
    double bulk_angle_deg = 0.0;    // atan(height / runout)
    double slope = 0.0, intercept = 0.0;  // z = intercept + slope x (m)
    double fit_residual_m = 0.0;    // RMS of z_top about the line over the fit window
    std::size_t fit_samples = 0;
    double fit_x0 = 0.0, fit_x1 = 0.0;  // the fit window (m)
    double runout_m = 0.0, height_m = 0.0;
    double floor_top_m = 0.0;       // height of the floor's peaks
    std::size_t discs = 0;          // in the heap at the end
    std::uint64_t lost = 0;         // left the domain (rolled off the floor's end)
    bool settled = false;
    double kinetic_ratio = 0.0;     // final KE / (sum m g d_mean)
    double max_overlap_ratio = 0.0;
    double model_time_s = 0.0, time_step_s = 0.0, wall_time_s = 0.0;
    std::uint64_t steps = 0;
    std::size_t batches = 0;
    std::size_t batches_capped = 0;  // batches still moving faster than rest_speed after batch_max_time
    double mean_radius_m = 0.0;
    std::vector<double> x, z, r;              // the final heap (m)
    std::vector<double> envelope_x, envelope_z;  // z_top(x) samples (m); -inf where no disc
};

// Options for a scene's supply: its supply material and radius distribution, rotation if the
// scene's effects include it, its viscous damping, gravity, seed and threads. Throws sedem::Error
// if the supply material or radius distribution is not usable.
ReposeOptions repose_options_from_scene(const scene::SceneSpec &spec);

// Runs the pour and measures the heap. Throws sedem::Error on bad options (before running).
ReposeResult measure_repose(const ReposeOptions &options);

}  // namespace sedem::delta
