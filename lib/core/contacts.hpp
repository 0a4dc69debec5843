// Neighbour pairs (a half Verlet list: each pair once, i < j as rows) with their per-contact
// history, and disc-segment candidates. Each pair's force is computed once and applied to both
// discs (Newton's third law); the block layout below keeps the parallel pass free of races and its
// sums in an order that does not depend on the thread count.
#pragma once
#include <cstdint>
#include <vector>

namespace sedem {

struct PairList {
    // Rows (discs) are swept in fixed blocks of block_rows; see stepper.cpp for why a row can be
    // finished in place and what makes a row "late".
    static constexpr std::uint32_t block_rows = 2048;

    std::vector<std::uint32_t> i, j;  // rows, i < j, sorted by i (a row's partners in cell order)
    std::vector<std::uint32_t> start; // row r's pairs are [start[r], start[r+1])
    std::vector<double> xs;           // tangential spring history (m); 0 when apart
    // Each pair's force of the current pass (force on i from j, N/m; x and y interleaved, f[2k]
    // and f[2k+1]), torques on i and j (N m/m, rotation effect only) and dissipated work (J/m,
    // energy effect only).
    std::vector<double> f, ti, tj, dissipated;
    // Per row, during a pass: the force collected so far (x and y interleaved, acc[2r] and
    // acc[2r+1]), from its own pairs, the reactions of the pairs of its block and its walls; for
    // a late row everything but its cross-block pairs until they are added. Torque likewise in
    // acc_t. Zero between passes.
    std::vector<double> acc, acc_t;
    // Late rows (a pair from an earlier block acts on them), ascending, and for late row m its
    // cross-block pairs late_pair[late_start[m] .. late_start[m+1]).
    std::vector<std::uint32_t> late_rows, late_start, late_pair;

    std::size_t size() const { return i.size(); }
    std::size_t memory_bytes() const {
        std::size_t b = 0;
        auto add = [&b](const auto &v) { b += v.capacity() * sizeof(v[0]); };
        add(i); add(j); add(start); add(xs); add(f); add(ti); add(tj); add(dissipated); add(acc); add(acc_t);
        add(late_rows); add(late_start); add(late_pair);
        return b;
    }
};

struct WallList {
    // Candidates sorted by disc row: for row p, entries [start[p], start[p+1]).
    std::vector<std::uint32_t> start, segment;
    std::vector<std::uint32_t> rows;   // rows with at least one candidate, ascending
    std::vector<double> xs;            // tangential spring history (m)
    std::vector<std::int8_t> side;     // side of the segment when the contact began; 0 = apart
    std::size_t size() const { return segment.size(); }
    std::size_t memory_bytes() const {
        return start.capacity() * 4 + segment.capacity() * 4 + rows.capacity() * 4 + xs.capacity() * 8 + side.capacity();
    }
};

}  // namespace sedem
