// HDF5 (C API) + XDMF run output. Layout: docs/output-format.md.
#include "io/run_output.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"
#include "io/vtk_series.hpp"

static_assert(std::is_same_v<hid_t, std::int64_t>, "RunWriter stores hid_t as int64_t");

namespace sedem::io {
namespace {
using namespace h5;

constexpr const char *kFormatName = "sedem-run";

// The float64 attributes of a snapshot's `front` group, written and read by one list.
struct FrontAttribute {
    const char *name;
    double SnapshotData::Front::*member;
};
constexpr FrontAttribute kFrontAttributes[] = {
    {"shoreline_x_m", &SnapshotData::Front::shoreline_x_m},
    {"brink_x_m", &SnapshotData::Front::brink_x_m},
    {"brink_z_m", &SnapshotData::Front::brink_z_m},
    {"toe_x_m", &SnapshotData::Front::toe_x_m},
    {"toe_z_m", &SnapshotData::Front::toe_z_m},
    {"foreset_dip_deg", &SnapshotData::Front::foreset_dip_deg},
    {"foreset_fit_rms_m", &SnapshotData::Front::foreset_fit_rms_m},
    {"front_height_m", &SnapshotData::Front::front_height_m},
};

struct FailureAttribute {
    const char *name;
    double SnapshotData::Failure::*member;
};
constexpr FailureAttribute kFailureAttributes[] = {
    {"band_strain", &SnapshotData::Failure::band_strain},
    {"depth_m", &SnapshotData::Failure::depth_m},
    {"depth_fraction", &SnapshotData::Failure::depth_fraction},
    {"deepest_x_m", &SnapshotData::Failure::deepest_x_m},
    {"deepest_z_m", &SnapshotData::Failure::deepest_z_m},
    {"band_x_min_m", &SnapshotData::Failure::band_x_min_m},
    {"band_x_max_m", &SnapshotData::Failure::band_x_max_m},
};
struct FailureCount {
    const char *name;
    std::int64_t SnapshotData::Failure::*member;
};
constexpr FailureCount kFailureCounts[] = {
    {"band_discs", &SnapshotData::Failure::band_discs},
    {"bands", &SnapshotData::Failure::bands},
    {"localised_discs", &SnapshotData::Failure::localised_discs},
};


void write_profile_and_front(const Ctx &c, hid_t gid, const SnapshotData &s) {
    if (s.profile) {
        Handle pg = create_group(c, gid, "profile");
        write_array(c, pg.get(), "x", s.profile->x, "m");
        write_array(c, pg.get(), "z", s.profile->z, "m");
    }
    if (s.front) {
        const auto &fr = *s.front;
        Handle fg = create_group(c, gid, "front");
        write_i32_attr(c, fg.get(), "flags", fr.flags);
        for (const auto &a : kFrontAttributes) write_double_attr(c, fg.get(), a.name, fr.*a.member);
    }
    if (s.failure) {
        const auto &fa = *s.failure;
        Handle fg = create_group(c, gid, "failure");
        write_i32_attr(c, fg.get(), "flags", fa.flags);
        for (const auto &a : kFailureAttributes) write_double_attr(c, fg.get(), a.name, fa.*a.member);
        for (const auto &a : kFailureCounts) write_i64_attr(c, fg.get(), a.name, fa.*a.member);
    }
}


Handle open_for_reading(const std::string &path) {
    Ctx c{path, SEDEM_ERR_INVALID_ARGUMENT};
    Handle fapl = file_access(c);
    Handle f = c.own(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose,
                     "cannot open for reading");
    if (!H5Aexists(f.get(), "format") ||
        read_string_attr(c, f.get(), "format") != kFormatName)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", path,
             "': not a sedem run file (root attribute format != \"", kFormatName, "\")");
    return f;
}

std::string snapshot_name(std::size_t index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%06zu", index);
    return buf;
}

std::size_t count_snapshots(const Ctx &c, hid_t file) {
    if (!exists(file, "snapshots")) return 0;
    Handle g = c.own(H5Gopen2(file, "snapshots", H5P_DEFAULT), H5Gclose, "cannot open /snapshots");
    // Snapshots are numbered 000000, 000001, ... without gaps; count the leading run.
    std::size_t n = 0;
    while (exists(g.get(), snapshot_name(n).c_str())) ++n;
    return n;
}

std::string xml_escape(const std::string &s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += ch;
        }
    }
    return out;
}

std::string base_name(const std::string &path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Checks everything write() relies on before any byte is written.
void validate(const std::string &file, const SnapshotData &s, double last_time_ka, bool have_last) {
    auto bad = [&](const auto &...parts) {
        fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", file, "': snapshot rejected: ", parts...);
    };
    const std::size_t n = s.id.size();
    auto check_len = [&](const char *name, std::size_t len) {
        if (len != n)
            bad(name, " has ", len, " values but id has ", n, " (every per-disc array needs one value per disc)");
    };
    check_len("x", s.x.size());
    check_len("z", s.z.size());
    check_len("radius", s.radius.size());
    check_len("vx", s.vx.size());
    check_len("vz", s.vz.size());
    check_len("deposition_time_ka", s.deposition_time_ka.size());
    check_len("material", s.material.size());
    check_len("package", s.package.size());
    check_len("packet", s.packet.size());
    if (!s.deposition_depth_m.empty() || !s.deposition_shoreline_distance_m.empty()) {
        check_len("deposition_depth_m", s.deposition_depth_m.size());
        check_len("deposition_shoreline_distance_m", s.deposition_shoreline_distance_m.size());
    }
    if (s.strain) {
        const auto &e = *s.strain;
        check_len("strain/max_shear", e.max_shear.size());
        check_len("strain/dilation", e.dilation.size());
        check_len("strain/rotation", e.rotation.size());
        check_len("strain/extension", e.extension.size());
        check_len("strain/shortening", e.shortening.size());
        check_len("strain/neighbours", e.neighbours.size());
        if (!(e.window_ka > 0) || !std::isfinite(e.window_ka))
            bad("strain window_ka must be finite and > 0 (got ", e.window_ka, ")");
    }
    if (s.cumulative_strain) {
        const auto &e = *s.cumulative_strain;
        check_len("cumulative_strain/max_shear", e.max_shear.size());
        check_len("cumulative_strain/dilation", e.dilation.size());
        check_len("cumulative_strain/rotation", e.rotation.size());
        check_len("cumulative_strain/increments", e.increments.size());
        check_len("cumulative_strain/skipped", e.skipped.size());
    }
    if (!s.lithified.empty()) check_len("lithified", s.lithified.size());
    if (s.bonds) {
        const auto &b = *s.bonds;
        const std::size_t nb = b.tension.size(), nk = b.break_time_s.size();
        if (b.pairs.size() != 2 * nb || b.shear_force.size() != nb)
            bad("bonds: pairs, tension and shear_force describe different numbers of bonds");
        if (b.break_pairs.size() != 2 * nk || b.break_xz.size() != 2 * nk || b.break_force.size() != nk ||
            b.break_mode.size() != nk)
            bad("bonds: the break arrays describe different numbers of breaks");
    }
    if (s.profile && s.profile->x.size() != s.profile->z.size())
        bad("profile has ", s.profile->x.size(), " x values but ", s.profile->z.size(), " z values");
    if (s.segments.size() % 4 != 0)
        bad("segments has ", s.segments.size(), " values, not a multiple of 4 (x0 z0 x1 z1 per segment)");
    const std::size_t m = s.segments.size() / 4;
    if (s.segment_body.size() != m)
        bad("segment_body has ", s.segment_body.size(), " values but segments describes ", m, " segments");
    if (!s.segment_radius.empty() && s.segment_radius.size() != m)
        bad("segment_radius has ", s.segment_radius.size(), " values but segments describes ", m, " segments");
    for (std::size_t i = 0; i < s.segment_radius.size(); ++i)
        if (!std::isfinite(s.segment_radius[i]) || s.segment_radius[i] < 0)
            bad("segment_radius[", i, "] = ", s.segment_radius[i], " (m) must be finite and >= 0");
    if (!s.body_names.empty())
        for (std::size_t i = 0; i < m; ++i)
            if (s.segment_body[i] < 0 || std::size_t(s.segment_body[i]) >= s.body_names.size())
                bad("segment_body[", i, "] = ", s.segment_body[i], " is not an index into body_names (",
                    s.body_names.size(), " names)");
    if (!std::isfinite(s.time_ka) || !std::isfinite(s.model_time_s) || !std::isfinite(s.sea_level_m))
        bad("time_ka, model_time_s and sea_level_m must be finite (got ", s.time_ka, ", ",
            s.model_time_s, ", ", s.sea_level_m, ")");
    if (have_last && s.time_ka < last_time_ka)
        bad("time_ka = ", s.time_ka, " is earlier than the previous snapshot's ", last_time_ka,
            " (snapshots must be in time order)");
}

}  // namespace

// =============================================================================================

std::string xdmf_path_for(const std::string &h5_path) {
    const auto slash = h5_path.find_last_of('/');
    const auto dot = h5_path.find_last_of('.');
    const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    return (has_ext ? h5_path.substr(0, dot) : h5_path) + ".xdmf";
}

RunWriter::RunWriter(const std::string &h5_path, const RunMetadata &meta, bool vtk_series)
    : h5_path_(h5_path), xdmf_path_(xdmf_path_for(h5_path)), vtk_(vtk_series) {
    if (h5_path.empty()) fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file: empty path");
    if (xdmf_path_ == h5_path_)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", h5_path,
             "': the run file must not itself end in .xdmf (the XDMF index is written beside it)");
    QuietHdf5 quiet;
    Ctx c{h5_path_, SEDEM_ERR_INVALID_ARGUMENT};
    Handle fapl = file_access(c);
    Handle file = c.own(H5Fcreate(h5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                        H5Fclose, "cannot create file");
    c.status = SEDEM_ERR_INTERNAL;
    const hid_t f = file.get();
    write_string_attr(c, f, "format", kFormatName);
    write_i32_attr(c, f, "format_version", kFormatVersion);
    if (vtk_) write_i32_attr(c, f, "vtk_series", 1);
    {
        Handle run = create_group(c, f, "run");
        write_string_attr(c, run.get(), "library_version", meta.library_version);
        write_string_attr(c, run.get(), "start_time_utc", meta.start_time_utc);
        write_string_attr(c, run.get(), "scene_path", meta.scene_path);
        write_u64_attr(c, run.get(), "seed", meta.seed);
        write_double_attr(c, run.get(), "model_seconds_per_ka", meta.model_seconds_per_ka);
        write_double_attr(c, run.get(), "packet_ka", meta.packet_ka);
        write_double_attr(c, run.get(), "duration_ka", meta.duration_ka);
        write_strings(c, run.get(), "scene_text", {meta.scene_text}, true);
        write_string_attr(c, run.get(), "status", "running");
    }
    create_group(c, f, "snapshots");
    {
        // Point numbering 0, 1, 2, ... shared by every XDMF topology (a hyperslab of it), grown
        // as snapshots need more points.
        Handle xg = create_group(c, f, "xdmf");
        hsize_t dims = 0, maxdims = H5S_UNLIMITED, chunk = 4096;
        Handle space = c.own(H5Screate_simple(1, &dims, &maxdims), H5Sclose, "cannot create a dataspace");
        Handle dcpl = c.own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot create dataset properties");
        c.check(H5Pset_chunk(dcpl.get(), 1, &chunk), "cannot set chunking");
        Handle ds = c.own(H5Dcreate2(xg.get(), "point_index", H5T_STD_I32LE, space.get(), H5P_DEFAULT,
                                     dcpl.get(), H5P_DEFAULT),
                          H5Dclose, "cannot create dataset '/xdmf/point_index'");
        write_string_attr(c, ds.get(), "units", "1");
    }
    c.check(H5Fflush(f, H5F_SCOPE_LOCAL), "cannot flush");
    write_xdmf();
    file_ = file.release();
}

RunWriter::~RunWriter() {
    try {
        close();
    } catch (...) {
    }
}

void RunWriter::close() {
    if (file_ < 0) return;
    QuietHdf5 quiet;
    const hid_t f = file_;
    file_ = -1;
    if (H5Fclose(f) < 0) fail_h5(SEDEM_ERR_INTERNAL, "HDF5 run file", h5_path_, "cannot close");
}

RunWriter::RunWriter(const std::string &h5_path, double resume_at_ka)
    : h5_path_(h5_path), xdmf_path_(xdmf_path_for(h5_path)) {
    QuietHdf5 quiet;
    Handle checked = open_for_reading(h5_path);  // the format and version checks
    checked.reset();
    Ctx c{h5_path_, SEDEM_ERR_INVALID_ARGUMENT};
    Handle fapl = file_access(c);
    Handle file = c.own(H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, "cannot open for writing");
    vtk_ = H5Aexists(file.get(), "vtk_series") > 0 && read_scalar_attr<std::int32_t>(c, file.get(), "vtk_series") != 0;
    const std::size_t count = count_snapshots(c, file.get());
    Handle snaps = c.own(H5Gopen2(file.get(), "snapshots", H5P_DEFAULT), H5Gclose, "cannot open /snapshots");
    std::size_t keep = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const std::string name = snapshot_name(k), where = "/snapshots/" + name;
        Handle g = c.own(H5Gopen2(snaps.get(), name.c_str(), H5P_DEFAULT), H5Gclose, "cannot open " + where);
        const double t = read_scalar_attr<double>(c, g.get(), "time_ka");
        const bool interrupted = H5Aexists(g.get(), "interrupted") > 0 && read_scalar_attr<std::int32_t>(c, g.get(), "interrupted") != 0;
        if (interrupted || t > resume_at_ka + 1e-9) continue;
        if (keep != k)
            fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", h5_path, "': snapshot ", where, " at ", t,
                 " ka comes after one the resumed run replaces");
        ++keep;
        Handle b = c.own(H5Gopen2(g.get(), "boundary", H5P_DEFAULT), H5Gclose, "missing group " + where + "/boundary");
        snapshots_.push_back({name, t, read_array<std::uint64_t>(c, g.get(), where, "id").size(),
                              read_array<std::int32_t>(c, b.get(), where + "/boundary", "segment_body").size(),
                              exists(g.get(), "deposition_depth_m"), exists(g.get(), "strain"),
                              exists(g.get(), "cumulative_strain")});
    }
    c.status = SEDEM_ERR_INTERNAL;
    for (std::size_t k = keep; k < count; ++k)
        c.check(H5Ldelete(snaps.get(), snapshot_name(k).c_str(), H5P_DEFAULT), "cannot remove snapshot " + snapshot_name(k));
    dropped_ = count - keep;
    snaps.reset();
    c.check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "cannot flush");
    write_xdmf();
    if (vtk_) write_vtk_collection();
    file_ = file.release();
    set_status("running");
}

void RunWriter::set_status(const std::string &status) {
    if (file_ < 0) fail(SEDEM_ERR_WRONG_ORDER, "HDF5 run file '", h5_path_, "': set_status() after close()");
    QuietHdf5 quiet;
    Ctx c{h5_path_, SEDEM_ERR_INTERNAL};
    Handle run = c.own(H5Gopen2(file_, "run", H5P_DEFAULT), H5Gclose, "cannot open /run");
    if (H5Aexists(run.get(), "status") > 0) c.check(H5Adelete(run.get(), "status"), "cannot replace /run status");
    write_string_attr(c, run.get(), "status", status);
    c.check(H5Fflush(file_, H5F_SCOPE_LOCAL), "cannot flush the run status");
}

void RunWriter::write(const SnapshotData &s, bool interrupted) {
    if (file_ < 0)
        fail(SEDEM_ERR_WRONG_ORDER, "HDF5 run file '", h5_path_, "': write() after close()");
    validate(h5_path_, s, snapshots_.empty() ? 0.0 : snapshots_.back().time_ka, !snapshots_.empty());
    QuietHdf5 quiet;
    Ctx c{h5_path_, SEDEM_ERR_INTERNAL};
    const std::string name = snapshot_name(snapshots_.size());
    const std::string where = "/snapshots/" + name;
    const std::size_t n = s.id.size(), m = s.segment_body.size();
    Handle snaps = c.own(H5Gopen2(file_, "snapshots", H5P_DEFAULT), H5Gclose, "cannot open /snapshots");
    bool linked = false;
    try {
        // Written as an anonymous group and linked into /snapshots only when complete, so no
        // reader ever sees half a snapshot, even of a run killed while writing one.
        Handle g = c.own(H5Gcreate_anon(snaps.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "cannot create a snapshot group");
        const hid_t gid = g.get();
        write_double_attr(c, gid, "time_ka", s.time_ka);
        write_double_attr(c, gid, "model_time_s", s.model_time_s);
        write_double_attr(c, gid, "sea_level_m", s.sea_level_m);
        write_u64_attr(c, gid, "step", s.step);
        write_u64_attr(c, gid, "discs_lost", s.discs_lost);
        if (interrupted) write_i32_attr(c, gid, "interrupted", 1);
        write_array(c, gid, "id", s.id, "1");
        write_array(c, gid, "x", s.x, "m");
        write_array(c, gid, "z", s.z, "m");
        write_array(c, gid, "radius", s.radius, "m");
        write_array(c, gid, "vx", s.vx, "m/s");
        write_array(c, gid, "vz", s.vz, "m/s");
        write_array(c, gid, "deposition_time_ka", s.deposition_time_ka, "ka");
        write_array(c, gid, "material", s.material, "1");
        write_array(c, gid, "package", s.package, "1");
        write_array(c, gid, "packet", s.packet, "1");
        if (!s.deposition_depth_m.empty() || !s.deposition_shoreline_distance_m.empty()) {
            write_array(c, gid, "deposition_depth_m", s.deposition_depth_m, "m");
            write_array(c, gid, "deposition_shoreline_distance_m", s.deposition_shoreline_distance_m, "m");
        }
        if (s.strain) {
            const auto &e = *s.strain;
            Handle sg = create_group(c, gid, "strain");
            write_double_attr(c, sg.get(), "window_ka", e.window_ka);
            write_double_attr(c, sg.get(), "neighbour_radius_m", e.neighbour_radius_m);
            write_array(c, sg.get(), "max_shear", e.max_shear, "1");
            write_array(c, sg.get(), "dilation", e.dilation, "1");
            write_array(c, sg.get(), "rotation", e.rotation, "rad");
            write_array(c, sg.get(), "extension", e.extension, "1");
            write_array(c, sg.get(), "shortening", e.shortening, "1");
            write_array(c, sg.get(), "neighbours", e.neighbours, "1");
        }
        if (s.cumulative_strain) {
            const auto &e = *s.cumulative_strain;
            Handle sg = create_group(c, gid, "cumulative_strain");
            write_double_attr(c, sg.get(), "neighbour_radius_m", e.neighbour_radius_m);
            write_array(c, sg.get(), "max_shear", e.max_shear, "1");
            write_array(c, sg.get(), "dilation", e.dilation, "1");
            write_array(c, sg.get(), "rotation", e.rotation, "rad");
            write_array(c, sg.get(), "increments", e.increments, "1");
            write_array(c, sg.get(), "skipped", e.skipped, "1");
        }
        write_profile_and_front(c, gid, s);
        if (!s.lithified.empty()) write_array(c, gid, "lithified", s.lithified, "1");
        if (s.bonds) {
            const auto &e = *s.bonds;
            Handle bg = create_group(c, gid, "bonds");
            write_array(c, bg.get(), "pairs", e.pairs, "1", 2);
            write_array(c, bg.get(), "tension", e.tension, "N/m");
            write_array(c, bg.get(), "shear_force", e.shear_force, "N/m");
            write_array(c, bg.get(), "break_pairs", e.break_pairs, "1", 2);
            write_array(c, bg.get(), "break_time_s", e.break_time_s, "s");
            write_array(c, bg.get(), "break_xz", e.break_xz, "m", 2);
            write_array(c, bg.get(), "break_force", e.break_force, "N/m");
            write_array(c, bg.get(), "break_mode", e.break_mode, "1");
            const std::vector<std::uint64_t> totals{e.broken_total, e.dropped_total};
            write_array(c, bg.get(), "totals", totals, "1");
        }
        {
            // Interleaved copy of (x, z) for XDMF viewers: ParaView's Xdmf3 readers do not read
            // one array per coordinate.
            std::vector<double> xz(2 * n);
            for (std::size_t i = 0; i < n; ++i) {
                xz[2 * i] = s.x[i];
                xz[2 * i + 1] = s.z[i];
            }
            write_array(c, gid, "xz", xz, "m", 2);
        }
        Handle b = create_group(c, gid, "boundary");
        write_array(c, b.get(), "segments", s.segments, "m", 4);
        write_array(c, b.get(), "segment_body", s.segment_body, "1");
        if (!s.segment_radius.empty()) write_array(c, b.get(), "segment_radius", s.segment_radius, "m");
        write_strings(c, b.get(), "body_names", s.body_names, false);

        // Grow the shared point numbering if this snapshot has more points than any before.
        Handle ds = c.own(H5Dopen2(file_, "/xdmf/point_index", H5P_DEFAULT), H5Dclose,
                          "cannot open /xdmf/point_index");
        Handle space = c.own(H5Dget_space(ds.get()), H5Sclose, "cannot get a dataspace");
        hsize_t have = 0;
        H5Sget_simple_extent_dims(space.get(), &have, nullptr);
        const hsize_t need = std::max<hsize_t>(n, 2 * m);
        if (need > have) {
            c.check(H5Dset_extent(ds.get(), &need), "cannot extend /xdmf/point_index");
            Handle fspace = c.own(H5Dget_space(ds.get()), H5Sclose, "cannot get a dataspace");
            const hsize_t start = have, count = need - have;
            c.check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
                    "cannot select in /xdmf/point_index");
            Handle mspace = c.own(H5Screate_simple(1, &count, nullptr), H5Sclose, "cannot create a dataspace");
            std::vector<std::int32_t> idx(count);
            for (hsize_t i = 0; i < count; ++i) idx[i] = std::int32_t(have + i);
            c.check(H5Dwrite(ds.get(), H5T_NATIVE_INT32, mspace.get(), fspace.get(), H5P_DEFAULT, idx.data()),
                    "cannot write /xdmf/point_index");
        }
        c.check(H5Olink(gid, snaps.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), "cannot link " + where);
        linked = true;
        c.check(H5Fflush(file_, H5F_SCOPE_LOCAL), "cannot flush after writing " + where);
    } catch (...) {
        // Leave no group behind, so the numbering stays without gaps.
        if (linked) H5Ldelete(snaps.get(), name.c_str(), H5P_DEFAULT);
        H5Eclear2(H5E_DEFAULT);
        throw;
    }
    snapshots_.push_back({name, s.time_ka, n, m,
                          !s.deposition_depth_m.empty() || !s.deposition_shoreline_distance_m.empty(),
                          s.strain.has_value(), s.cumulative_strain.has_value()});
    write_xdmf();
    if (vtk_) {
        std::filesystem::create_directories(vtk_dir_for(h5_path_));
        write_vtu(vtk_dir_for(h5_path_) + "/" + snapshots_.back().name + ".vtu", s);
        write_vtk_collection();
    }
}

void RunWriter::write_vtk_collection() const {
    const std::string dir = base_name(vtk_dir_for(h5_path_));
    std::vector<std::pair<double, std::string>> entries;
    for (const auto &e : snapshots_) entries.emplace_back(e.time_ka, dir + "/" + e.name + ".vtu");
    write_pvd(pvd_path_for(h5_path_), entries);
}

void RunWriter::write_xdmf() const {
    const std::string h5 = xml_escape(base_name(h5_path_));
    std::ostringstream x;
    x.precision(17);
    hsize_t index_len = 0;
    for (const auto &e : snapshots_) index_len = std::max<hsize_t>(index_len, std::max(e.discs, 2 * e.segments));
    auto item = [&](std::ostream &o, const std::string &dims, const char *type, int precision,
                    const std::string &path) {
        o << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\""
          << precision << "\" Format=\"HDF\">" << h5 << ":" << path << "</DataItem>";
    };
    auto index_slab = [&](std::ostream &o, const std::string &dims, std::size_t count) {
        o << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << dims << "\" Type=\"HyperSlab\">"
          << "<DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 " << count << "</DataItem>";
        item(o, std::to_string(index_len), "Int", 4, "/xdmf/point_index");
        o << "</DataItem>";
    };
    x << "<?xml version=\"1.0\" ?>\n"
      << "<!-- sedem run index for " << h5 << " (ParaView: open this file). Layout: "
      << "docs/output-format.md. Times are in ka. -->\n"
      << "<Xdmf Version=\"3.0\">\n <Domain>\n";
    // One temporal collection whose steps are spatial collections of a "discs" grid and a
    // "boundary" grid. (Two temporal collections side by side lose their time steps in ParaView's
    // XDMF2 reader as soon as their time sets differ, e.g. a first snapshot without discs.)
    // An empty discs or boundary grid is left out: the XDMF2 reader cannot read zero-length
    // geometry.
    x << "  <Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto &e : snapshots_) {
        const std::string p = "/snapshots/" + e.name + "/";
        x << "   <Grid Name=\"snapshot_" << e.name
          << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
          << "    <Time Value=\"" << e.time_ka << "\"/>\n";
        if (e.discs > 0) {
            const std::string n = std::to_string(e.discs);
            x << "    <Grid Name=\"discs\" GridType=\"Uniform\">\n"
              << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
              << "\" NodesPerElement=\"1\">";
            index_slab(x, n, e.discs);
            x << "</Topology>\n     <Geometry GeometryType=\"XY\">";
            item(x, n + " 2", "Float", 8, p + "xz");
            x << "</Geometry>\n";
            const struct {
                const char *name, *type;
                int precision;
            } attrs[] = {{"radius", "Float", 8}, {"id", "UInt", 8},
                         {"vx", "Float", 8},     {"vz", "Float", 8},
                         {"deposition_time_ka", "Float", 8},
                         {"material", "Int", 4}, {"package", "Int", 4},
                         {"packet", "Int", 4}};
            auto attribute = [&](const std::string &label, const char *type, int precision, const std::string &path) {
                x << "     <Attribute Name=\"" << label << "\" AttributeType=\"Scalar\" Center=\"Node\">";
                item(x, n, type, precision, p + path);
                x << "</Attribute>\n";
            };
            for (const auto &a : attrs) attribute(a.name, a.type, a.precision, a.name);
            if (e.deposition_fields) {
                attribute("deposition_depth_m", "Float", 8, "deposition_depth_m");
                attribute("deposition_shoreline_distance_m", "Float", 8, "deposition_shoreline_distance_m");
            }
            if (e.strain)
                for (const char *q : {"max_shear", "dilation", "rotation", "extension", "shortening"})
                    attribute(std::string("strain_") + q, "Float", 8, std::string("strain/") + q);
            if (e.cumulative_strain)
                for (const char *q : {"max_shear", "dilation", "rotation"})
                    attribute(std::string("cumulative_strain_") + q, "Float", 8, std::string("cumulative_strain/") + q);
            x << "    </Grid>\n";
        }
        if (e.segments > 0) {
            const std::string m = std::to_string(e.segments);
            x << "    <Grid Name=\"boundary\" GridType=\"Uniform\">\n"
              << "     <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << m
              << "\" NodesPerElement=\"2\">";
            index_slab(x, m + " 2", 2 * e.segments);
            // segments (m x 4: x0 z0 x1 z1) read as 2m interleaved XY points.
            x << "</Topology>\n     <Geometry GeometryType=\"XY\">";
            item(x, m + " 4", "Float", 8, p + "boundary/segments");
            x << "</Geometry>\n     <Attribute Name=\"segment_body\" AttributeType=\"Scalar\" Center=\"Cell\">";
            item(x, m, "Int", 4, p + "boundary/segment_body");
            x << "</Attribute>\n    </Grid>\n";
        }
        x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";

    // Replace atomically, so a viewer never sees half a file.
    const std::string tmp = xdmf_path_ + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << x.str();
        out.close();
        if (!out)
            fail(SEDEM_ERR_INVALID_ARGUMENT, "XDMF file '", tmp, "' (beside HDF5 run file '", h5_path_,
                 "'): cannot write: ", std::strerror(errno));
    }
    if (std::rename(tmp.c_str(), xdmf_path_.c_str()) != 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "XDMF file '", xdmf_path_, "' (beside HDF5 run file '",
             h5_path_, "'): cannot replace: ", std::strerror(errno));
}

// =============================================================================================

std::size_t snapshot_count(const std::string &h5_path) {
    QuietHdf5 quiet;
    Handle f = open_for_reading(h5_path);
    return count_snapshots(Ctx{h5_path, SEDEM_ERR_INVALID_ARGUMENT}, f.get());
}

RunMetadata read_metadata(const std::string &h5_path) {
    QuietHdf5 quiet;
    Ctx c{h5_path, SEDEM_ERR_INVALID_ARGUMENT};
    Handle f = open_for_reading(h5_path);
    Handle run = c.own(H5Gopen2(f.get(), "run", H5P_DEFAULT), H5Gclose, "missing group /run");
    RunMetadata m;
    m.library_version = read_string_attr(c, run.get(), "library_version");
    m.start_time_utc = read_string_attr(c, run.get(), "start_time_utc");
    m.scene_path = read_string_attr(c, run.get(), "scene_path");
    m.seed = read_scalar_attr<std::uint64_t>(c, run.get(), "seed");
    m.model_seconds_per_ka = read_scalar_attr<double>(c, run.get(), "model_seconds_per_ka");
    m.packet_ka = read_scalar_attr<double>(c, run.get(), "packet_ka");
    m.duration_ka = read_scalar_attr<double>(c, run.get(), "duration_ka");
    const auto text = read_strings(c, run.get(), "/run", "scene_text");
    m.scene_text = text.empty() ? std::string() : text.front();
    if (H5Aexists(run.get(), "status") > 0) m.status = read_string_attr(c, run.get(), "status");
    return m;
}

SnapshotData read_snapshot(const std::string &h5_path, std::size_t index) {
    QuietHdf5 quiet;
    Ctx c{h5_path, SEDEM_ERR_INVALID_ARGUMENT};
    Handle f = open_for_reading(h5_path);
    const std::size_t count = count_snapshots(c, f.get());
    if (index >= count)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", h5_path, "': no snapshot ", index,
             " (the file has ", count, count == 1 ? " snapshot" : " snapshots", ")");
    const std::string where = "/snapshots/" + snapshot_name(index);
    Handle g = c.own(H5Gopen2(f.get(), where.c_str(), H5P_DEFAULT), H5Gclose, "cannot open " + where);
    const hid_t gid = g.get();
    SnapshotData s;
    s.time_ka = read_scalar_attr<double>(c, gid, "time_ka");
    s.model_time_s = read_scalar_attr<double>(c, gid, "model_time_s");
    s.sea_level_m = read_scalar_attr<double>(c, gid, "sea_level_m");
    s.step = read_scalar_attr<std::uint64_t>(c, gid, "step");
    if (H5Aexists(gid, "discs_lost") > 0) s.discs_lost = read_scalar_attr<std::uint64_t>(c, gid, "discs_lost");
    s.id = read_array<std::uint64_t>(c, gid, where, "id");
    s.x = read_array<double>(c, gid, where, "x");
    s.z = read_array<double>(c, gid, where, "z");
    s.radius = read_array<double>(c, gid, where, "radius");
    s.vx = read_array<double>(c, gid, where, "vx");
    s.vz = read_array<double>(c, gid, where, "vz");
    s.deposition_time_ka = read_array<double>(c, gid, where, "deposition_time_ka");
    s.material = read_array<std::int32_t>(c, gid, where, "material");
    s.package = read_array<std::int32_t>(c, gid, where, "package");
    s.packet = read_array<std::int32_t>(c, gid, where, "packet");
    const std::string bw = where + "/boundary";
    Handle b = c.own(H5Gopen2(gid, "boundary", H5P_DEFAULT), H5Gclose, "missing group " + bw);
    s.segments = read_array<double>(c, b.get(), bw, "segments", 4);
    s.segment_body = read_array<std::int32_t>(c, b.get(), bw, "segment_body");
    if (exists(b.get(), "segment_radius")) s.segment_radius = read_array<double>(c, b.get(), bw, "segment_radius");
    s.body_names = read_strings(c, b.get(), bw, "body_names");
    if (exists(gid, "deposition_depth_m")) {
        s.deposition_depth_m = read_array<double>(c, gid, where, "deposition_depth_m");
        s.deposition_shoreline_distance_m = read_array<double>(c, gid, where, "deposition_shoreline_distance_m");
    }
    if (exists(gid, "strain")) {
        const std::string sw = where + "/strain";
        Handle sg = c.own(H5Gopen2(gid, "strain", H5P_DEFAULT), H5Gclose, "cannot open " + sw);
        SnapshotData::Strain e;
        e.window_ka = read_scalar_attr<double>(c, sg.get(), "window_ka");
        e.neighbour_radius_m = read_scalar_attr<double>(c, sg.get(), "neighbour_radius_m");
        e.max_shear = read_array<double>(c, sg.get(), sw, "max_shear");
        e.dilation = read_array<double>(c, sg.get(), sw, "dilation");
        e.rotation = read_array<double>(c, sg.get(), sw, "rotation");
        e.extension = read_array<double>(c, sg.get(), sw, "extension");
        e.shortening = read_array<double>(c, sg.get(), sw, "shortening");
        e.neighbours = read_array<std::int32_t>(c, sg.get(), sw, "neighbours");
        s.strain = std::move(e);
    }
    if (exists(gid, "cumulative_strain")) {
        const std::string sw = where + "/cumulative_strain";
        Handle sg = c.own(H5Gopen2(gid, "cumulative_strain", H5P_DEFAULT), H5Gclose, "cannot open " + sw);
        SnapshotData::CumulativeStrain e;
        e.neighbour_radius_m = read_scalar_attr<double>(c, sg.get(), "neighbour_radius_m");
        e.max_shear = read_array<double>(c, sg.get(), sw, "max_shear");
        e.dilation = read_array<double>(c, sg.get(), sw, "dilation");
        e.rotation = read_array<double>(c, sg.get(), sw, "rotation");
        e.increments = read_array<std::int32_t>(c, sg.get(), sw, "increments");
        e.skipped = read_array<std::int32_t>(c, sg.get(), sw, "skipped");
        s.cumulative_strain = std::move(e);
    }
    if (exists(gid, "lithified")) s.lithified = read_array<std::int32_t>(c, gid, where, "lithified");
    if (exists(gid, "bonds")) {
        const std::string bw2 = where + "/bonds";
        Handle bg = c.own(H5Gopen2(gid, "bonds", H5P_DEFAULT), H5Gclose, "cannot open " + bw2);
        SnapshotData::Bonds e;
        e.pairs = read_array<std::uint64_t>(c, bg.get(), bw2, "pairs", 2);
        e.tension = read_array<double>(c, bg.get(), bw2, "tension");
        e.shear_force = read_array<double>(c, bg.get(), bw2, "shear_force");
        e.break_pairs = read_array<std::uint64_t>(c, bg.get(), bw2, "break_pairs", 2);
        e.break_time_s = read_array<double>(c, bg.get(), bw2, "break_time_s");
        e.break_xz = read_array<double>(c, bg.get(), bw2, "break_xz", 2);
        e.break_force = read_array<double>(c, bg.get(), bw2, "break_force");
        e.break_mode = read_array<std::int32_t>(c, bg.get(), bw2, "break_mode");
        const auto totals = read_array<std::uint64_t>(c, bg.get(), bw2, "totals");
        if (totals.size() == 2) {
            e.broken_total = totals[0];
            e.dropped_total = totals[1];
        }
        s.bonds = std::move(e);
    }
    if (exists(gid, "profile")) {
        const std::string pw = where + "/profile";
        Handle pg = c.own(H5Gopen2(gid, "profile", H5P_DEFAULT), H5Gclose, "cannot open " + pw);
        s.profile = SnapshotData::Profile{read_array<double>(c, pg.get(), pw, "x"), read_array<double>(c, pg.get(), pw, "z")};
    }
    if (exists(gid, "front")) {
        Handle fg = c.own(H5Gopen2(gid, "front", H5P_DEFAULT), H5Gclose, "cannot open " + where + "/front");
        SnapshotData::Front fr;
        fr.flags = read_scalar_attr<std::int32_t>(c, fg.get(), "flags");
        for (const auto &a : kFrontAttributes) fr.*a.member = read_scalar_attr<double>(c, fg.get(), a.name);
        s.front = fr;
    }
    if (exists(gid, "failure")) {
        Handle fg = c.own(H5Gopen2(gid, "failure", H5P_DEFAULT), H5Gclose, "cannot open " + where + "/failure");
        SnapshotData::Failure fa;
        fa.flags = read_scalar_attr<std::int32_t>(c, fg.get(), "flags");
        for (const auto &a : kFailureAttributes) fa.*a.member = read_scalar_attr<double>(c, fg.get(), a.name);
        for (const auto &a : kFailureCounts) fa.*a.member = read_scalar_attr<std::int64_t>(c, fg.get(), a.name);
        s.failure = fa;
    }
    return s;
}

void replace_profile_and_front(const std::string &h5_path, std::size_t index, const SnapshotData &s) {
    if (s.profile && s.profile->x.size() != s.profile->z.size())
        fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", h5_path, "': profile has ", s.profile->x.size(),
             " x values but ", s.profile->z.size(), " z values");
    QuietHdf5 quiet;
    {
        Handle f = open_for_reading(h5_path);  // checks it is a run file
        const std::size_t count = count_snapshots(Ctx{h5_path, SEDEM_ERR_INVALID_ARGUMENT}, f.get());
        if (index >= count)
            fail(SEDEM_ERR_INVALID_ARGUMENT, "HDF5 run file '", h5_path, "': no snapshot ", index, " (the file has ",
                 count, count == 1 ? " snapshot" : " snapshots", ")");
    }
    Ctx c{h5_path, SEDEM_ERR_INVALID_ARGUMENT};
    Handle fapl = file_access(c);
    Handle f = c.own(H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, "cannot open for writing");
    c.status = SEDEM_ERR_INTERNAL;
    const std::string where = "/snapshots/" + snapshot_name(index);
    Handle g = c.own(H5Gopen2(f.get(), where.c_str(), H5P_DEFAULT), H5Gclose, "cannot open " + where);
    for (const char *name : {"profile", "front", "failure"})
        if (exists(g.get(), name)) c.check(H5Ldelete(g.get(), name, H5P_DEFAULT), std::string("cannot replace ") + name);
    write_profile_and_front(c, g.get(), s);
    c.check(H5Fflush(f.get(), H5F_SCOPE_LOCAL), "cannot flush after writing " + where);
}

std::string read_string_attribute(const std::string &h5_path, const std::string &object_path,
                                  const std::string &name) {
    QuietHdf5 quiet;
    Ctx c{h5_path, SEDEM_ERR_INVALID_ARGUMENT};
    Handle fapl = file_access(c);
    Handle f = c.own(H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose,
                     "cannot open for reading");
    Handle obj = c.own(H5Oopen(f.get(), object_path.c_str(), H5P_DEFAULT), H5Oclose,
                       "no object '" + object_path + "'");
    return read_string_attr(c, obj.get(), name.c_str());
}

}  // namespace sedem::io
