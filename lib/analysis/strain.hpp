// Incremental strain between two particle states (docs/analysis.md): for every disc of the current
// state, the best-fit deformation gradient of its neighbourhood (Falk & Langer 1998) and the
// strain measures derived from it. Pure functions on arrays; errors are sedem::Error whose messages
// name the C API argument at fault (the C layer prefixes the function name).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sedem::analysis {

// Columns of the per-disc result, equal to sedem_strain_component.
enum StrainComponent : int {
    max_shear = 0,   // gamma_max = (S1^2 - S2^2) / (2 S1 S2)
    dilation = 1,    // det F - 1
    rotation = 2,    // rad, counter-clockwise positive (polar decomposition F = R U)
    extension = 3,   // S1 - 1
    shortening = 4,  // S2 - 1
    neighbours = 5,  // neighbour count (always finite)
};
inline constexpr int strain_component_count = 6;

// A particle state as the caller holds it: n ids and n (x, z) centre pairs.
struct StateView {
    std::size_t n = 0;
    const std::uint64_t *ids = nullptr;
    const double *xz = nullptr;
};

struct StrainOptions {
    double neighbour_radius_m = 0.0;  // must be set (> 0)
    int min_neighbours = 3;           // >= 2
};

// Strain measures of one 2x2 deformation gradient F = [f[0] f[1]; f[2] f[3]] (row-major,
// x' = f0 x + f1 z, z' = f2 x + f3 z). Closed-form singular values and polar rotation:
// with E = (f0+f3)/2, G = (f2+f1)/2, H = (f2-f1)/2, D = (f0-f3)/2, Q = hypot(E, H), R = hypot(D, G),
// the singular values are Q + R and |Q - R|, det F = Q^2 - R^2 and the polar rotation is
// atan2(H, E). Valid for det F > 0 (the caller flags the rest).
struct Strain2 {
    double max_shear, dilation, rotation, extension, shortening;
};
Strain2 decompose(const double f[4]);

// Condition number test of the neighbourhood matrix sum d d^T: the smallest eigenvalue must be at
// least this fraction of the largest.
inline constexpr double min_eigenvalue_ratio = 1e-6;

// Best-fit deformation gradient of every disc of cur (in cur's order): f holds 4 values per disc
// (row-major, as decompose takes them), NaN for a flagged disc (see incremental_strain);
// neighbours the count found. The core of incremental_strain; the same checks and errors.
struct Gradients {
    std::vector<double> f;
    std::vector<std::int32_t> neighbours;
};
Gradients deformation_gradients(const StateView &ref, const StateView &cur, const StrainOptions &opt);

// Finite strain accumulated by composing incremental gradients (F <- dF F) over successive states,
// one update per state (e.g. every package interval): each disc's F maps its neighbourhood from
// the first state that held it (its deposition) to the last state given. A disc whose increment is
// flagged keeps its F and counts the increment as skipped, so a caller can tell how much of its
// history was measured. Discs missing from a state are dropped. Memory: one entry per disc.
class StrainAccumulator {
public:
    struct Finite {
        std::array<double, 4> f{1.0, 0.0, 0.0, 1.0};
        std::uint32_t increments = 0, skipped = 0;
    };
    // Errors as incremental_strain (cur may be empty: then every disc is dropped).
    void update(const StateView &cur, const StrainOptions &opt);
    const Finite *find(std::uint64_t id) const;  // nullptr: not in the last state
    std::size_t size() const { return acc_.size(); }

    // The whole state as arrays, per disc of the last state in its order (f row-major, 4 per
    // disc), and back (checkpoints store it). assign throws on arrays of inconsistent lengths.
    struct Arrays {
        std::vector<std::uint64_t> ids;
        std::vector<double> xz, f;
        std::vector<std::uint32_t> increments, skipped;
    };
    Arrays arrays() const;
    void assign(const Arrays &a);

private:
    std::unordered_map<std::uint64_t, Finite> acc_;
    std::vector<std::uint64_t> last_ids_;
    std::vector<double> last_xz_;
};

// Per disc of cur (in cur's order), strain_component_count values row-major. Flagged discs (absent
// from ref, too few neighbours, collinear neighbourhood, det F <= 0) have NaN in the five strain
// columns; the neighbour column holds the count found (0 for a disc absent from ref). Throws on
// invalid input (see the checks in strain.cpp), before computing anything.
std::vector<double> incremental_strain(const StateView &ref, const StateView &cur, const StrainOptions &opt);

// A regular raster: cell (i, k) covers [x0 + i dx, x0 + (i+1) dx) x [z0 + k dz, z0 + (k+1) dz),
// i < nx, k < nz; cells are stored row-major with x fastest (index k * nx + i).
struct Grid {
    double x0 = 0.0, z0 = 0.0, dx = 1.0, dz = 1.0;
    std::size_t nx = 0, nz = 0;
};
void check_grid(const Grid &g);  // throws: finite origin, finite positive spacing, nx, nz >= 1
std::size_t grid_cells(const Grid &g);

// Mean per cell of values[k * stride] over the n points xz[2k], xz[2k+1] lying in the cell, counting
// only finite values; NaN for a cell without one. Points outside the grid are ignored.
std::vector<double> grid_mean(const Grid &g, std::size_t n, const double *xz, const double *values,
                              std::size_t stride);

// incremental_strain, then the mean of one component over the discs of cur by their current centre.
std::vector<double> strain_grid(const StateView &ref, const StateView &cur, const StrainOptions &opt,
                                int component, const Grid &g);

}  // namespace sedem::analysis
