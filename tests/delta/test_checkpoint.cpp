// Checkpoint and restart (core/state_archive.hpp, io/state_file.hpp, delta::resume_run): a state
// saved, loaded and continued gives bitwise the results of the run that never stopped, on any
// thread count; damaged, truncated and foreign files are refused with a message.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "delta/delta_run.hpp"
#include "io/run_output.hpp"
#include "io/state_file.hpp"
#include "../unit/helpers.hpp"

using namespace sedem;
using namespace sedem::test;
namespace fs = std::filesystem;

namespace {

std::string temp_dir(const std::string &name) {
    const fs::path d = fs::temp_directory_path() / ("sedem_checkpoint_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string();
}

// Bitwise equality of two arrays (NaN equal to NaN of the same bits).
template <class T> ::testing::AssertionResult same_bits(const char *what, const std::vector<T> &a, const std::vector<T> &b) {
    if (a.size() != b.size())
        return ::testing::AssertionFailure() << what << ": " << a.size() << " against " << b.size() << " values";
    if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
        std::size_t k = 0;
        while (std::memcmp(&a[k], &b[k], sizeof(T)) == 0) ++k;
        return ::testing::AssertionFailure() << what << " differs first at " << k << ": " << a[k] << " against " << b[k];
    }
    return ::testing::AssertionSuccess();
}

// A block of 2,400 bonded, rotating discs dropped onto a floor that slides, with energy tracking:
// bonds break, contacts slip and roll, rows are reordered by rebuilds.
std::unique_ptr<Simulation> dropped_block(int threads) {
    SimulationOptions o = options(effect::bonds | effect::viscous_damping | effect::rotation | effect::rolling_resistance |
                                      effect::energy_tracking | effect::body_motion,
                                  -9.81, 50.0);
    o.threads = threads;
    auto sim = std::make_unique<Simulation>(o);
    Material m = material(1e8, 1e8 * 2 / 7, 0.5);
    m.rolling_friction = 0.1;
    sim->add_material(m);
    const int body = sim->add_body(0.5);
    add_segment(*sim, body, -200.0, 0.0, 200.0, 0.0);
    sim->set_body_motion(body, 0.5, 0.0, 0.0, 0.0, 0.0);
    std::vector<double> xy, r;
    for (int row = 0; row < 40; ++row)
        for (int col = 0; col < 60; ++col) {
            const double s = 1.0 - 1e-9;
            xy.push_back(s * (col * 2.0 + (row % 2) * 1.0) - 60.0);
            xy.push_back(10.0 + s * row * std::sqrt(3.0));
            r.push_back(1.0);
        }
    std::vector<std::int32_t> mat(r.size(), 0);
    std::vector<std::uint64_t> ids(r.size());
    sim->add_discs(r.size(), xy.data(), r.data(), mat.data(), nullptr, ids.data());
    bond::Params p;
    p.tensile = 5e4;
    p.shear = 5e4;
    sim->bond_touching(ids.size(), ids.data(), -1, 0.0, p);
    return sim;
}

void expect_same_simulation(const Simulation &a, const Simulation &b) {
    const ParticleStore &p = a.particles(), &q = b.particles();
    EXPECT_TRUE(same_bits("id", p.id, q.id));
    EXPECT_TRUE(same_bits("x", p.x, q.x));
    EXPECT_TRUE(same_bits("y", p.y, q.y));
    EXPECT_TRUE(same_bits("vx", p.vx, q.vx));
    EXPECT_TRUE(same_bits("vy", p.vy, q.vy));
    EXPECT_TRUE(same_bits("fx", p.fx, q.fx));
    EXPECT_TRUE(same_bits("omega", p.omega, q.omega));
    EXPECT_TRUE(same_bits("angle", p.angle, q.angle));
    EXPECT_TRUE(same_bits("dissipated", p.dissipated, q.dissipated));
    EXPECT_TRUE(same_bits("bonds us", a.bonds().us, b.bonds().us));
    ASSERT_EQ(a.bond_breaks().size(), b.bond_breaks().size());
    for (std::size_t k = 0; k < a.bond_breaks().size(); ++k) {
        EXPECT_EQ(a.bond_breaks()[k].time, b.bond_breaks()[k].time);
        EXPECT_EQ(a.bond_breaks()[k].a, b.bond_breaks()[k].a);
    }
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.step_count(), b.step_count());
    EXPECT_EQ(a.rebuild_count(), b.rebuild_count());
    const Diagnostics da = a.diagnostics(), db = b.diagnostics();
    EXPECT_TRUE(same_bits("energies", std::vector<double>{da.kinetic, da.elastic, da.gravitational, da.dissipated},
                          std::vector<double>{db.kinetic, db.elastic, db.gravitational, db.dissipated}));
}

}  // namespace

TEST(Checkpoint, SimulatorContinuesBitwiseOnAnyThreadCount) {
    const std::string dir = temp_dir("sim");
    const std::string path = dir + "/state.h5";
    auto run = dropped_block(2);
    run->advance(1.5);  // the block has hit the floor: contacts with history, broken bonds
    ASSERT_GT(run->bond_breaks().size(), 0u);
    io::save_simulation(*run, path);
    run->advance(1.5);
    ASSERT_GT(run->rebuild_count(), 2u);
    for (int threads : {1, 2}) {
        SCOPED_TRACE(threads);
        auto loaded = io::load_simulation(path, threads);
        EXPECT_EQ(loaded->threads(), threads);
        EXPECT_EQ(loaded->effects(), run->effects());
        loaded->advance(1.5);
        expect_same_simulation(*run, *loaded);
    }
    fs::remove_all(dir);
}

TEST(Checkpoint, SavingDoesNotChangeTheRun) {
    const std::string dir = temp_dir("nochange");
    auto a = dropped_block(1), b = dropped_block(1);
    a->advance(1.0);
    b->advance(1.0);
    io::save_simulation(*b, dir + "/state.h5");
    a->advance(0.5);
    b->advance(0.5);
    expect_same_simulation(*a, *b);
    fs::remove_all(dir);
}

namespace {
// A small fault-bounded basin with every piece of run state a delta keeps: rotation with rolling
// resistance, cohesive packages, lithification, strain windows and cumulative strain.
scene::SceneSpec rich_scene() {
    scene::SceneSpec s;
    s.domain_min = {-600, -1500};
    s.domain_max = {1600, 600};
    s.viscous_damping = 1e5;
    s.effects = {"viscous_damping", "body_motion", "rotation", "rolling_resistance", "bonds", "strain_tracking",
                 "cumulative_strain"};
    s.threads = 2;
    s.seed = 7;
    scene::MaterialSpec m;
    m.name = "gravel";
    m.normal_stiffness = 1e9;
    m.shear_stiffness = 2.0 / 7.0 * 1e9;
    m.friction = 0.3;
    m.rolling_friction = 0.1;
    scene::MaterialSpec mud = m;
    mud.name = "mud";
    mud.cohesive = true;
    mud.bond.tensile_strength = 2e6;
    mud.bond.shear_strength = 2e6;
    mud.bond.max_gap_m = 1.0;
    s.materials = {m, mud};
    scene::BodySpec fw;
    fw.name = "footwall";
    fw.polylines = {{{-500, 0}, {0, 0}, {577.35, -1000}}};
    scene::BodySpec hw;
    hw.name = "hanging_wall";
    hw.polylines = {{{46.19, -80}, {1500, -80}, {1500, 400}}};
    s.bodies = {fw, hw};
    s.fault.enabled = true;
    s.fault.hanging_wall = "hanging_wall";
    s.fault.dip_deg = 60;
    s.fault.dip_direction = 1;
    s.fault.slip_rate = {{0.0, 2.0}};
    s.sea_level = {0.0, 0.4};
    s.supply.area_per_ka = 4000.0;
    s.supply.package_interval_ka = 5.0;
    s.supply.radius.distribution = "uniform";
    s.supply.radius.min = 8.0;
    s.supply.radius.max = 12.0;
    s.supply.material = "gravel";
    s.supply.material_windows = {{"mud", 15.0, 10.0, 0.0}};
    s.lithification.enabled = true;
    s.lithification.age_ka = 20.0;
    s.lithification.bond.tensile_strength = 1e6;
    s.lithification.bond.shear_strength = 1e6;
    s.lithification.bond.max_gap_m = 1.0;
    s.time.duration_ka = 40.0;
    s.time.model_seconds_per_ka = 1.0;
    s.time.settle_model_seconds = 2.0;
    s.time.output_ka = {10.0, 20.0, 30.0, 40.0};
    s.time.packet_ka = 10.0;
    s.analysis.strain_window_ka = 5.0;
    return s;
}

void expect_same_run_files(const std::string &a, const std::string &b) {
    const std::size_t n = io::snapshot_count(a);
    ASSERT_EQ(n, io::snapshot_count(b));
    for (std::size_t k = 0; k < n; ++k) {
        SCOPED_TRACE("snapshot " + std::to_string(k));
        const io::SnapshotData s = io::read_snapshot(a, k), t = io::read_snapshot(b, k);
        EXPECT_EQ(s.time_ka, t.time_ka);
        EXPECT_EQ(s.model_time_s, t.model_time_s);
        EXPECT_EQ(s.step, t.step);
        EXPECT_TRUE(same_bits("id", s.id, t.id));
        EXPECT_TRUE(same_bits("x", s.x, t.x));
        EXPECT_TRUE(same_bits("z", s.z, t.z));
        EXPECT_TRUE(same_bits("vx", s.vx, t.vx));
        EXPECT_TRUE(same_bits("deposition_time_ka", s.deposition_time_ka, t.deposition_time_ka));
        EXPECT_TRUE(same_bits("material", s.material, t.material));
        EXPECT_TRUE(same_bits("segments", s.segments, t.segments));
        EXPECT_TRUE(same_bits("lithified", s.lithified, t.lithified));
        ASSERT_EQ(s.strain.has_value(), t.strain.has_value());
        if (s.strain) EXPECT_TRUE(same_bits("strain max_shear", s.strain->max_shear, t.strain->max_shear));
        ASSERT_TRUE(s.cumulative_strain && t.cumulative_strain);
        EXPECT_TRUE(same_bits("cumulative max_shear", s.cumulative_strain->max_shear, t.cumulative_strain->max_shear));
        ASSERT_TRUE(s.bonds && t.bonds);
        EXPECT_TRUE(same_bits("bond pairs", s.bonds->pairs, t.bonds->pairs));
        EXPECT_TRUE(same_bits("bond tension", s.bonds->tension, t.bonds->tension));
        EXPECT_TRUE(same_bits("break pairs", s.bonds->break_pairs, t.bonds->break_pairs));
        ASSERT_TRUE(s.profile && t.profile);
        EXPECT_TRUE(same_bits("profile z", s.profile->z, t.profile->z));
    }
}
}  // namespace

TEST(Checkpoint, StoppedDeltaRunResumesBitwise) {
    const std::string whole = temp_dir("whole"), parts = temp_dir("parts");
    const scene::SceneSpec spec = rich_scene();
    auto a = delta::run_scene(spec, whole);
    ASSERT_GT(a->simulation().disc_count(), 200u);
    ASSERT_GT(a->simulation().bonds().size() + a->simulation().bond_breaks().size(), 0u) << "the scene should bond";

    // Stopped at 25 ka (between outputs): the run file gets an interrupted snapshot, which the
    // resumed run replaces.
    delta::RunControl ctl;
    ctl.until_ka = 25.0;
    delta::RunOutcome stopped;
    auto b = delta::run_scene(spec, parts, {}, {}, ctl, &stopped);
    EXPECT_TRUE(stopped.stopped);
    EXPECT_NEAR(b->time_ka(), 25.0, 1e-9);
    EXPECT_EQ(io::snapshot_count(parts + "/run.h5"), 3u);  // 10, 20 and the interrupted 25
    b.reset();
    delta::RunOutcome resumed;
    auto c = delta::resume_run(parts, 1, {}, {}, {-1.0, INFINITY}, &resumed);
    EXPECT_NEAR(resumed.resumed_from_ka, 25.0, 1e-9);
    EXPECT_EQ(resumed.snapshots_dropped, 1u);
    EXPECT_FALSE(resumed.stopped);
    EXPECT_EQ(c->simulation().threads(), 1);
    expect_same_run_files(whole + "/run.h5", parts + "/run.h5");
    expect_same_simulation(a->simulation(), c->simulation());
    EXPECT_EQ(a->area_placed_m2(), c->area_placed_m2());
    EXPECT_EQ(a->area_carried_m2(), c->area_carried_m2());
    EXPECT_EQ(a->packages().size(), c->packages().size());
    fs::remove_all(whole);
    fs::remove_all(parts);
}

TEST(Checkpoint, PeriodicCheckpointsAndHostChangesCarryOver) {
    const std::string dir = temp_dir("periodic");
    scene::SceneSpec spec = rich_scene();
    spec.time.duration_ka = 20.0;
    spec.time.output_ka = {20.0};
    delta::RunControl ctl;
    ctl.checkpoint_every_ka = 10.0;
    delta::RunOutcome out;
    delta::run_scene(spec, dir, {}, {}, ctl, &out);
    EXPECT_FALSE(out.stopped);
    EXPECT_EQ(out.checkpoints, 2u);  // at 10 and 20 ka
    double every = 0;
    auto done = delta::load_checkpoint(delta::checkpoint_path(dir), -1, &every);
    EXPECT_EQ(every, 10.0);
    EXPECT_NEAR(done->time_ka(), 20.0, 1e-9);

    // A host's changes (sea level held, supply and slip rates) are part of the saved state.
    ctl.until_ka = 10.0;
    auto run = delta::run_scene(spec, dir, {}, {}, ctl);
    run->set_sea_level(12.5);
    run->set_supply_rate(1234.0);
    run->set_slip_rate(3.0);
    delta::save_checkpoint(*run, dir + "/host.h5");
    auto back = delta::load_checkpoint(dir + "/host.h5");
    EXPECT_EQ(back->sea_level_m(), 12.5);
    EXPECT_EQ(back->supply_rate(), 1234.0);
    EXPECT_EQ(back->slip_rate_at(back->time_ka()), 3.0);
    EXPECT_EQ(back->spec().source_text, run->spec().source_text);
    // A rate set at the end of the run (where a scene may not start one) saves and loads too.
    done->set_slip_rate(5.0);
    delta::save_checkpoint(*done, dir + "/end.h5");
    EXPECT_NO_THROW(delta::load_checkpoint(dir + "/end.h5"));
    fs::remove_all(dir);
}

namespace {
void expect_refused(const std::string &path, const std::string &why) {
    SCOPED_TRACE(why);
    try {
        io::load_simulation(path);
        ADD_FAILURE() << "loaded a " << why << " file";
    } catch (const Error &e) {
        EXPECT_EQ(e.status, SEDEM_ERR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}
}  // namespace

TEST(Checkpoint, DamagedOrForeignFilesAreRefused) {
    const std::string dir = temp_dir("damaged");
    const std::string good = dir + "/good.h5";
    auto sim = dropped_block(1);
    sim->advance(0.2);
    io::save_simulation(*sim, good);
    ASSERT_NO_THROW(io::load_simulation(good));
    const auto size = fs::file_size(good);
    ASSERT_GT(size, 100000u);

    expect_refused(dir + "/missing.h5", "missing");
    {
        std::ofstream(dir + "/text.h5") << "not an HDF5 file\n";
        expect_refused(dir + "/text.h5", "text");
    }
    {
        const std::string p = dir + "/truncated.h5";
        fs::copy_file(good, p);
        fs::resize_file(p, size / 2);
        expect_refused(p, "truncated");
    }
    {
        // The middle half overwritten: the datasets' checksums no longer match.
        const std::string p = dir + "/corrupted.h5";
        fs::copy_file(good, p);
        std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(size / 4));
        const std::vector<char> junk(size / 2, '\x5a');
        f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
        f.close();
        expect_refused(p, "corrupted");
    }
    {
        const std::string p = dir + "/version.h5";
        fs::copy_file(good, p);
        const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(f, 0);
        const hid_t a = H5Aopen(f, "checkpoint_version", H5P_DEFAULT);
        const std::int64_t v = io::kCheckpointVersion + 1;
        ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT64, &v), 0);
        H5Aclose(a);
        H5Fclose(f);
        expect_refused(p, "newer version");
        try {
            io::load_simulation(p);
        } catch (const Error &e) {
            EXPECT_NE(std::string(e.what()).find("checkpoint_version"), std::string::npos) << e.what();
        }
    }
    {
        // A run file is not a checkpoint; a delta run's checkpoint is not a simulator's.
        const std::string run_dir = dir + "/run";
        scene::SceneSpec spec = rich_scene();
        spec.time.duration_ka = 5.0;
        spec.time.output_ka = {5.0};
        auto r = delta::run_scene(spec, run_dir);
        expect_refused(run_dir + "/run.h5", "run file");
        delta::save_checkpoint(*r, dir + "/scene.h5");
        expect_refused(dir + "/scene.h5", "scene checkpoint");
        EXPECT_THROW(delta::load_checkpoint(good), Error);  // and the other way round
    }
    // A failed save leaves the earlier file.
    EXPECT_THROW(io::save_simulation(*sim, dir + "/no/such/dir/state.h5"), Error);
    EXPECT_NO_THROW(io::load_simulation(good));
    fs::remove_all(dir);
}

// The run file records how the run ended: completed, stopped at its time, or failed with the
// error (here a host callback that throws).
TEST(Checkpoint, RunFileSaysHowTheRunEnded) {
    const std::string dir = temp_dir("status");
    scene::SceneSpec spec = rich_scene();
    spec.time.duration_ka = 20.0;
    spec.time.output_ka = {10.0, 20.0};
    delta::run_scene(spec, dir + "/done");
    EXPECT_EQ(io::read_metadata(dir + "/done/run.h5").status, "completed");
    delta::RunControl ctl;
    ctl.until_ka = 10.0;
    delta::run_scene(spec, dir + "/stopped", {}, {}, ctl);
    EXPECT_EQ(io::read_metadata(dir + "/stopped/run.h5").status, "stopped at 10 ka");
    // The stop test is also polled as a cancel test while stepping (every 0.1 s of wall time), so
    // it throws once the progress callback has seen the run past its 10 ka output, not at a count
    // of calls that depends on the machine's speed.
    bool past_output = false;
    EXPECT_THROW(delta::run_scene(
                     spec, dir + "/failed", [&](const delta::DeltaRun &r) { past_output = r.time_ka() > 10.0 + 1e-9; },
                     [&]() -> bool {
                         if (past_output) throw std::runtime_error("the host gave up");
                         return false;
                     }),
                 std::runtime_error);
    EXPECT_EQ(io::read_metadata(dir + "/failed/run.h5").status, "failed: the host gave up");
    EXPECT_EQ(io::snapshot_count(dir + "/failed/run.h5"), 1u);  // the snapshot at 10 ka, complete
    fs::remove_all(dir);
}
