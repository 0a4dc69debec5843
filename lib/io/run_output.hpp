// Run output: one HDF5 file per run (metadata + a snapshot group per output time) and an XDMF
// file beside it so ParaView opens the time series. The layout is documented in
// docs/output-format.md; tools/plot_delta.py reads the same layout.
//
// Errors (file cannot be created or read, inconsistent SnapshotData, missing snapshot index,
// failed HDF5 call) throw sedem::Error with a message naming the file.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sedem::io {

// Format version written to the root attribute `format_version`; bumped when the layout changes
// incompatibly.
inline constexpr int kFormatVersion = 1;

struct RunMetadata {
    std::string scene_text;       // the scene file's full text (YAML), as run
    std::string scene_path;       // where it was read from ("" if built by a host)
    std::string library_version;  // e.g. "0.1.0"
    std::string start_time_utc;   // ISO 8601, e.g. "2025-01-31T12:00:00Z"
    std::uint64_t seed = 0;
    double model_seconds_per_ka = 0.0;  // time compression (s of model time per ka)
    double packet_ka = 0.0;             // deposition-packet length used for colouring (ka)
    double duration_ka = 0.0;           // planned run length (ka)
    // How the run ended, as the writer last recorded it (/run attribute `status`; "" in files
    // written before it existed): "running" (or killed while running), "completed", "stopped at
    // T ka", "failed: message", "closed" (a host's file through the C API). Not written from here.
    std::string status;
};

// One output time. Per-disc arrays (id ... packet) all have one entry per disc, in the same order
// (ascending id when taken from the simulator). Boundary: segments holds x0 z0 x1 z1 per segment,
// segment_body the index of each segment's body in body_names.
struct SnapshotData {
    double time_ka = 0.0;       // geological time (ka)
    double model_time_s = 0.0;  // simulator time (s)
    double sea_level_m = 0.0;   // sea level elevation (m)
    std::uint64_t step = 0;     // simulator step count
    std::uint64_t discs_lost = 0;  // discs that left the domain so far (attribute `discs_lost`)
    std::vector<std::uint64_t> id;
    std::vector<double> x, z, radius, vx, vz, deposition_time_ka;
    std::vector<std::int32_t> material, package, packet;
    std::vector<double> segments;  // x0 z0 x1 z1 per segment (m)
    std::vector<std::int32_t> segment_body;
    std::vector<double> segment_radius;  // capsule radius per segment (m); empty: all 0 (lines)
    std::vector<std::string> body_names;

    // Optional blocks (docs/output-format.md), written when present and read back when the file
    // has them; a file without them is still a valid run file.
    // Per disc, recorded at deposition: depth below sea level of the centre, and the distance
    // from the shoreline (positive seaward). NaN for discs the run did not deposit.
    std::vector<double> deposition_depth_m, deposition_shoreline_distance_m;
    struct Strain {  // incremental strain over window_ka before the snapshot (docs/analysis.md)
        double window_ka = 0.0;
        double neighbour_radius_m = 0.0;
        std::vector<double> max_shear, dilation, rotation, extension, shortening;  // per disc; NaN: flagged
        std::vector<std::int32_t> neighbours;
    };
    std::optional<Strain> strain;
    struct CumulativeStrain {  // finite strain since each disc settled (cumulative_strain effect)
        double neighbour_radius_m = 0.0;
        std::vector<double> max_shear, dilation, rotation;  // per disc; NaN: not tracked
        std::vector<std::int32_t> increments, skipped;     // composed, and of them unmeasurable
    };
    std::optional<CumulativeStrain> cumulative_strain;
    struct Profile {  // surface z(x): upper envelope of discs and basement (m)
        std::vector<double> x, z;
    };
    std::optional<Profile> profile;
    struct Front {  // delta front measured on the profile (docs/analysis.md); NaN: not found
        std::int32_t flags = 0;
        double shoreline_x_m = 0, brink_x_m = 0, brink_z_m = 0, toe_x_m = 0, toe_z_m = 0;
        double foreset_dip_deg = 0, foreset_fit_rms_m = 0, front_height_m = 0;
    };
    std::optional<Front> front;
    struct Failure {  // failure depth at the front from the incremental strain (docs/analysis.md)
        std::int32_t flags = 0;
        double band_strain = 0;  // the shear strain of a localised disc used
        double depth_m = 0, depth_fraction = 0, deepest_x_m = 0, deepest_z_m = 0;
        double band_x_min_m = 0, band_x_max_m = 0;
        std::int64_t band_discs = 0, bands = 0, localised_discs = 0;
    };
    std::optional<Failure> failure;  // written with the profile and front, when the snapshot has strain
    struct Bonds {  // the bonds effect: intact bonds now, and the breaks since the previous snapshot
        std::vector<std::uint64_t> pairs;         // id_a id_b per intact bond, ascending
        std::vector<double> tension, shear_force;  // N per m, of the last force evaluation
        std::vector<std::uint64_t> break_pairs;   // id_a id_b per break
        std::vector<double> break_time_s, break_xz, break_force;  // model time (s); midpoint x z (m); N per m
        std::vector<std::int32_t> break_mode;     // 1 tension, 2 shear (sedem_bond_break_mode)
        std::uint64_t broken_total = 0, dropped_total = 0;  // since the run began
    };
    std::optional<Bonds> bonds;
    std::vector<std::int32_t> lithified;  // per disc, 1 once lithified (lithification); empty: absent

    std::size_t disc_count() const { return id.size(); }
    std::size_t segment_count() const { return segment_body.size(); }
};

// Writes a run file. The constructor creates (truncates) h5_path and writes the metadata; each
// write() adds /snapshots/NNNNNN, flushes the file and rewrites <stem>.xdmf beside it, so a run
// that dies keeps every snapshot it completed. Not copyable; not thread-safe (one writer per
// file, calls from one thread).
class RunWriter {
public:
    // vtk_series: also write the VTK series beside the file (io/vtk_series.hpp): <stem>_vtk/
    // with one .vtu per snapshot and <stem>.pvd listing them.
    RunWriter(const std::string &h5_path, const RunMetadata &meta, bool vtk_series = false);
    // Continues an existing run file (a restarted run): keeps its snapshots up to resume_at_ka
    // and drops the later ones and any marked interrupted (written when a run was stopped), which
    // must come after those kept. The next write() appends after the last one kept; a file with a
    // VTK series goes on writing it.
    RunWriter(const std::string &h5_path, double resume_at_ka);
    RunWriter(const RunWriter &) = delete;
    RunWriter &operator=(const RunWriter &) = delete;
    ~RunWriter();  // closes the file if close() was not called (never throws)

    // Validates s (all per-disc arrays the same length, segments 4 values each, one body index
    // per segment, times finite and not decreasing) before writing anything. interrupted marks
    // the state of a run stopped between output times (attribute `interrupted` = 1).
    void write(const SnapshotData &s, bool interrupted = false);
    // Records how the run stands (/run attribute `status`, flushed at once): RunMetadata::status.
    void set_status(const std::string &status);
    // Closes the file; further write() calls throw. Idempotent.
    void close();

    const std::string &h5_path() const { return h5_path_; }
    const std::string &xdmf_path() const { return xdmf_path_; }
    std::size_t snapshot_count() const { return snapshots_.size(); }
    std::size_t snapshots_dropped() const { return dropped_; }  // by the resuming constructor
    bool vtk_series() const { return vtk_; }

private:
    struct Entry {
        std::string name;
        double time_ka;
        std::size_t discs, segments;
        bool deposition_fields, strain, cumulative_strain;
    };
    void write_xdmf() const;
    void write_vtk_collection() const;  // <stem>.pvd for the snapshots recorded

    std::string h5_path_, xdmf_path_;
    std::int64_t file_ = -1;  // hid_t
    std::vector<Entry> snapshots_;
    std::size_t dropped_ = 0;
    bool vtk_ = false;
};

// Path of the XDMF file written beside an HDF5 run file: the same path with its extension
// replaced by ".xdmf" ("run.h5" -> "run.xdmf").
std::string xdmf_path_for(const std::string &h5_path);

// Readers (open the file read-only for each call; safe on a file a RunWriter in the same process
// still has open).
std::size_t snapshot_count(const std::string &h5_path);
SnapshotData read_snapshot(const std::string &h5_path, std::size_t index);
RunMetadata read_metadata(const std::string &h5_path);
// Writes s.profile and s.front (those present) into snapshot `index` of an existing run file,
// replacing the ones it has: used to analyse runs written before the blocks existed, or again
// with other settings. Other datasets are left as they are.
void replace_profile_and_front(const std::string &h5_path, std::size_t index, const SnapshotData &s);

// A string attribute of any object, e.g. ("/snapshots/000000/x", "units") -> "m".
std::string read_string_attribute(const std::string &h5_path, const std::string &object_path,
                                  const std::string &name);

}  // namespace sedem::io
