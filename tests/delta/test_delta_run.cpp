// Delta runs (lib/delta): fault and tilt kinematics, schedules, settle pauses, area balance,
// reproducibility.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/strain.hpp"
#include "core/error.hpp"
#include "delta/delta_run.hpp"
#include "scene/scene_check.hpp"
#include "scene/scene_yaml.hpp"

#include <algorithm>

using namespace sedem;
using namespace sedem::delta;

namespace {
// A small fault-bounded basin at coarse resolution: footwall at z = 0 for x < 0, a 60 degree fault,
// hanging-wall floor at z = -80 m, a far wall at x = 1500 m.
scene::SceneSpec small_fault_scene() {
    scene::SceneSpec s;
    s.domain_min = {-600, -1500};
    s.domain_max = {1600, 600};
    s.viscous_damping = 1e5;
    s.effects = {"viscous_damping", "body_motion"};
    s.threads = 1;
    s.seed = 42;
    scene::MaterialSpec m;
    m.name = "gravel";
    m.normal_stiffness = 1e9;
    m.shear_stiffness = 2.0 / 7.0 * 1e9;
    m.friction = 0.3;
    s.materials = {m};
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
    s.supply.area_per_ka = 1000.0;
    s.supply.package_interval_ka = 10.0;
    s.supply.radius.distribution = "uniform";
    s.supply.radius.min = 20.0;
    s.supply.radius.max = 30.0;
    s.supply.material = "gravel";
    s.time.duration_ka = 60.0;
    s.time.model_seconds_per_ka = 1.0;
    s.time.settle_model_seconds = 2.0;
    s.time.output_ka = {30.0, 60.0};
    s.time.packet_ka = 20.0;
    return s;
}

void hanging_wall_offset(const DeltaRun &r, double &dx, double &dz) {
    // The hanging wall's first vertex started at (46.19, -80).
    const Segments &sg = r.simulation().segments();
    for (std::size_t k = 0; k < sg.size(); ++k)
        if (sg.body[k] == r.hanging_wall_body()) {
            dx = sg.ax[k] - 46.19;
            dz = sg.ay[k] + 80.0;
            return;
        }
}
}  // namespace

// 60 degree fault slipping 2 m/ka: the hanging wall moves 1.000 m across and 1.732 m down per ka.
TEST(DeltaRun, FaultDisplacementPerKa) {
    scene::SceneSpec s = small_fault_scene();
    s.supply.area_per_ka = 0.0;  // kinematics only
    DeltaRun run(s);
    run.run_until(30.0);  // an output time: the clock lands on it exactly
    double dx, dz;
    hanging_wall_offset(run, dx, dz);
    EXPECT_NEAR(dx / 30.0, 1.000, 1e-9);
    EXPECT_NEAR(dz / 30.0, -1.732050808, 1e-9);
    // At a caller's time between events the clock stops on the step grid, up to one step short.
    run.run_until(35.0);
    hanging_wall_offset(run, dx, dz);
    const double dt_ka = run.simulation().time_step() / s.time.model_seconds_per_ka;
    EXPECT_LE(dx, 35.0 * 1.000 + 1e-9);
    EXPECT_GT(dx, (35.0 - dt_ka) * 1.000 - 1e-9);
    EXPECT_DOUBLE_EQ(run.time_ka(), 35.0);
}

// A host that cuts a run into calls ending at arbitrary times (its coupling interval) gets the run
// it would have had in one call, bit for bit, on one thread and on two.
TEST(DeltaRun, HostTimeSlicingLeavesTheRunUnchanged) {
    for (int threads : {1, 2}) {
        SCOPED_TRACE(threads);
        scene::SceneSpec s = small_fault_scene();
        s.threads = threads;
        s.supply.area_per_ka = 3000.0;
        s.supply.radius.min = 10.0;
        s.supply.radius.max = 15.0;
        s.effects.push_back("strain_tracking");
        DeltaRun straight(s), sliced(s);
        straight.run_until(60.0);
        for (double t : {0.0, 3.3333, 7.1, 10.0, 12.345, 29.999, 30.0, 30.0001, 41.0, 59.5, 60.0}) sliced.run_until(t);
        ASSERT_GT(straight.simulation().disc_count(), 300u);
        const ParticleStore &a = straight.simulation().particles(), &b = sliced.simulation().particles();
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(straight.simulation().step_count(), sliced.simulation().step_count());
        EXPECT_EQ(straight.simulation().time(), sliced.simulation().time());
        EXPECT_TRUE(a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy && a.id == b.id);
        EXPECT_EQ(straight.area_placed_m2(), sliced.area_placed_m2());
    }
}

// Slip-rate changes take effect exactly at their time; settle pauses add no slip.
TEST(DeltaRun, SlipRateChangesAtItsTime) {
    scene::SceneSpec s = small_fault_scene();
    s.supply.area_per_ka = 0.0;
    s.fault.slip_rate = {{0.0, 2.0}, {25.0, 4.0}};
    s.time.output_ka = {};
    DeltaRun run(s);
    run.run_until(25.0);
    double dx, dz;
    hanging_wall_offset(run, dx, dz);
    EXPECT_NEAR(dx, 25.0 * 2.0 * 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(run.slip_rate_at(24.999), 2.0);
    EXPECT_DOUBLE_EQ(run.slip_rate_at(25.0), 4.0);
    run.run_until(40.0);
    hanging_wall_offset(run, dx, dz);
    EXPECT_NEAR(dx, (25.0 * 2.0 + 15.0 * 4.0) * 0.5, 1e-9);
}

// A host sets the slip rate (basement motion from a basin model): from then on the fault slips at
// it, and the scene's later rate changes no longer apply; errors change nothing.
TEST(DeltaRun, HostSetsTheSlipRate) {
    scene::SceneSpec s = small_fault_scene();
    s.supply.area_per_ka = 0.0;
    s.fault.slip_rate = {{0.0, 2.0}, {25.0, 4.0}};
    s.time.output_ka = {};
    DeltaRun run(s);
    run.run_until(10.0);
    run.set_slip_rate(6.0);
    EXPECT_DOUBLE_EQ(run.slip_rate_at(10.0), 6.0);
    EXPECT_DOUBLE_EQ(run.slip_rate_at(30.0), 6.0);  // the scene's 4 m/ka from 25 ka is gone
    EXPECT_THROW(run.set_slip_rate(-1.0), Error);
    EXPECT_THROW(run.set_slip_rate(NAN), Error);
    EXPECT_THROW(run.set_tilt_rate(1.0), Error);  // no tilt in this scene
    run.run_until(30.0);
    double dx, dz;
    hanging_wall_offset(run, dx, dz);
    EXPECT_NEAR(dx, (10.0 * 2.0 + 20.0 * 6.0) * 0.5, 1e-9);
    EXPECT_NEAR(dz, -(10.0 * 2.0 + 20.0 * 6.0) * std::sin(M_PI / 3), 1e-9);
    run.set_slip_rate(0.0);  // the fault locks
    run.run_until(40.0);
    double dx2, dz2;
    hanging_wall_offset(run, dx2, dz2);
    EXPECT_NEAR(dx2, dx, 1e-9);
}

// During the settle pause after a package the boundaries stand still and geological time (and
// sea level) does not advance, though model time does.
TEST(DeltaRun, MotionPausedWhileSettling) {
    scene::SceneSpec s = small_fault_scene();
    DeltaRun run(s);
    run.run_until(0.0);  // places package 0 and settles
    ASSERT_EQ(run.packages().size(), 1u);
    EXPECT_TRUE(run.settling());
    EXPECT_NEAR(run.simulation().time(), s.time.settle_model_seconds, 1e-12);
    EXPECT_EQ(run.time_ka(), 0.0);
    double dx, dz;
    hanging_wall_offset(run, dx, dz);
    EXPECT_EQ(dx, 0.0);
    EXPECT_EQ(dz, 0.0);
    EXPECT_GT(run.simulation().disc_count(), 0u);
    run.run_until(10.0);
    hanging_wall_offset(run, dx, dz);
    EXPECT_NEAR(dx, 10.0, 1e-9);  // 10 ka at 2 m/ka, half across
    // model time: two settles plus 10 ka of motion at 1 s/ka
    EXPECT_NEAR(run.simulation().time(), 2 * s.time.settle_model_seconds + 10.0, 1e-9);
}

// Tilt: the body turns by rate x time exactly (settles excluded), about its hinge.
TEST(DeltaRun, TiltAngleExact) {
    scene::SceneSpec s = small_fault_scene();
    s.fault.enabled = false;
    s.supply.area_per_ka = 0.0;
    s.tilt.enabled = true;
    s.tilt.body = "hanging_wall";
    s.tilt.hinge = {46.19, -80};
    s.tilt.rate_deg_per_ka = 17.0 / 500.0;
    DeltaRun run(s);
    run.run_until(50.0);
    const Body &b = run.simulation().body(run.tilt_body());
    EXPECT_NEAR(b.angle, -50.0 * 17.0 / 500.0 * M_PI / 180.0, 1e-12);  // +x side down
    const Segments &sg = run.simulation().segments();
    for (std::size_t k = 0; k < sg.size(); ++k)
        if (sg.body[k] == run.tilt_body()) {
            EXPECT_NEAR(sg.ax[k], 46.19, 1e-9);  // the hinge vertex stays
            EXPECT_NEAR(sg.ay[k], -80.0, 1e-9);
            break;
        }
}

// Deposited area equals supplied area to within one disc over the run; every disc is recorded
// with its deposition time, package and packet.
TEST(DeltaRun, AreaBalanceAndRecords) {
    const scene::SceneSpec s = small_fault_scene();
    DeltaRun run(s);
    std::vector<double> outputs;
    run.run_until(60.0, [&](double t) { outputs.push_back(t); });
    EXPECT_EQ(outputs, (std::vector<double>{30.0, 60.0}));
    EXPECT_EQ(run.packages().size(), 6u);  // at 0, 10, ..., 50 ka
    EXPECT_NEAR(run.area_supplied_m2(), 60.0 * 1000.0, 1e-6);
    EXPECT_LT(std::fabs(run.area_placed_m2() - run.area_supplied_m2()), M_PI * 30.0 * 30.0);
    EXPECT_EQ(run.area_unplaced_m2(), 0.0);
    const io::SnapshotData snap = run.snapshot();
    ASSERT_EQ(snap.id.size(), run.simulation().disc_count());
    for (std::size_t k = 0; k < snap.id.size(); ++k) {
        EXPECT_EQ(snap.deposition_time_ka[k], 10.0 * snap.package[k]);
        EXPECT_EQ(snap.packet[k], static_cast<int>(snap.deposition_time_ka[k] / 20.0));
    }
}

// A host's cancel test stops run_until at a whole step (inside motion or inside a settle pause);
// calling again goes on, and the run ends bit for bit as the one never cancelled.
TEST(DeltaRun, CancelledRunsContinueUnchanged) {
    scene::SceneSpec s = small_fault_scene();
    s.supply.area_per_ka = 3000.0;
    s.supply.radius.min = 10.0;
    s.supply.radius.max = 15.0;
    DeltaRun straight(s), cut(s);
    straight.run_until(60.0);
    int polls = 0, cancels = 0;
    cut.simulation().set_cancel([&] { return ++polls % 7 == 0; }, 0.0);  // every 7th poll
    for (int attempt = 0; attempt < 100000; ++attempt) {
        try {
            cut.run_until(60.0);
            break;
        } catch (const Error &e) {
            ASSERT_EQ(e.status, SEDEM_ERR_CANCELLED) << e.what();
            ++cancels;
        }
    }
    ASSERT_GT(cancels, 20);
    EXPECT_DOUBLE_EQ(cut.time_ka(), 60.0);
    const ParticleStore &a = straight.simulation().particles(), &b = cut.simulation().particles();
    EXPECT_EQ(straight.simulation().step_count(), cut.simulation().step_count());
    EXPECT_TRUE(a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy && a.id == b.id);
    EXPECT_EQ(straight.packages().size(), cut.packages().size());
}

// A host's supply of the last interval, which no package follows, is carried and reported, not
// dropped: supplied = placed + unplaced + carried, and supplied holds every rate the host set.
TEST(DeltaRun, HostSupplyOfTheLastIntervalIsCarried) {
    const scene::SceneSpec s = small_fault_scene();  // packages every 10 ka to 60 ka
    DeltaRun run(s);
    run.run_until(0.0);  // the scene's first package, at its own rate (1000 m^2/ka)
    double host_total = 0.0;
    for (int k = 1; k <= 6; ++k) {
        const double rate = 500.0 * k;  // m^2/ka over [10(k-1), 10k] ka
        run.set_supply_rate(rate);
        host_total += rate * 10.0;
        run.run_until(10.0 * k);
    }
    EXPECT_NEAR(run.area_supplied_m2(), 1000.0 * 10.0 + host_total, 1e-6);
    EXPECT_NEAR(run.area_placed_m2() + run.area_unplaced_m2() + run.area_carried_m2(), run.area_supplied_m2(), 1e-6);
    // The last rate's 30,000 m^2 is carried, less the overshoot of the last package placed.
    EXPECT_GT(run.area_carried_m2(), 3000.0 * 10.0 - M_PI * 30.0 * 30.0);
    run.run_until(60.0);  // counted once
    EXPECT_NEAR(run.area_supplied_m2(), 1000.0 * 10.0 + host_total, 1e-6);
    // A scene without a host's rate supplies rate x duration, as before.
    DeltaRun plain(s);
    plain.run_until(60.0);
    EXPECT_NEAR(plain.area_supplied_m2(), 60.0 * 1000.0, 1e-6);
}

TEST(DeltaRun, SameSeedSameRun) {
    const scene::SceneSpec s = small_fault_scene();
    DeltaRun a(s), b(s);
    a.run_until(30.0);
    b.run_until(30.0);
    const io::SnapshotData sa = a.snapshot(), sb = b.snapshot();
    ASSERT_EQ(sa.x.size(), sb.x.size());
    EXPECT_EQ(sa.x, sb.x);
    EXPECT_EQ(sa.z, sb.z);
    scene::SceneSpec other = s;
    other.seed = 43;
    DeltaRun c(other);
    c.run_until(30.0);
    EXPECT_NE(c.snapshot().x, sa.x);
}

// Material windows: the packages whose time lies in a window are made of its material, the rest of
// the supply's; the snapshot says which disc is which, and the time step is fixed by the lightest
// disc either material can deliver.
TEST(DeltaRun, MaterialWindowsGiveEachPackageItsMaterial) {
    scene::SceneSpec s = small_fault_scene();
    scene::MaterialSpec mud = s.materials[0];
    mud.name = "mud";
    mud.density = 1800.0;
    mud.friction = 0.1;
    s.materials.push_back(mud);
    s.supply.material_windows = {{"mud", 10.0, 10.0, 30.0}};  // packages at 10 and 40 ka
    DeltaRun run(s);
    EXPECT_NEAR(run.simulation().time_step(), s.time.time_step_safety * std::sqrt(1800.0 * M_PI * 400.0 / 1e9), 1e-12);
    run.run_until(60.0);
    const io::SnapshotData snap = run.snapshot();
    std::size_t muds = 0;
    for (std::size_t k = 0; k < snap.id.size(); ++k) {
        const double t = snap.deposition_time_ka[k];
        const bool in_window = t == 10.0 || t == 40.0;
        EXPECT_EQ(snap.material[k], in_window ? 1 : 0) << "disc deposited at " << t << " ka";
        muds += snap.material[k] == 1;
    }
    EXPECT_GT(muds, 0u);
    EXPECT_LT(muds, snap.id.size());
    // The example scene runs the same rule: mud every 80 ka for 10 ka.
    const scene::SceneSpec ex = scene::parse_scene_file(std::string(SEDEM_SCENES_DIR) + "/demo_mud_packets.yaml");
    ASSERT_EQ(ex.supply.material_windows.size(), 1u);
    for (const double t : {75.0, 80.0, 85.0, 90.0, 155.0, 160.0, 165.0, 170.0})
        EXPECT_EQ(ex.supply.material_at(t), (t == 80.0 || t == 85.0 || t == 160.0 || t == 165.0) ? "mud" : "sediment")
            << t << " ka";
}

// A cohesive material: at the end of each of its packages' settle pause the package bonds to the
// discs of its material it touches (and to nothing else); the snapshots carry the bonds and the
// breaks since the previous output.
TEST(DeltaRun, CohesivePackagesBondToTheirOwnMaterial) {
    scene::SceneSpec s = small_fault_scene();
    s.effects.push_back("bonds");
    scene::MaterialSpec mud = s.materials[0];
    mud.name = "mud";
    mud.cohesive = true;
    mud.bond.tensile_strength = 1e9;  // 30 x a disc's weight
    mud.bond.shear_strength = 1e9;
    mud.bond.max_gap_m = 2.0;  // the package is still settling: pairs up to 2 m apart bond
    s.materials.push_back(mud);
    s.supply.area_per_ka = 4000.0;
    s.supply.material_windows = {{"mud", 20.0, 20.0, 0.0}};  // packages at 20 and 30 ka
    DeltaRun run(s);
    std::vector<io::SnapshotData> snaps;
    run.run_until(60.0, [&](double) { snaps.push_back(run.snapshot()); });
    ASSERT_EQ(snaps.size(), 2u);
    const io::SnapshotData &snap = snaps.back();
    ASSERT_TRUE(snap.bonds.has_value());
    const auto &b = *snap.bonds;
    ASSERT_GT(b.tension.size(), 10u) << "the mud packages should bond; broken " << b.broken_total << " dropped " << b.dropped_total;
    std::map<std::uint64_t, std::int32_t> mat;
    for (std::size_t k = 0; k < snap.id.size(); ++k) mat[snap.id[k]] = snap.material[k];
    for (std::size_t k = 0; k < b.tension.size(); ++k) {
        EXPECT_EQ(mat.at(b.pairs[2 * k]), 1);
        EXPECT_EQ(mat.at(b.pairs[2 * k + 1]), 1);
    }
    // Every bond (and every break) is of the run's own simulator; the breaks are split between
    // the outputs without overlap.
    std::uint64_t intact = run.simulation().bonds().size();
    EXPECT_EQ(intact, b.tension.size());
    EXPECT_EQ(b.broken_total, snaps[0].bonds->break_time_s.size() + b.break_time_s.size());
    EXPECT_EQ(b.broken_total, run.simulation().bond_breaks().size());
    // Without the effect, a cohesive material is refused with the reason.
    scene::SceneSpec off = s;
    off.effects.pop_back();
    EXPECT_THROW(DeltaRun{off}, Error);
}

// Lithification: a disc bonds to its lithified neighbours once it is age_ka old; the youngest
// discs stay loose, and a disc once lithified is never bonded again by it.
TEST(DeltaRun, LithificationBondsDiscsThatComeOfAge) {
    scene::SceneSpec s = small_fault_scene();
    s.effects.push_back("bonds");
    s.lithification.enabled = true;
    s.supply.area_per_ka = 4000.0;
    s.lithification.age_ka = 25.0;
    s.lithification.bond.tensile_strength = 1e8;
    s.lithification.bond.shear_strength = 1e8;
    s.lithification.bond.max_gap_m = 2.0;
    DeltaRun run(s);
    io::SnapshotData snap;
    run.run_until(60.0, [&](double) { snap = run.snapshot(); });
    ASSERT_EQ(snap.lithified.size(), snap.id.size());
    std::map<std::uint64_t, bool> lith;
    std::size_t n_lith = 0;
    for (std::size_t k = 0; k < snap.id.size(); ++k) {
        // The last package that can lithify is the one at 50 ka, checking discs of <= 25 ka.
        const bool old = snap.deposition_time_ka[k] <= 50.0 - 25.0 + 1e-9;
        EXPECT_EQ(snap.lithified[k] != 0, old) << "disc deposited at " << snap.deposition_time_ka[k] << " ka";
        lith[snap.id[k]] = snap.lithified[k] != 0;
        n_lith += snap.lithified[k] != 0;
    }
    ASSERT_GT(n_lith, 5u);
    ASSERT_TRUE(snap.bonds.has_value());
    EXPECT_GT(snap.bonds->tension.size(), n_lith / 2);
    for (std::size_t k = 0; k < snap.bonds->tension.size(); ++k) {
        EXPECT_TRUE(lith.at(snap.bonds->pairs[2 * k]));
        EXPECT_TRUE(lith.at(snap.bonds->pairs[2 * k + 1]));
    }
}

// The scene's time-step factor sets dt from the smallest disc the supply can deliver and the
// stiffest contact: dt = factor x sqrt(m_min / K_n), m_min = rho pi r_min^2.
TEST(DeltaRun, TimeStepFromSceneFactor) {
    for (double factor : {0.1, 0.25}) {
        scene::SceneSpec s = small_fault_scene();
        s.time.time_step_safety = factor;
        DeltaRun run(s);
        const double m_min = s.materials[0].density * M_PI * 20.0 * 20.0;
        EXPECT_NEAR(run.simulation().time_step(), factor * std::sqrt(m_min / 1e9), 1e-12);
    }
}

// strain_tracking: each output carries the strain since the state exactly strain_window_ka
// before it, the profile and the front; without the effect no strain block is written.
TEST(DeltaRun, SnapshotsCarryStrainOverTheWindow) {
    scene::SceneSpec s = small_fault_scene();
    s.effects.push_back("strain_tracking");
    s.analysis.strain_window_ka = 1.5;
    s.supply.area_per_ka = 4000.0;  // a package every ka, so one lands inside the window
    s.supply.package_interval_ka = 1.0;
    s.time.output_ka = {30.0};
    s.time.duration_ka = 30.0;
    DeltaRun run(s);
    ASSERT_TRUE(run.strain_tracking());
    run.run_until(28.5);
    const Simulation &sim = run.simulation();
    std::vector<std::uint64_t> ids;
    std::vector<double> xz;
    for (std::uint32_t row : sim.id_order()) {
        ids.push_back(sim.particles().id[row]);
        xz.push_back(sim.particles().x[row]);
        xz.push_back(sim.particles().y[row]);
    }
    ASSERT_GT(ids.size(), 20u);
    io::SnapshotData snap;
    run.run_until(30.0, [&](double) { snap = run.snapshot(); });
    ASSERT_TRUE(snap.strain && snap.profile && snap.front);
    EXPECT_EQ(snap.strain->window_ka, 1.5);
    EXPECT_EQ(snap.strain->neighbour_radius_m, run.strain_neighbour_radius_m());
    std::vector<double> cur;
    for (std::size_t i = 0; i < snap.id.size(); ++i) { cur.push_back(snap.x[i]); cur.push_back(snap.z[i]); }
    analysis::StrainOptions so;
    so.neighbour_radius_m = run.strain_neighbour_radius_m();
    const auto want = analysis::incremental_strain({ids.size(), ids.data(), xz.data()},
                                                   {snap.id.size(), snap.id.data(), cur.data()}, so);
    std::size_t flagged = 0, finite = 0;
    for (std::size_t i = 0; i < snap.id.size(); ++i) {
        const double w = want[i * analysis::strain_component_count + analysis::max_shear];
        if (std::isnan(w)) {
            EXPECT_TRUE(std::isnan(snap.strain->max_shear[i]));
            ++flagged;
        } else {
            EXPECT_EQ(snap.strain->max_shear[i], w);
            ++finite;
        }
        EXPECT_EQ(snap.strain->neighbours[i], static_cast<std::int32_t>(want[i * analysis::strain_component_count + analysis::neighbours]));
    }
    EXPECT_GT(finite, flagged);  // most discs are older than the window
    // The package placed at 29 ka lies inside the window: those discs are flagged with 0 neighbours.
    std::size_t young = 0;
    for (std::size_t i = 0; i < snap.id.size(); ++i)
        if (snap.deposition_time_ka[i] > 28.5) {
            ++young;
            EXPECT_EQ(snap.strain->neighbours[i], 0);
            EXPECT_TRUE(std::isnan(snap.strain->max_shear[i]));
        }
    EXPECT_GT(young, 0u);
    // Profile and deposition fields are written for every disc.
    EXPECT_EQ(snap.deposition_depth_m.size(), snap.id.size());
    EXPECT_FALSE(snap.profile->x.empty());
    EXPECT_EQ(snap.profile->x.size(), snap.profile->z.size());
    // The failure block is the failure depth of exactly these strains, profile and front.
    ASSERT_TRUE(snap.failure);
    {
        io::SnapshotData again = snap;
        again.failure.reset();
        add_failure(analysis_settings(s), again);
        ASSERT_TRUE(again.failure);
        EXPECT_EQ(again.failure->flags, snap.failure->flags);
        EXPECT_TRUE(std::isnan(snap.failure->depth_m) ? std::isnan(again.failure->depth_m)
                                                      : again.failure->depth_m == snap.failure->depth_m);
        EXPECT_EQ(again.failure->localised_discs, snap.failure->localised_discs);
        EXPECT_EQ(snap.failure->band_strain, analysis::FailureOptions{}.band_strain);
    }

    scene::SceneSpec off = small_fault_scene();
    off.time.output_ka = {30.0};
    off.time.duration_ka = 30.0;
    DeltaRun plain(off);
    EXPECT_FALSE(plain.strain_tracking());
    io::SnapshotData p;
    plain.run_until(30.0, [&](double) { p = plain.snapshot(); });
    EXPECT_FALSE(p.strain.has_value());
    EXPECT_FALSE(p.failure.has_value());
    EXPECT_TRUE(p.profile.has_value());
}

// The demo delta (Exp 1 at coarse resolution): the most strained tenth of the discs over the
// 1.5 ka before 100, 150, 200 and 250 ka lies in the zone of the delta front (within 100 m of the
// surface, seaward of 100 m landward of the brink) and of the basement fault (within 150 m of its
// plane) more often than the discs at large do at each time, and on average over the four at
// least 1.5 times as often: strain localises where the paper shows it, not in the core. A window
// depends on whether a slump falls in it, and that is chaotic: five runs that differ only in the
// rounding of the force sums gave 4.35/2.97, 3.74/1.48, 3.29/1.25, 4.40/1.31 and 2.11/1.37
// (100 ka/150 ka; the last with 1/K_s and the segments' inverse lengths precomputed, which gave
// 3.67 and 1.41 at 200 and 250 ka), so each single window is only required to beat the core, and
// the mean is taken over four windows (two gave means of 1.74-3.66).
TEST(DeltaRun, DemoStrainLocalisesAtTheFrontAndTheFault) {
    scene::SceneSpec s = scene::demo_scene();
    s.time.duration_ka = 250;
    s.time.output_ka = {100, 150, 200, 250};
    s.threads = 2;
    ASSERT_TRUE(scene::has_strain_tracking(s));
    DeltaRun run(s);
    std::vector<io::SnapshotData> snaps;
    run.run_until(250, [&](double) { snaps.push_back(run.snapshot()); });
    ASSERT_EQ(snaps.size(), 4u);
    const double th = s.fault.dip_deg * M_PI / 180.0;
    double enrichment_sum = 0.0;
    for (const auto &snap : snaps) {
        ASSERT_TRUE(snap.strain && snap.profile && snap.front);
        ASSERT_TRUE(snap.front->flags & analysis::front_flag::brink);
        std::vector<double> finite;
        for (double g : snap.strain->max_shear)
            if (std::isfinite(g)) finite.push_back(g);
        ASSERT_GT(finite.size(), 100u);
        std::vector<double> sorted = finite;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 9 / 10, sorted.end());
        const double p90 = sorted[sorted.size() * 9 / 10];
        std::size_t all = 0, in_all = 0, top = 0, in_top = 0;
        for (std::size_t i = 0; i < snap.id.size(); ++i) {
            const double g = snap.strain->max_shear[i];
            if (!std::isfinite(g)) continue;
            const double x = snap.x[i], z = snap.z[i];
            const auto &px = snap.profile->x, &pz = snap.profile->z;
            const std::size_t k = std::min<std::size_t>(
                std::lower_bound(px.begin(), px.end(), x) - px.begin(), px.size() - 1);
            const double depth = pz[k] - z;
            const double fault_distance = std::fabs((x - s.fault.trace[0]) * std::sin(th) + (z - s.fault.trace[1]) * std::cos(th));
            const bool zone = (x > snap.front->brink_x_m - 100 && depth < 100) || fault_distance < 150;
            ++all;
            in_all += zone;
            if (g >= p90) { ++top; in_top += zone; }
        }
        const double enrichment = (double(in_top) / top) / (double(in_all) / all);
        std::printf("enrichment at %g ka: %.2f\n", snap.time_ka, enrichment);
        EXPECT_GT(enrichment, 1.0) << "at " << snap.time_ka << " ka";
        enrichment_sum += enrichment;
    }
    EXPECT_GT(enrichment_sum / snaps.size(), 1.5);
}

// Hard case (issue 7): the fault slipping at 10x the paper's rate (20 m/ka at the paper's time
// compression, 0.25 m/s of model speed) under a growing deposit: finite state, every disc above
// the hanging-wall floor, none lost, overlaps under 2% of a radius.
TEST(DeltaRun, FaultAtTenTimesThePapersRate) {
    scene::SceneSpec s = small_fault_scene();
    s.fault.slip_rate = {{0.0, 20.0}};
    s.time.model_seconds_per_ka = 79.488;
    s.time.settle_model_seconds = 5.0;
    s.time.duration_ka = 40.0;
    s.time.output_ka = {40.0};
    DeltaRun run(s);
    io::SnapshotData snap;
    run.run_until(40.0, [&](double) { snap = run.snapshot(); });
    const Simulation &sim = run.simulation();
    EXPECT_EQ(sim.lost_count(), 0u);
    ASSERT_GT(snap.id.size(), 10u);
    double floor_z = 0.0, dx = 0.0;
    hanging_wall_offset(run, dx, floor_z);
    EXPECT_NEAR(floor_z, -20.0 * 40.0 * std::sin(M_PI / 3), 1e-6);  // 693 m down
    for (std::size_t i = 0; i < snap.id.size(); ++i) {
        ASSERT_TRUE(std::isfinite(snap.x[i]) && std::isfinite(snap.z[i]));
        EXPECT_GT(snap.z[i] - snap.radius[i], -80.0 + floor_z - 0.05 * snap.radius[i]) << "disc " << snap.id[i];
    }
    EXPECT_LT(sim.diagnostics().max_overlap_ratio, 0.02);
}

// The cumulative_strain effect on the demo delta. Composed increments agree with the direct strain
// between two states: for discs present at both 100 and 150 ka, F(150) F(100)^-1 (the increments
// composed over the 50 ka between) and the single least-squares fit between the two states give
// maximum shear strains with a rank correlation above 0.7 and a median ratio within 10% of 1
// (they differ where the deformation is not homogeneous over a neighbourhood, so the correlation
// depends on how much of the deposit slumped in the interval, which is chaotic: two runs that
// differ only in the rounding of the force sums gave 0.94 and 0.81, with median ratios of 1.000). And strain accumulates: the discs deposited in the first third of the run
// carry more cumulative shear (median) than those of the last third (measured 0.115 and 0.053).
// Without the effect the snapshot has no block.
TEST(DeltaRun, DemoCumulativeStrainComposesAndAccumulates) {
    scene::SceneSpec s = scene::demo_scene();
    s.time.duration_ka = 150;
    s.time.output_ka = {100, 150};
    s.threads = 1;
    s.effects.push_back("cumulative_strain");
    DeltaRun run(s);
    ASSERT_TRUE(run.cumulative_strain());
    io::SnapshotData at100;
    std::vector<std::array<double, 4>> f100;
    std::vector<std::uint64_t> ids100;
    run.run_until(100, [&](double) {
        at100 = run.snapshot();
        for (std::uint64_t id : at100.id) {
            const auto *a = run.strain_accumulator()->find(id);
            ASSERT_NE(a, nullptr);
            f100.push_back(a->f);
        }
    });
    ASSERT_TRUE(at100.cumulative_strain);
    io::SnapshotData at150;
    run.run_until(150, [&](double) { at150 = run.snapshot(); });
    ASSERT_TRUE(at150.cumulative_strain);
    const auto &c = *at150.cumulative_strain;
    ASSERT_EQ(c.max_shear.size(), at150.id.size());

    std::vector<double> ref_xz, cur_xz;
    for (std::size_t i = 0; i < at100.id.size(); ++i) ref_xz.insert(ref_xz.end(), {at100.x[i], at100.z[i]});
    for (std::size_t i = 0; i < at150.id.size(); ++i) cur_xz.insert(cur_xz.end(), {at150.x[i], at150.z[i]});
    analysis::StrainOptions so;
    so.neighbour_radius_m = run.strain_neighbour_radius_m();
    const auto direct = analysis::incremental_strain({at100.id.size(), at100.id.data(), ref_xz.data()},
                                                     {at150.id.size(), at150.id.data(), cur_xz.data()}, so);
    std::vector<double> composed_g, direct_g;
    for (std::size_t i = 0, j = 0; i < at150.id.size(); ++i) {
        while (j < at100.id.size() && at100.id[j] < at150.id[i]) ++j;
        if (j == at100.id.size() || at100.id[j] != at150.id[i]) continue;
        const double g_direct = direct[i * analysis::strain_component_count + analysis::max_shear];
        const auto *a = run.strain_accumulator()->find(at150.id[i]);
        ASSERT_NE(a, nullptr);
        if (!std::isfinite(g_direct) || a->skipped > 0) continue;
        const auto &b = f100[j];
        const double det = b[0] * b[3] - b[1] * b[2];
        const double inv[4] = {b[3] / det, -b[1] / det, -b[2] / det, b[0] / det};
        const auto &f = a->f;
        const double d[4] = {f[0] * inv[0] + f[1] * inv[2], f[0] * inv[1] + f[1] * inv[3],
                             f[2] * inv[0] + f[3] * inv[2], f[2] * inv[1] + f[3] * inv[3]};
        composed_g.push_back(analysis::decompose(d).max_shear);
        direct_g.push_back(g_direct);
    }
    ASSERT_GT(composed_g.size(), 200u);
    auto ranks = [](const std::vector<double> &v) {
        std::vector<std::size_t> idx(v.size());
        for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
        std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
        std::vector<double> r(v.size());
        for (std::size_t k = 0; k < idx.size(); ++k) r[idx[k]] = double(k);
        return r;
    };
    const auto ra = ranks(composed_g), rb = ranks(direct_g);
    double sab = 0, saa = 0, sbb = 0;
    const double mean = 0.5 * (ra.size() - 1);
    for (std::size_t k = 0; k < ra.size(); ++k) {
        sab += (ra[k] - mean) * (rb[k] - mean);
        saa += (ra[k] - mean) * (ra[k] - mean);
        sbb += (rb[k] - mean) * (rb[k] - mean);
    }
    const double spearman = sab / std::sqrt(saa * sbb);
    std::vector<double> ratio;
    for (std::size_t k = 0; k < composed_g.size(); ++k)
        if (direct_g[k] > 0) ratio.push_back(composed_g[k] / direct_g[k]);
    std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
    const double median_ratio = ratio[ratio.size() / 2];
    std::printf("composed vs direct over 100-150 ka: %zu discs, Spearman %.3f, median ratio %.3f\n",
                composed_g.size(), spearman, median_ratio);
    EXPECT_GT(spearman, 0.7);
    EXPECT_NEAR(median_ratio, 1.0, 0.1);

    std::vector<double> old_g, young_g;
    for (std::size_t i = 0; i < at150.id.size(); ++i) {
        const double g = c.max_shear[i], t = at150.deposition_time_ka[i];
        if (!std::isfinite(g)) continue;
        if (t < 50) old_g.push_back(g);
        else if (t >= 100) young_g.push_back(g);
    }
    ASSERT_GT(old_g.size(), 50u);
    ASSERT_GT(young_g.size(), 50u);
    auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    std::printf("median cumulative max shear: deposited before 50 ka %.4f, after 100 ka %.4f\n", median(old_g),
                median(young_g));
    EXPECT_GT(median(old_g), median(young_g));

    scene::SceneSpec off = scene::demo_scene();
    off.time.duration_ka = 20;
    off.time.output_ka = {20};
    DeltaRun plain(off);
    EXPECT_FALSE(plain.cumulative_strain());
    EXPECT_EQ(plain.strain_accumulator(), nullptr);
    plain.run_until(20, [&](double) { EXPECT_FALSE(plain.snapshot().cumulative_strain); });
}
