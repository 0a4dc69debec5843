// Run output (lib/io): HDF5 snapshots + XDMF index round-trip, validation, failure modes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/run_output.hpp"

namespace fs = std::filesystem;
using sedem::io::RunMetadata;
using sedem::io::RunWriter;
using sedem::io::SnapshotData;

namespace {

// A fresh directory per test, removed afterwards.
class RunOutput : public ::testing::Test {
protected:
    void SetUp() override {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("sedem_io_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string &name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

RunMetadata metadata() {
    RunMetadata m;
    m.scene_text = "# Exp 1\nname: \"footwall fault\"\ntime:\n  duration_ka: 500\nnote: caf\xc3\xa9 <&>\n";
    m.scene_path = "examples/scenes/exp1_footwall_fault.yaml";
    m.library_version = "0.1.0";
    m.start_time_utc = "2025-01-31T12:34:56Z";
    m.seed = 18446744073709551557ull;  // needs all 64 bits
    m.model_seconds_per_ka = 79.49;
    m.packet_ka = 40.0;
    m.duration_ka = 500.0;
    return m;
}

SnapshotData snapshot(std::size_t discs, double time_ka) {
    SnapshotData s;
    s.time_ka = time_ka;
    s.model_time_s = time_ka * 79.49;
    s.sea_level_m = 0.4 * time_ka;
    s.step = 1234567890123ull + discs;
    for (std::size_t i = 0; i < discs; ++i) {
        const double d = double(i);
        s.id.push_back(3 * i + 1);
        s.x.push_back(0.1 * d - 1e-300);
        s.z.push_back(-80.0 + d / 3.0);
        s.radius.push_back(6.25 + 0.01 * d);
        s.vx.push_back(i == 0 ? -0.0 : 1e-9 * d);
        s.vz.push_back(i == 1 ? std::numeric_limits<double>::quiet_NaN() : -2.5 * d);
        s.deposition_time_ka.push_back(time_ka - d);
        s.material.push_back(0);
        s.package.push_back(std::int32_t(i / 2));
        s.packet.push_back(std::int32_t(i % 3) - 1);
    }
    s.segments = {0.0, 0.0, 1000.0, 0.0, 1000.0, 0.0, 1500.0, -866.025403784};
    s.segment_body = {0, 1};
    s.body_names = {"footwall", "hanging_wall"};
    return s;
}

std::string slurp(const std::string &path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Bitwise equality for doubles (NaN equals NaN, -0.0 differs from 0.0).
void expect_same_bits(const std::vector<double> &a, const std::vector<double> &b, const char *what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(0, std::memcmp(&a[i], &b[i], sizeof(double))) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
}

void expect_same(const SnapshotData &a, const SnapshotData &b) {
    EXPECT_EQ(a.time_ka, b.time_ka);
    EXPECT_EQ(a.model_time_s, b.model_time_s);
    EXPECT_EQ(a.sea_level_m, b.sea_level_m);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.id, b.id);
    expect_same_bits(a.x, b.x, "x");
    expect_same_bits(a.z, b.z, "z");
    expect_same_bits(a.radius, b.radius, "radius");
    expect_same_bits(a.vx, b.vx, "vx");
    expect_same_bits(a.vz, b.vz, "vz");
    expect_same_bits(a.deposition_time_ka, b.deposition_time_ka, "deposition_time_ka");
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.package, b.package);
    EXPECT_EQ(a.packet, b.packet);
    expect_same_bits(a.segments, b.segments, "segments");
    EXPECT_EQ(a.segment_body, b.segment_body);
    EXPECT_EQ(a.body_names, b.body_names);
}

// Runs f, expects a sedem::Error whose message contains every one of `parts`.
template <class F> void expect_error(F f, std::initializer_list<std::string> parts) {
    try {
        f();
        ADD_FAILURE() << "no sedem::Error thrown";
    } catch (const sedem::Error &e) {
        for (const auto &p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
                                        << "message \"" << e.what() << "\" lacks \"" << p << "\"";
    }
}

}  // namespace

TEST_F(RunOutput, TwoSnapshotsReadBackExactly) {
    const auto file = path("run.h5");
    const auto s0 = snapshot(5, 100.0), s1 = snapshot(8, 250.5);
    {
        RunWriter w(file, metadata());
        w.write(s0);
        w.write(s1);
        EXPECT_EQ(w.snapshot_count(), 2u);
        w.close();
        w.close();  // idempotent
    }
    ASSERT_EQ(sedem::io::snapshot_count(file), 2u);
    expect_same(sedem::io::read_snapshot(file, 0), s0);
    expect_same(sedem::io::read_snapshot(file, 1), s1);

    const RunMetadata m = sedem::io::read_metadata(file), want = metadata();
    EXPECT_EQ(m.scene_text, want.scene_text);
    EXPECT_EQ(m.scene_path, want.scene_path);
    EXPECT_EQ(m.library_version, want.library_version);
    EXPECT_EQ(m.start_time_utc, want.start_time_utc);
    EXPECT_EQ(m.seed, want.seed);
    EXPECT_EQ(m.model_seconds_per_ka, want.model_seconds_per_ka);
    EXPECT_EQ(m.packet_ka, want.packet_ka);
    EXPECT_EQ(m.duration_ka, want.duration_ka);
}

// The optional analysis blocks: deposition fields, strain, profile and front round-trip exactly,
// NaN flags included; a snapshot without them reads back without them.
SnapshotData with_analysis(std::size_t discs, double time_ka) {
    SnapshotData s = snapshot(discs, time_ka);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    SnapshotData::Strain e;
    e.window_ka = 1.5;
    e.neighbour_radius_m = 30.0;
    for (std::size_t i = 0; i < discs; ++i) {
        const double d = double(i);
        s.deposition_depth_m.push_back(i == 0 ? nan : 10.0 + d);
        s.deposition_shoreline_distance_m.push_back(-5.0 + d);
        e.max_shear.push_back(i == 0 ? nan : 0.01 * d);
        e.dilation.push_back(i == 0 ? nan : -1e-3 * d);
        e.rotation.push_back(i == 0 ? nan : 0.002 * d);
        e.extension.push_back(i == 0 ? nan : 0.005 * d);
        e.shortening.push_back(i == 0 ? nan : -0.004 * d);
        e.neighbours.push_back(i == 0 ? 0 : std::int32_t(i + 2));
    }
    s.strain = e;
    SnapshotData::CumulativeStrain c;
    c.neighbour_radius_m = 31.0;
    for (std::size_t i = 0; i < discs; ++i) {
        c.max_shear.push_back(i == 1 ? nan : 0.1 * double(i));
        c.dilation.push_back(i == 1 ? nan : -0.01 * double(i));
        c.rotation.push_back(i == 1 ? nan : 0.3 - 0.1 * double(i));
        c.increments.push_back(std::int32_t(10 * i));
        c.skipped.push_back(std::int32_t(i / 2));
    }
    s.cumulative_strain = c;
    s.profile = SnapshotData::Profile{{0.0, 10.0, 20.0}, {1.5, nan, -80.0}};
    SnapshotData::Front f;
    f.flags = 5;
    f.shoreline_x_m = 1200.5;
    f.brink_x_m = 1250.0;
    f.brink_z_m = -3.0;
    f.toe_x_m = nan;
    f.toe_z_m = nan;
    f.foreset_dip_deg = 33.2;
    f.foreset_fit_rms_m = 2.5;
    f.front_height_m = 280.0;
    s.front = f;
    SnapshotData::Failure fa;
    fa.flags = 3;
    fa.band_strain = 0.01;
    fa.depth_m = 123.25;
    fa.depth_fraction = 0.44;
    fa.deepest_x_m = 1300.0;
    fa.deepest_z_m = -150.5;
    fa.band_x_min_m = 1210.0;
    fa.band_x_max_m = nan;
    fa.band_discs = 41;
    fa.bands = 2;
    fa.localised_discs = 5000000000LL;  // beyond 32 bits
    s.failure = fa;
    return s;
}

TEST_F(RunOutput, AnalysisBlocksRoundTrip) {
    const auto file = path("run.h5");
    const auto s0 = with_analysis(6, 100.0), s1 = snapshot(3, 200.0);
    {
        RunWriter w(file, metadata());
        w.write(s0);
        w.write(s1);
    }
    const SnapshotData r0 = sedem::io::read_snapshot(file, 0), r1 = sedem::io::read_snapshot(file, 1);
    expect_same(r0, s0);
    expect_same_bits(r0.deposition_depth_m, s0.deposition_depth_m, "deposition_depth_m");
    expect_same_bits(r0.deposition_shoreline_distance_m, s0.deposition_shoreline_distance_m, "shoreline distance");
    ASSERT_TRUE(r0.strain && r0.profile && r0.front);
    EXPECT_EQ(r0.strain->window_ka, 1.5);
    EXPECT_EQ(r0.strain->neighbour_radius_m, 30.0);
    expect_same_bits(r0.strain->max_shear, s0.strain->max_shear, "max_shear");
    expect_same_bits(r0.strain->dilation, s0.strain->dilation, "dilation");
    expect_same_bits(r0.strain->rotation, s0.strain->rotation, "rotation");
    expect_same_bits(r0.strain->extension, s0.strain->extension, "extension");
    expect_same_bits(r0.strain->shortening, s0.strain->shortening, "shortening");
    EXPECT_EQ(r0.strain->neighbours, s0.strain->neighbours);
    ASSERT_TRUE(r0.cumulative_strain);
    EXPECT_EQ(r0.cumulative_strain->neighbour_radius_m, 31.0);
    expect_same_bits(r0.cumulative_strain->max_shear, s0.cumulative_strain->max_shear, "cumulative max_shear");
    expect_same_bits(r0.cumulative_strain->dilation, s0.cumulative_strain->dilation, "cumulative dilation");
    expect_same_bits(r0.cumulative_strain->rotation, s0.cumulative_strain->rotation, "cumulative rotation");
    EXPECT_EQ(r0.cumulative_strain->increments, s0.cumulative_strain->increments);
    EXPECT_EQ(r0.cumulative_strain->skipped, s0.cumulative_strain->skipped);
    EXPECT_FALSE(r1.cumulative_strain);
    expect_same_bits(r0.profile->x, s0.profile->x, "profile x");
    expect_same_bits(r0.profile->z, s0.profile->z, "profile z");
    EXPECT_EQ(r0.front->flags, 5);
    EXPECT_EQ(r0.front->shoreline_x_m, 1200.5);
    EXPECT_EQ(r0.front->brink_z_m, -3.0);
    EXPECT_TRUE(std::isnan(r0.front->toe_x_m));
    EXPECT_EQ(r0.front->foreset_dip_deg, 33.2);
    EXPECT_EQ(r0.front->front_height_m, 280.0);
    ASSERT_TRUE(r0.failure);
    EXPECT_EQ(r0.failure->flags, 3);
    EXPECT_EQ(r0.failure->band_strain, 0.01);
    EXPECT_EQ(r0.failure->depth_m, 123.25);
    EXPECT_EQ(r0.failure->depth_fraction, 0.44);
    EXPECT_EQ(r0.failure->deepest_x_m, 1300.0);
    EXPECT_EQ(r0.failure->deepest_z_m, -150.5);
    EXPECT_EQ(r0.failure->band_x_min_m, 1210.0);
    EXPECT_TRUE(std::isnan(r0.failure->band_x_max_m));
    EXPECT_EQ(r0.failure->band_discs, 41);
    EXPECT_EQ(r0.failure->bands, 2);
    EXPECT_EQ(r0.failure->localised_discs, 5000000000LL);
    EXPECT_FALSE(r1.strain || r1.profile || r1.front || r1.failure);
    EXPECT_TRUE(r1.deposition_depth_m.empty());
    EXPECT_EQ(sedem::io::read_string_attribute(file, "/snapshots/000000/strain/rotation", "units"), "rad");
    // ParaView sees the strain fields on the discs of the snapshot that has them.
    const std::string xdmf = slurp(sedem::io::xdmf_path_for(file));
    EXPECT_NE(xdmf.find("/snapshots/000000/strain/max_shear"), std::string::npos);
    EXPECT_NE(xdmf.find("/snapshots/000000/cumulative_strain/max_shear"), std::string::npos);
    EXPECT_NE(xdmf.find("/snapshots/000000/deposition_depth_m"), std::string::npos);
    EXPECT_EQ(xdmf.find("/snapshots/000001/strain"), std::string::npos);
}

// The bonds block (intact bonds, the breaks since the last snapshot, the totals) and the
// lithified flags read back bit for bit; an empty break list stays empty.
TEST_F(RunOutput, BondsAndLithificationRoundTrip) {
    const auto file = path("run.h5");
    auto s0 = snapshot(4, 100.0), s1 = snapshot(4, 200.0);
    SnapshotData::Bonds b;
    b.pairs = {0, 1, 1, 2, 2, 3};
    b.tension = {0.0, 1.5e6, 3.25};
    b.shear_force = {-2.0, 0.0, 1e-300};
    b.break_pairs = {0, 3};
    b.break_time_s = {1234.5};
    b.break_xz = {10.0, -20.0};
    b.break_force = {5e7};
    b.break_mode = {2};
    b.broken_total = 7;
    b.dropped_total = 5000000000ULL;
    s0.bonds = b;
    s0.lithified = {1, 0, 1, 1};
    b.break_pairs.clear(); b.break_time_s.clear(); b.break_xz.clear(); b.break_force.clear(); b.break_mode.clear();
    s1.bonds = b;
    {
        RunWriter w(file, metadata());
        w.write(s0);
        w.write(s1);
    }
    const SnapshotData r0 = sedem::io::read_snapshot(file, 0), r1 = sedem::io::read_snapshot(file, 1);
    ASSERT_TRUE(r0.bonds && r1.bonds);
    EXPECT_EQ(r0.bonds->pairs, s0.bonds->pairs);
    expect_same_bits(r0.bonds->tension, s0.bonds->tension, "tension");
    expect_same_bits(r0.bonds->shear_force, s0.bonds->shear_force, "shear_force");
    EXPECT_EQ(r0.bonds->break_pairs, s0.bonds->break_pairs);
    expect_same_bits(r0.bonds->break_time_s, s0.bonds->break_time_s, "break_time_s");
    expect_same_bits(r0.bonds->break_xz, s0.bonds->break_xz, "break_xz");
    expect_same_bits(r0.bonds->break_force, s0.bonds->break_force, "break_force");
    EXPECT_EQ(r0.bonds->break_mode, s0.bonds->break_mode);
    EXPECT_EQ(r0.bonds->broken_total, 7u);
    EXPECT_EQ(r0.bonds->dropped_total, 5000000000ULL);
    EXPECT_EQ(r0.lithified, s0.lithified);
    EXPECT_TRUE(r1.bonds->break_time_s.empty());
    EXPECT_TRUE(r1.lithified.empty());
    EXPECT_EQ(sedem::io::read_string_attribute(file, "/snapshots/000000/bonds/break_time_s", "units"), "s");
    EXPECT_EQ(sedem::io::read_string_attribute(file, "/snapshots/000000/bonds/tension", "units"), "N/m");
    // A snapshot without the block has none.
    {
        RunWriter w(path("plain.h5"), metadata());
        w.write(snapshot(2, 100.0));
    }
    EXPECT_FALSE(sedem::io::read_snapshot(path("plain.h5"), 0).bonds);
    // Inconsistent blocks are refused before anything is written.
    RunWriter w(path("bad.h5"), metadata());
    auto bad = s0;
    bad.bonds->shear_force.pop_back();
    expect_error([&] { w.write(bad); }, {path("bad.h5"), "bonds: pairs, tension and shear_force"});
    bad = s0;
    bad.bonds->break_mode.push_back(1);
    expect_error([&] { w.write(bad); }, {path("bad.h5"), "break arrays"});
    bad = s0;
    bad.lithified.pop_back();
    expect_error([&] { w.write(bad); }, {path("bad.h5"), "lithified has 3 values but id has 4"});
}

TEST_F(RunOutput, InconsistentAnalysisBlocksAreRejected) {
    const auto file = path("run.h5");
    RunWriter w(file, metadata());
    auto s = with_analysis(4, 100.0);
    s.strain->rotation.pop_back();
    expect_error([&] { w.write(s); }, {file, "strain/rotation has 3 values but id has 4"});
    s = with_analysis(4, 100.0);
    s.deposition_shoreline_distance_m.clear();
    expect_error([&] { w.write(s); }, {file, "deposition_shoreline_distance_m has 0 values"});
    s = with_analysis(4, 100.0);
    s.profile->z.pop_back();
    expect_error([&] { w.write(s); }, {file, "profile has 3 x values but 2 z values"});
    s = with_analysis(4, 100.0);
    s.strain->window_ka = 0.0;
    expect_error([&] { w.write(s); }, {file, "window_ka must be finite and > 0"});
    s = with_analysis(4, 100.0);
    s.cumulative_strain->skipped.push_back(0);
    expect_error([&] { w.write(s); }, {file, "cumulative_strain/skipped has 5 values but id has 4"});
    EXPECT_EQ(w.snapshot_count(), 0u);
}

TEST_F(RunOutput, EveryDatasetHasItsUnits) {
    const auto file = path("run.h5");
    {
        RunWriter w(file, metadata());
        w.write(snapshot(3, 100.0));
    }
    const std::pair<const char *, const char *> want[] = {
        {"id", "1"},       {"x", "m"},       {"z", "m"},
        {"radius", "m"},   {"vx", "m/s"},    {"vz", "m/s"},
        {"deposition_time_ka", "ka"},       {"material", "1"},
        {"package", "1"},  {"packet", "1"},  {"xz", "m"},
        {"boundary/segments", "m"},         {"boundary/segment_body", "1"},
        {"boundary/body_names", "1"}};
    for (const auto &[name, units] : want)
        EXPECT_EQ(sedem::io::read_string_attribute(file, std::string("/snapshots/000000/") + name, "units"), units)
            << name;
    EXPECT_EQ(sedem::io::read_string_attribute(file, "/run/scene_text", "units"), "1");
    EXPECT_EQ(sedem::io::read_string_attribute(file, "/", "format"), "sedem-run");
    expect_error([&] { sedem::io::read_string_attribute(file, "/snapshots/000000/x", "colour"); },
                 {file, "colour"});
}

TEST_F(RunOutput, XdmfIndexesEverySnapshot) {
    const auto file = path("delta.h5");
    RunWriter w(file, metadata());
    EXPECT_EQ(w.xdmf_path(), path("delta.xdmf"));
    ASSERT_TRUE(fs::exists(w.xdmf_path()));  // written (empty) at creation
    w.write(snapshot(5, 100.0));
    const std::string after_one = slurp(w.xdmf_path());
    EXPECT_NE(after_one.find("<Time Value=\"100\"/>"), std::string::npos);
    w.write(snapshot(7, 250.5));  // rewritten after each snapshot, before close()
    const std::string x = slurp(w.xdmf_path());
    EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(x.find("<Grid Name=\"snapshot_000001\" GridType=\"Collection\" CollectionType=\"Spatial\">"),
              std::string::npos);
    EXPECT_NE(x.find("<Time Value=\"100\"/>"), std::string::npos);
    EXPECT_NE(x.find("<Time Value=\"250.5\"/>"), std::string::npos);
    EXPECT_NE(x.find("TopologyType=\"Polyvertex\" NumberOfElements=\"5\""), std::string::npos);
    EXPECT_NE(x.find("TopologyType=\"Polyvertex\" NumberOfElements=\"7\""), std::string::npos);
    EXPECT_NE(x.find("TopologyType=\"Polyline\" NumberOfElements=\"2\""), std::string::npos);
    EXPECT_NE(x.find("Dimensions=\"7 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">delta.h5:/snapshots/000001/xz<"),
              std::string::npos);
    EXPECT_NE(x.find("delta.h5:/snapshots/000001/radius"), std::string::npos);
    EXPECT_NE(x.find("delta.h5:/snapshots/000001/packet"), std::string::npos);
    EXPECT_EQ(x.find(dir_.string()), std::string::npos) << "the XDMF must name the .h5 relative to itself";
    EXPECT_FALSE(fs::exists(w.xdmf_path() + ".tmp"));
}

TEST_F(RunOutput, XdmfPathReplacesTheExtension) {
    EXPECT_EQ(sedem::io::xdmf_path_for("out/run.h5"), "out/run.xdmf");
    EXPECT_EQ(sedem::io::xdmf_path_for("run.hdf5"), "run.xdmf");
    EXPECT_EQ(sedem::io::xdmf_path_for("out.d/run"), "out.d/run.xdmf");
    EXPECT_EQ(sedem::io::xdmf_path_for("out/.hidden"), "out/.hidden.xdmf");
    expect_error([&] { RunWriter w(path("run.xdmf"), metadata()); }, {"run.xdmf", "must not"});
}

TEST_F(RunOutput, InconsistentSnapshotsAreRejectedWithoutWriting) {
    const auto file = path("run.h5");
    RunWriter w(file, metadata());
    w.write(snapshot(4, 100.0));

    auto s = snapshot(4, 200.0);
    s.x.pop_back();
    expect_error([&] { w.write(s); }, {file, "x has 3 values but id has 4"});
    s = snapshot(4, 200.0);
    s.packet.push_back(1);
    expect_error([&] { w.write(s); }, {file, "packet has 5 values"});
    s = snapshot(4, 200.0);
    s.segments.pop_back();
    expect_error([&] { w.write(s); }, {file, "not a multiple of 4"});
    s = snapshot(4, 200.0);
    s.segment_body.push_back(0);
    expect_error([&] { w.write(s); }, {file, "segment_body has 3 values"});
    s = snapshot(4, 200.0);
    s.segment_body[1] = 2;
    expect_error([&] { w.write(s); }, {file, "segment_body[1] = 2"});
    s = snapshot(4, 50.0);
    expect_error([&] { w.write(s); }, {file, "earlier than the previous"});
    s = snapshot(4, std::nan(""));
    expect_error([&] { w.write(s); }, {file, "finite"});

    // Nothing half-written: the next good snapshot is number 1.
    w.write(snapshot(2, 200.0));
    w.close();
    ASSERT_EQ(sedem::io::snapshot_count(file), 2u);
    EXPECT_EQ(sedem::io::read_snapshot(file, 1).time_ka, 200.0);
    expect_error([&] { w.write(snapshot(2, 300.0)); }, {file, "after close"});
}

TEST_F(RunOutput, UnwritablePathNamesTheFile) {
    const auto file = path("no/such/dir/run.h5");
    expect_error([&] { RunWriter w(file, metadata()); }, {file, "cannot create file"});
    try {
        RunWriter w(file, metadata());
    } catch (const sedem::Error &e) {
        EXPECT_EQ(e.status, SEDEM_ERR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
}

TEST_F(RunOutput, ReadErrorsNameTheFile) {
    const auto file = path("run.h5");
    { RunWriter w(file, metadata()); w.write(snapshot(3, 100.0)); w.write(snapshot(3, 200.0)); }
    expect_error([&] { sedem::io::read_snapshot(file, 2); }, {file, "no snapshot 2", "has 2 snapshots"});
    const auto missing = path("missing.h5");
    expect_error([&] { sedem::io::snapshot_count(missing); }, {missing, "cannot open"});
    expect_error([&] { sedem::io::read_metadata(missing); }, {missing, "cannot open"});
    const auto text = path("not_hdf5.h5");
    std::ofstream(text) << "hello\n";
    expect_error([&] { sedem::io::read_snapshot(text, 0); }, {text, "cannot open"});
}

TEST_F(RunOutput, EmptySnapshotRoundTrips) {
    const auto file = path("run.h5");
    SnapshotData empty;
    empty.time_ka = 0.0;
    { RunWriter w(file, metadata()); w.write(empty); }
    const auto back = sedem::io::read_snapshot(file, 0);
    EXPECT_EQ(back.disc_count(), 0u);
    EXPECT_EQ(back.segment_count(), 0u);
    EXPECT_TRUE(back.body_names.empty());
}

TEST_F(RunOutput, ReadableWhileOpenAndAfterDestructionWithoutClose) {
    const auto file = path("run.h5");
    {
        RunWriter w(file, metadata());
        w.write(snapshot(3, 100.0));
        EXPECT_EQ(sedem::io::snapshot_count(file), 1u);  // same process, writer still open
        w.write(snapshot(4, 200.0));
        EXPECT_EQ(sedem::io::read_snapshot(file, 1).disc_count(), 4u);
    }  // no close(): the destructor closes
    ASSERT_EQ(sedem::io::snapshot_count(file), 2u);
    expect_same(sedem::io::read_snapshot(file, 1), snapshot(4, 200.0));
}

TEST_F(RunOutput, ProcessThatDiesKeepsItsSnapshots) {
    const auto file = path("run.h5");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        // Child: write two snapshots and die without closing anything or running destructors.
        try {
            auto *w = new RunWriter(file, metadata());
            w->write(snapshot(3, 100.0));
            w->write(snapshot(6, 200.0));
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0);
    ASSERT_EQ(sedem::io::snapshot_count(file), 2u);
    expect_same(sedem::io::read_snapshot(file, 1), snapshot(6, 200.0));
    EXPECT_EQ(sedem::io::read_metadata(file).seed, metadata().seed);
    EXPECT_NE(slurp(path("run.xdmf")).find("<Time Value=\"200\"/>"), std::string::npos);
}

// A run written without analysis blocks gains them later; a second call replaces them.
TEST_F(RunOutput, ProfileAndFrontAddedToAnExistingFile) {
    const auto file = path("run.h5");
    {
        RunWriter w(file, metadata());
        w.write(snapshot(4, 100.0));
        w.write(snapshot(5, 200.0));
    }
    auto s = with_analysis(5, 200.0);
    sedem::io::replace_profile_and_front(file, 1, s);
    s.front->brink_x_m = 999.0;
    s.failure->depth_m = 77.0;
    s.profile->x = {1.0, 2.0};
    s.profile->z = {3.0, 4.0};
    sedem::io::replace_profile_and_front(file, 1, s);
    const SnapshotData r1 = sedem::io::read_snapshot(file, 1), r0 = sedem::io::read_snapshot(file, 0);
    ASSERT_TRUE(r1.front && r1.profile);
    EXPECT_EQ(r1.front->brink_x_m, 999.0);
    ASSERT_TRUE(r1.failure);
    EXPECT_EQ(r1.failure->depth_m, 77.0);
    EXPECT_EQ(r1.profile->x, (std::vector<double>{1.0, 2.0}));
    expect_same(r1, snapshot(5, 200.0));  // the rest untouched
    EXPECT_FALSE(r1.strain.has_value());
    EXPECT_FALSE(r0.front.has_value());
    expect_error([&] { sedem::io::replace_profile_and_front(file, 2, s); }, {file, "no snapshot 2"});
    s.profile->z.pop_back();
    expect_error([&] { sedem::io::replace_profile_and_front(file, 0, s); }, {file, "profile has 2 x values but 1 z values"});
}
