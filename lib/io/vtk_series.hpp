// The VTK series a run file can have beside it (docs/output-format.md, "VTK series"): one VTK XML
// unstructured grid (.vtu) per snapshot, the discs as vertices and the boundary segments as lines,
// and a ParaView collection (.pvd) listing them with their times. meshio and ParaView both read
// them; the XDMF index, which ParaView reads but meshio's XDMF readers do not (the mesh changes
// from one snapshot to the next), stays the reference.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "io/run_output.hpp"

namespace sedem::io {

// The folder of the series of a run file ("out/run.h5" -> "out/run_vtk") and its collection
// ("out/run.pvd").
std::string vtk_dir_for(const std::string &h5_path);
std::string pvd_path_for(const std::string &h5_path);
// Writes one snapshot as ASCII VTU (numbers with 17 significant digits: they read back exactly).
void write_vtu(const std::string &path, const SnapshotData &s);
// Writes the collection (time in ka, file relative to the collection), through a temporary file
// renamed over it.
void write_pvd(const std::string &path, const std::vector<std::pair<double, std::string>> &entries);

}  // namespace sedem::io
