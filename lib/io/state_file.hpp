// Checkpoint files: the state a StateArchive walk (core/state_archive.hpp) stores, kept in one
// HDF5 file (layout: docs/output-format.md, "Checkpoint files"). Every dataset carries a
// Fletcher-32 checksum, so a damaged file is refused rather than loaded; a file is written under a
// temporary name and renamed, so a run killed while saving keeps its previous checkpoint.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "core/simulation.hpp"
#include "core/state_archive.hpp"

namespace sedem::io {

// Version of the checkpoint layout (root attribute `checkpoint_version`). A file of another
// version is refused with a message naming both.
inline constexpr int kCheckpointVersion = 1;

struct CheckpointHeader {
    std::string kind;             // "simulation" (a simulator) or "scene" (a delta run)
    std::string library_version;  // of the library that wrote it
    int version = 0;              // checkpoint_version
};

// Writes path: root attributes, then save(archive) puts the state under /state. Errors
// (SEDEM_ERR_INVALID_ARGUMENT naming the file) leave any earlier file at path as it was.
void write_checkpoint(const std::string &path, const std::string &kind, const std::function<void(StateArchive &)> &save);
// Checks the file (an HDF5 checkpoint of this version) and returns its header.
CheckpointHeader read_checkpoint_header(const std::string &path);
// Checks the header as read_checkpoint_header, then load(archive, header) reads the state.
void read_checkpoint(const std::string &path, const std::function<void(StateArchive &, const CheckpointHeader &)> &load);

// A simulator in a checkpoint file of kind "simulation"; load_simulation refuses other kinds.
// threads: as saved (-1) or this count.
void save_simulation(const Simulation &sim, const std::string &path);
std::unique_ptr<Simulation> load_simulation(const std::string &path, int threads = -1);

}  // namespace sedem::io
