// Packages placed into a running Simulation: snapshot its discs and segments, plan with the
// SurfacePlanner, add the discs. Shared by the delta driver and the C API.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "core/simulation.hpp"
#include "deposition/planner.hpp"

namespace sedem::deposition {

struct PackageOutcome {
    PackageResult result;
    std::vector<std::uint64_t> ids;  // ids of the added discs, in placement order
    double shoreline_x = 0.0;        // shoreline before placement (m)
};

// Validates the request (area > 0 and finite, radii, material, direction, wave-base range) before
// changing anything, then places and adds the discs (at rest).
PackageOutcome add_package(Simulation &sim, const PackageRequest &req, int material, std::mt19937_64 &rng);

}  // namespace sedem::deposition
