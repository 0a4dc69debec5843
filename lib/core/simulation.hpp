// The simulator: owns particles, contacts, materials and boundaries, and steps them with the loop
// compiled for its effects. This is the object behind the C API handle.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "boundaries/bodies.hpp"
#include "core/bonds.hpp"
#include "core/contacts.hpp"
#include "core/particles.hpp"
#include "physics/effects.hpp"
#include "physics/contact_law.hpp"
#include "physics/materials.hpp"

namespace sedem {

class StateArchive;

// The most threads a simulator takes: more than any shared-memory machine sedem runs on has, and
// a larger request is a mistake (each thread holds a scratch slice).
constexpr int kMaxThreads = 1024;

struct SimulationOptions {
    std::uint32_t effects = effect::viscous_damping;
    int threads = 0;  // 0: OpenMP default
    double domain_min[2] = {-1e4, -1e4};
    double domain_max[2] = {1e4, 1e4};
    double gravity[2] = {0.0, -9.81};
    double viscous_damping = 0.0;  // nu, kg/s per metre
    double neighbour_skin = 0.0;   // m; 0 = 0.2 x mean diameter at first build
    double time_step_safety = 0.1;
    std::uint64_t guard_interval_steps = 100;  // 0 = no guard
    double guard_max_overlap_ratio = 2.0;
    double guard_max_speed = 0.0;             // m/s; 0 = automatic (sedem.h)
};

// What the instability guard found (= sedem_instability).
struct Instability {
    int cause = 0;  // sedem_instability_cause
    std::uint64_t step = 0, disc_id = UINT64_MAX, other_id = UINT64_MAX, restored_step = 0;
    double time = 0.0, value = 0.0, limit = 0.0;
};

struct Diagnostics {
    double kinetic = 0, elastic = 0, gravitational = 0, dissipated = 0;
    bool dissipation_tracked = false;
    std::uint64_t contacts = 0, boundary_contacts = 0;
    double max_overlap_ratio = 0;
    std::uint64_t rebuilds = 0;
    std::size_t memory_bytes = 0;
};

class Simulation {
public:
    explicit Simulation(const SimulationOptions &options);

    const SimulationOptions &options() const { return opt_; }
    std::uint32_t effects() const { return opt_.effects; }
    int threads() const { return threads_; }

    // Materials
    int add_material(const Material &m);
    int material_count() const { return static_cast<int>(materials_.size()); }

    // Boundaries
    int add_body(double friction);
    // Rolling friction mu_r (>= 0) of a body against discs; needs rolling resistance if > 0.
    void set_body_rolling_friction(int body, double mu_r);
    int add_polyline(int body, const double *xy, std::size_t n_points, bool closed);
    // Fixed elements: n discs of the given radii (m, > 0) centred at xy (m, the body's current
    // position) that move rigidly with the body, as zero-length segments of that capsule radius.
    // Returns the index of the first.
    int add_elements(int body, const double *xy, const double *radii, std::size_t n);
    void set_body_motion(int body, double vx, double vy, double omega, double px, double py);
    int body_count() const { return static_cast<int>(bodies_.size()); }
    const Segments &segments() const { return segments_; }
    const Body &body(int b) const;

    // Discs
    void add_discs(std::size_t n, const double *xy, const double *radii, const std::int32_t *mat,
                   const double *vxy, std::uint64_t *ids_out);
    void remove_discs(std::size_t n, const std::uint64_t *ids);
    std::size_t disc_count() const { return p_.size(); }
    std::uint64_t lost_count() const { return lost_; }
    const ParticleStore &particles() const { return p_; }
    // Rows in ascending id order (cached until rows change).
    const std::vector<std::uint32_t> &id_order() const;

    // Bonds (the bonds effect). A stiffness of 0 in spec takes the pair's contact stiffness (the
    // material table); the strengths must be given.
    // add_bonds bonds n pairs (a[k], b[k]) of existing distinct discs not already bonded, at the
    // equilibrium distance R = r_a + r_b (eq. 1); it refuses the whole call for any bad pair.
    // bond_touching bonds every pair within max_gap (m) of touching (r <= R + max_gap) of which
    // at least one disc is listed and every unlisted disc is of material partner_material (any
    // with -1), skipping pairs already bonded, each stress-free (equilibrium distance max(R, r));
    // returns the bonds made.
    void add_bonds(std::size_t n, const std::uint64_t *a, const std::uint64_t *b, const bond::Params &spec);
    std::uint64_t bond_touching(std::size_t n, const std::uint64_t *ids, std::int32_t partner_material, double max_gap,
                                const bond::Params &spec);
    // The general form: every pair within max_gap of touching, not yet bonded, of which one
    // disc's row passes `first` and the other's `second`.
    std::uint64_t bond_touching_where(const std::function<bool(std::uint32_t)> &first,
                                      const std::function<bool(std::uint32_t)> &second, double max_gap,
                                      const bond::Params &spec);
    // Intact bonds (stored in the order of their rows; by_id lists them by (id_a, id_b)).
    const BondStore &bonds() const { return bonds_; }
    // Tension (>= 0) and shear force (N/m) of every intact bond, in bonds() order, from the current
    // positions: those of the last force evaluation, since a run of steps ends with one.
    void bond_forces(std::vector<double> &tension, std::vector<double> &shear) const;
    // Every break so far, in order of time (then ids).
    const std::vector<BondBreak> &bond_breaks() const { return bond_breaks_; }
    // Bonds dropped because a disc of theirs was removed or lost (not breaks).
    std::uint64_t bonds_dropped() const { return bonds_dropped_; }

    // Time
    void set_time_step(double dt);  // 0 = automatic
    double time_step() const;
    double time_step_limit() const;
    // The automatic time step the simulator would use if its lightest disc had mass m_min (kg/m):
    // lets a host that knows its smallest disc in advance fix the time step before adding any.
    double time_step_for_mass(double m_min) const;
    void step(std::uint64_t n);
    void advance(double duration);
    // Advance to model time target (s, >= time()) on the step grid: whole steps while one more
    // ends at or before target, then, with land, one short step to end exactly at target.
    // Without land the clock stops up to one step short of target, and a later call goes on from
    // there on the same grid: stopping at arbitrary times (a host's coupling times) then takes
    // exactly the steps of a run that does not stop.
    void advance_to(double target, bool land);
    double time() const { return time_; }
    std::uint64_t step_count() const { return steps_; }
    std::uint64_t rebuild_count() const { return rebuilds_; }  // neighbour-list rebuilds so far
    // Blocks of the force pass that a thread took over from another's run so far (stepper.hpp,
    // PassSync): a figure of the load balance, not of the physics.
    std::uint64_t blocks_taken_over() const { return blocks_taken_over_; }

    // Diagnostics of the current state; builds the neighbour lists first if rows changed since
    // (a cache: reordering rows is not observable through any query).
    Diagnostics diagnostics() const;

    const Instability &instability() const { return instability_; }

    // Checkpoint and restart (core/state_archive.hpp). save_state stores the options, materials,
    // boundaries, discs, neighbour lists with their contact history, bonds and counters: a
    // simulator restored from them continues bitwise as this one does, on any thread count (the
    // results never depend on it). load_state builds one with the saved options (threads: the
    // saved count, or `threads` if >= 0); restore_state loads into this simulator, whose effects
    // must match (a delta run builds its simulator from its scene first). Bad or inconsistent
    // archives throw SEDEM_ERR_INVALID_ARGUMENT and leave nothing half-loaded in a new simulator.
    void save_state(StateArchive &a) const;
    static std::unique_ptr<Simulation> load_state(StateArchive &a, int threads = -1);
    void restore_state(StateArchive &a);

    // A host's cancel test (sedem_set_cancel_callback): polled between steps at least every
    // poll_s of wall time while stepping; true stops the stepping call with SEDEM_ERR_CANCELLED
    // at the whole step reached. Empty: never polled.
    void set_cancel(std::function<bool()> cancel, double poll_s = 0.1) { cancel_ = std::move(cancel); cancel_poll_s_ = poll_s; }

    // For stability tests only: step with a time step the limit check would refuse.
    void step_unchecked(std::uint64_t n, double dt);

    // The stepping loop, one instantiation per effect combination (stepper.hpp).
    template <std::uint32_t Mask> struct Stepper;
    // Its entry points for one combination: each combination is explicitly instantiated in a unit
    // of its own (stepper_effects.cpp.in), which stepper_table.cpp links to by address.
    template <std::uint32_t Mask> static void step_with(Simulation &s, std::uint64_t nsteps, double dt);
    template <std::uint32_t Mask> static void forces_with(Simulation &s);
    // Effects whose loops this build has (CMake SEDEM_COMPILED_EFFECTS; all by default).
    static std::uint32_t compiled_effects();

private:
    // tests/unit/test_neighbours.cpp drives the two ways of carrying contact history through a
    // rebuild directly, to check that they give the same lists.
    friend struct RebuildProbe;
    // The row of disc `id`, or -1 (a binary search of id_order()).
    std::int64_t row_of(std::uint64_t id) const;
    double mass_min() const;
    double stiffness_bound() const;  // the largest material_stiffness
    double material_stiffness(const Material &m, double mu_r) const;
    double rolling_friction_max() const;
    // With an explicit time step and discs: refuses (SEDEM_ERR_UNSTABLE_TIME_STEP, the message
    // beginning with `what`) a change that would make the bound stiffness k.
    void check_explicit_step(double k, const std::string &what) const;
    double limit_for(double m_min, double k) const;
    void run(std::uint64_t n, double dt);
    void run_unguarded(std::uint64_t n, double dt);
    // The guard: a copy of the mutable state at the last check that passed, the check itself.
    struct Checkpoint;
    void save_checkpoint(Checkpoint &c) const;
    void restore_checkpoint(const Checkpoint &c);
    bool check_state(double speed_ref, Instability &found, double &speed_max) const;
    double max_speed() const;
    void rebuild();
    void join_polyline_ends(int body, std::int32_t first, std::int32_t last);
    static void walk_options(StateArchive &a, SimulationOptions &o);
    void walk_state(StateArchive &a);  // saves or loads (a.loading()) every stored member
    // Bonds: rows of their discs looked up again (bonds of discs no longer present dropped) and
    // each row's bonds listed; breaks found by the passes moved to bond_breaks_.
    void refresh_bonds();
    void settle_bonds();
    bond::Params resolve_bond(std::uint64_t a_row, std::uint64_t b_row, const bond::Params &spec) const;
    void add_bonds_at(std::size_t n, const std::uint64_t *a, const std::uint64_t *b, const bond::Params &spec,
                      bool stress_free);
    void snapshot_history();  // key live contacts by disc ids before rows change
    // Whether a disc that moved max_disc_disp (m) since the last build, or a wall segment that
    // moved segment_disp (m; segment_displacement()), may have closed the skin.
    bool needs_rebuild(double max_disc_disp, double segment_disp) const;
    double segment_displacement() const;  // 0 without body motion

    SimulationOptions opt_;
    int threads_ = 1;
    // Threads for a loop over `items` independent pieces of work: a team of two from 1,024 discs
    // (when a pile has two blocks of rows), more at 512 items a thread; below that a fork/join
    // costs more than it saves, and on a shared machine (ctest -j, a host model's own threads)
    // idle team members wait on descheduled peers. (With a team only from 2,048 discs, Exp 1's
    // stretch at 1,050-2,060 discs ran on one thread; on two it is 1.14-1.70x faster.)
    // Results do not depend on the team size (every loop writes each item once, forces are
    // gathered per disc).
    static constexpr std::int64_t kMinItemsPerThread = PairList::small_block_rows / 2;
    int team(std::int64_t items) const {
        const std::int64_t t = items / kMinItemsPerThread;
        return t <= 1 ? 1 : static_cast<int>(std::min<std::int64_t>(threads_, t));
    }
    ParticleStore p_;
    PairList pairs_;
    WallList walls_;
    std::vector<Material> materials_;
    ContactTable table_;
    std::vector<Body> bodies_;
    BodyArrays body_arrays_;  // bodies_ as arrays for the force pass, refreshed by each pass with walls
    Segments segments_;
    BondStore bonds_;  // empty without the bonds effect
    std::vector<BondBreak> bond_breaks_;
    double bond_released_ = 0.0;  // elastic energy of broken bonds (J/m), counted as dissipated
    std::uint64_t bonds_dropped_ = 0;

    double time_ = 0.0;
    std::uint64_t steps_ = 0;
    double dt_explicit_ = 0.0;
    double skin_ = 0.0;
    std::uint64_t next_id_ = 0, lost_ = 0, rebuilds_ = 0, blocks_taken_over_ = 0;
    double dissipated_removed_ = 0.0;  // dissipation of discs no longer present
    bool lists_valid_ = false, forces_valid_ = false;
    // Live contact history keyed by disc ids, taken when the lists stop matching the rows.
    using ContactHistory = std::array<double, max_contact_history>;  // one contact's, first history_size used
    struct PairHistory { std::uint64_t a, b; ContactHistory h; bool operator<(const PairHistory &o) const { return a < o.a || (a == o.a && b < o.b); } };
    struct WallHistory { std::uint64_t id; std::uint32_t seg; ContactHistory h; std::int8_t side; bool operator<(const WallHistory &o) const { return id < o.id || (id == o.id && seg < o.seg); } };
    std::vector<PairHistory> hist_pairs_;
    std::vector<WallHistory> hist_walls_;
    Instability instability_;
    bool in_guarded_run_ = false;  // rebuild() reports a non-finite disc instead of removing it
    std::function<bool()> cancel_;
    double cancel_poll_s_ = 0.1;
    // Steps per chunk between polls, adapted so that a chunk takes about half the poll interval.
    std::uint64_t cancel_chunk_ = 1;
    double cancel_since_ = 0.0;  // wall seconds stepped since the host's test was last called
    void poll_cancel(double chunk_seconds, std::uint64_t chunk_steps);
    mutable std::vector<std::uint32_t> id_order_;
    mutable bool id_order_valid_ = false;

public:
    using StepFn = void (*)(Simulation &, std::uint64_t, double);
    using ForceFn = void (*)(Simulation &);

    // A touching contact's elastic energy (J/m) from its parameters, overlap (m) and history.
    // (parameters, rolling friction, rolling radius (m), overlap (m), history, its slot stride)
    using EnergyFn = double (*)(const ContactParams &, double, double, double, const double *, std::size_t);

private:
    StepFn step_fn_;
    ForceFn force_fn_;
    EnergyFn elastic_energy_;
    static const std::array<StepFn, 1u << effect::count> step_table_;
    static const std::array<ForceFn, 1u << effect::count> force_table_;
    static const std::array<EnergyFn, 1u << effect::count> elastic_energy_table_;
};

}  // namespace sedem
