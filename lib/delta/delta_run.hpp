// DeltaRun: one delta experiment (Hardy 2018, sections 2-3) on top of a Simulation.
//
// Geological time (ka) and model time (s) are tied by the time compression
// `model_seconds_per_ka`, except during the settle pause after each package: then the boundaries
// stand still, model time passes and geological time (and with it sea level) does not.
//
// Timeline of one package interval starting at t_k = k * interval:
//   1. outputs due at t_k are written (the state before the package);
//   2. a package is placed from the shoreline (or below the wave base) at sea level(t_k);
//   3. settle: all bodies at rest for settle_model_seconds;
//   4. the bodies move by the fault and tilt schedules until t_{k+1}, the run stopping exactly at
//      slip-rate changes and output times on the way.
// Boundary motion reaches the deposits only through contacts.
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "analysis/failure.hpp"
#include "analysis/front.hpp"
#include "analysis/strain.hpp"
#include "core/simulation.hpp"
#include "core/state_archive.hpp"
#include "deposition/planner.hpp"
#include "io/run_output.hpp"
#include "scene/scene_spec.hpp"

namespace sedem::delta {

struct PackageLog {
    int index;
    double time_ka;
    double sea_level_m;
    double shoreline_x_m;     // most landward submerged point of the surface before placement
    double area_target_m2;    // supplied area plus the carry-over from the last package
    double area_placed_m2;
    std::size_t discs;
    bool complete;            // false: no accommodation left; the rest of the area is reported lost
    double area_supplied_m2 = 0.0;   // this package's supply (rate x interval)
    double area_unplaced_m2 = 0.0;   // what it could not place (complete false)
};

// A scene's analysis settings with the zero lengths derived from its supply's radii
// (docs/scene-format.md, `analysis`). front.sea_level_m is the snapshot's, set per call.
struct AnalysisSettings {
    double neighbour_radius_m = 0.0;
    double profile_spacing_m = 0.0;
    analysis::FrontOptions front;
    analysis::FailureOptions failure;  // direction as the front's; other fields the defaults
};
AnalysisSettings analysis_settings(const scene::SceneSpec &spec);

// Surface profile and delta front of a snapshot (its discs, segments and sea level): the profile
// runs from the landward to the seaward end of the basement every profile_spacing_m, offset by
// half a spacing so no sample sits on a vertical wall. Used for every output of a run, and by
// `sedem analyse` on files written without them.
void add_profile_and_front(const AnalysisSettings &a, io::SnapshotData &s);

// Failure depth (docs/analysis.md) of a snapshot that has a profile, a front and incremental
// strain: the deepest connected band of max shear >= a.failure.band_strain at the front. Does
// nothing without strain (the snapshot then carries no failure block).
void add_failure(const AnalysisSettings &a, io::SnapshotData &s);

class DeltaRun {
public:
    explicit DeltaRun(const scene::SceneSpec &spec);

    Simulation &simulation() { return *sim_; }
    const Simulation &simulation() const { return *sim_; }
    const scene::SceneSpec &spec() const { return spec_; }

    double time_ka() const { return t_ka_; }
    double sea_level_m() const { return sea_level_at(t_ka_); }
    double sea_level_at(double t_ka) const;

    // Host coupling (a landscape or basin model driving the run, e.g. through BMI): from the
    // current time on, sea level is held at sea_level_m (the scene's initial value and rate no
    // longer apply) and packages carry supply_rate_m2_per_ka x interval of disc area. Each can be
    // set again at any time. The scene text stored with the run stays as it was read.
    // A rate a host sets reaches the deposit with the next package; the one in force over the
    // last interval, which no package follows, is counted supplied and carried when the run
    // reaches its duration (area_carried_m2), so the balance loses none of the host's supply.
    void set_sea_level(double sea_level_m);
    void set_supply_rate(double area_m2_per_ka);
    double supply_rate() const { return spec_.supply.area_per_ka; }
    double slip_rate_at(double t_ka) const;     // m/ka
    // Host basement motion: from the current time on the fault slips at rate_m_per_ka (finite,
    // >= 0; the scene's later slip-rate pieces are dropped) and the tilt body rotates at
    // rate_deg_per_ka (finite). SEDEM_ERR_WRONG_ORDER when the scene has no fault / no tilt.
    void set_slip_rate(double rate_m_per_ka);
    void set_tilt_rate(double rate_deg_per_ka);
    double tilt_rate() const { return spec_.tilt.rate_deg_per_ka; }
    bool has_fault() const { return fault_body_ >= 0; }
    bool has_tilt() const { return tilt_body_ >= 0; }
    bool settling() const { return settling_; }

    // Advance geological time to t_ka (<= duration), calling on_output at every output time
    // reached (t in (time_ka(), t_ka], and at 0 if it is an output time and nothing ran yet).
    void run_until(double t_ka, const std::function<void(double t_ka)> &on_output = {});

    const std::vector<PackageLog> &packages() const { return packages_; }
    double area_supplied_m2() const { return supplied_; }
    double area_placed_m2() const { return placed_; }
    double area_unplaced_m2() const { return unplaced_; }
    // Area the next package owes (negative: the last one overshot): supplied = placed +
    // unplaced + carried.
    double area_carried_m2() const { return debt_; }

    // Per-disc record, indexed by disc id.
    struct DiscRecord {
        double deposition_time_ka;
        std::int32_t package, packet;
        double depth_m;            // sea level minus centre height at deposition
        double shoreline_distance_m;  // (x - shoreline) * direction at deposition
    };
    const std::vector<DiscRecord> &records() const { return records_; }

    // Checkpoint and restart (core/state_archive.hpp, io/state_file.hpp): the scene as it stands
    // now (host changes included) beside the text it was read from, the schedule, the per-disc
    // records, the strain references, the random generator and the simulator. A run loaded from
    // them continues bitwise as this one does, on any thread count. load_state: the saved scene's
    // thread count, or `threads` if >= 0.
    void save_state(StateArchive &a) const;
    static std::unique_ptr<DeltaRun> load_state(StateArchive &a, int threads = -1);

    io::SnapshotData snapshot() const;
    io::RunMetadata metadata(const std::string &library_version, const std::string &start_time_utc) const;

    int hanging_wall_body() const { return fault_body_; }
    int tilt_body() const { return tilt_body_; }

    bool strain_tracking() const { return strain_tracking_; }
    bool cumulative_strain() const { return cumulative_.has_value(); }
    // The cumulative_strain effect's finite strain per disc, up to the last package or output
    // (nullptr when the effect is off).
    const analysis::StrainAccumulator *strain_accumulator() const { return cumulative_ ? &*cumulative_ : nullptr; }
    double strain_neighbour_radius_m() const { return analysis_.neighbour_radius_m; }
    double profile_spacing_m() const { return analysis_.profile_spacing_m; }

private:
    void walk(StateArchive &a);  // the run's own state (not the scene, not the simulator)
    void place_package(int k);
    // The bonds effect, at the end of a package's settle pause: a cohesive package bonds to the
    // discs of its material it touches; lithification bonds the discs that came of age.
    void bond_after_settle();
    void set_motion(bool moving, double t_ka);
    // Boundaries moving from from_ka to to_ka; land: the clock ends exactly at to_ka's model time
    // (a scene event), else on the step grid up to one step short (a host's time).
    void advance_motion(double from_ka, double to_ka, bool land);
    // Model time (s) at geological time t_ka (>= the last package's) while the boundaries move.
    double model_time_at(double t_ka) const { return base_model_s_ + (t_ka - base_ka_) * spec_.time.model_seconds_per_ka; }
    void capture_strain_reference();
    void update_cumulative_strain();
    // Ids and (x, z) centres of every disc, ascending id order: the state the strain analyses take.
    void copy_state(std::vector<std::uint64_t> &ids, std::vector<double> &xz) const;

    // The state strain_window_ka before each output time, taken on the way (strain_tracking).
    struct Reference {
        double output_ka;
        std::vector<std::uint64_t> ids;
        std::vector<double> xz;
    };
    bool sea_level_held_ = false;
    bool supply_held_ = false;          // a host set the supply rate
    bool final_supply_counted_ = false; // the last interval's supply, at the duration
    double sea_level_held_m_ = 0.0;
    bool strain_tracking_ = false;
    AnalysisSettings analysis_;
    std::vector<Reference> references_;
    std::optional<analysis::StrainAccumulator> cumulative_;

    scene::SceneSpec spec_;
    std::unique_ptr<Simulation> sim_;
    std::vector<int> body_ids_;
    std::vector<std::string> body_names_;
    std::vector<std::int32_t> segment_body_;
    int material_ = 0;                     // the supply's material
    // The material of the package at t_ka: the supply's, or a material window's.
    int package_material(double t_ka) const;
    int fault_body_ = -1, tilt_body_ = -1;
    deposition::RadiusSampler radius_;
    std::mt19937_64 rng_;
    double t_ka_ = 0.0;
    // The model time at which the boundaries last started moving (after a settle pause) and its
    // geological time: model times of later events are computed from them, not summed step by
    // step, so they are the same however the run was cut into calls.
    double base_model_s_ = 0.0, base_ka_ = 0.0;
    // The model time a settle pause in progress ends at (NaN: none): a call stopped inside it (a
    // host's cancel) finishes it first when called again.
    double settle_end_s_ = NAN;
    void finish_settle();
    int next_package_ = 0;
    bool settling_ = false;
    double debt_ = 0.0, supplied_ = 0.0, placed_ = 0.0, unplaced_ = 0.0;
    std::vector<PackageLog> packages_;
    std::vector<DiscRecord> records_;
    std::vector<std::uint64_t> last_package_ids_;
    std::vector<char> lithified_;  // by disc id (lithification)
    std::size_t break_mark_ = 0;   // bond breaks written by the outputs so far
    std::vector<double> outputs_done_;
};

// A snapshot of a simulator's discs (ascending id, no deposition records: NaN, -1) and boundary
// (bodies named "body 0", "body 1", ...) at the geological time and sea level given; a delta run's
// snapshot() adds its records, names and analysis blocks.
io::SnapshotData snapshot_of(const Simulation &sim, double time_ka, double sea_level_m);

// The surface profile z(x) (analysis/surface.hpp) of a simulator's discs and segments now, at the
// n positions x (m).
void surface_of(const Simulation &sim, std::size_t n, const double *x, double *z);

// The radius distribution a scene's supply names (validated).
deposition::RadiusSampler radius_sampler(const scene::RadiusSpec &r);

// How run_scene and resume_run go about a run.
struct RunControl {
    // > 0: write <out_dir>/checkpoint.h5 at the first package boundary at or after every multiple
    // of this (ka); 0: only when stopping. resume_run: < 0 keeps the interval the checkpoint was
    // written with.
    double checkpoint_every_ka = 0.0;
    // Stop at the first package boundary at or after this time (ka) as if asked to.
    double until_ka = INFINITY;
    // run_scene: also write the VTK series beside the run file (io/vtk_series.hpp); a resumed run
    // keeps what its file was started with.
    bool vtk_series = false;
};
struct RunOutcome {
    bool stopped = false;           // stopped (asked, or until_ka) before the duration
    std::size_t checkpoints = 0;    // checkpoint files written
    double resumed_from_ka = 0.0;   // resume_run: the checkpoint's time
    std::size_t snapshots_dropped = 0;  // resume_run: snapshots of the run file after it, removed
};

// Run a whole scene, writing <out_dir>/run.h5 (+ .xdmf); progress(run) is called after every
// package, stop_requested() after it too. A run that stops before its duration writes its state
// as a snapshot marked interrupted and a checkpoint (<out_dir>/checkpoint.h5), so that resume_run
// can continue it.
std::unique_ptr<DeltaRun> run_scene(const scene::SceneSpec &spec, const std::string &out_dir,
                                    const std::function<void(const DeltaRun &)> &progress = {},
                                    const std::function<bool()> &stop_requested = {}, const RunControl &control = {},
                                    RunOutcome *outcome = nullptr);
// Continue the run in out_dir from its checkpoint: its run file keeps the snapshots up to the
// checkpoint's time and gains the rest, bitwise as if the run had not stopped. threads: the
// scene's (-1) or this count.
// on_loaded(run) is called once the checkpoint is loaded, before the run goes on.
std::unique_ptr<DeltaRun> resume_run(const std::string &out_dir, int threads,
                                     const std::function<void(const DeltaRun &)> &progress = {},
                                     const std::function<bool()> &stop_requested = {},
                                     RunControl control = {-1.0, INFINITY}, RunOutcome *outcome = nullptr,
                                     const std::function<void(const DeltaRun &)> &on_loaded = {});

// The checkpoint of a run directory, and a delta run saved to and loaded from a checkpoint file
// (kind "scene"; control/checkpoint_every_ka records the interval run_scene used).
std::string checkpoint_path(const std::string &out_dir);
void save_checkpoint(const DeltaRun &run, const std::string &path, double checkpoint_every_ka = 0.0);
std::unique_ptr<DeltaRun> load_checkpoint(const std::string &path, int threads = -1, double *checkpoint_every_ka = nullptr);

}  // namespace sedem::delta
