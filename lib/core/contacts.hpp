// Neighbour pairs (a half Verlet list: each pair once, i < j as rows) with their per-contact
// history, and disc-segment candidates. Each pair's force is computed once and applied to both
// discs (Newton's third law); the block layout below keeps the parallel pass free of races and its
// sums in an order that does not depend on the thread count.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sedem {

struct PairList {
    // Rows (discs) are swept in blocks; see stepper.hpp for why a row can be finished in place
    // and what makes a row "late". About 2,048 rows a block, or 1,024 below 16,384 discs, so that
    // a small pile still has enough blocks to share between threads (a smaller block has more
    // late rows: 1,024 costs Scene A 7%), and, when there are several, an even number of them: a
    // thread takes whole blocks, and 3 blocks on 2 threads left one thread idle for up to a third
    // of every pass. The blocks are cut at equal estimated cost, not at equal rows: a row costs
    // its end of step, its pairs, its wall candidates and, if it is late, its completion (the
    // weights below), and the landward blocks of a delta, which hold the footwall, the fault
    // face and the topsets' walls, have three times the wall candidates of the others and no
    // late rows (Exp 1). The cut depends on the list alone,
    // never on the threads, so the sums run in the same order on any team. Blocks start at
    // multiples of 8 rows (whole 64-byte lines of each per-disc array).
    static constexpr std::uint32_t small_block_rows = 1024, large_block_rows = 2048;
    static std::size_t block_count_for(std::size_t n) {
        const std::size_t target = n < 8u * large_block_rows ? small_block_rows : large_block_rows;
        std::size_t blocks = (n + target - 1) / target;
        if (blocks > 1 && blocks % 2 != 0) ++blocks;
        return blocks;
    }
    // Time of the pass per row, per pair and per disc-segment candidate in ns: a least-squares
    // fit of every block's time per pass to its counts over 32,000 block layouts of Exp 1's first
    // 250 ka on one thread, 4.4% rms (docs/performance.md); only their ratios matter. A late
    // row's completion after the blocks cost 28 ns finished alone; in one vectorised run it costs
    // ~7 ns on one thread but ~28 ns on the second of two (its cross-block forces come from the
    // other core's cache), and 28 still leaves that thread a little the longer (3%).
    static constexpr double row_cost = 0.8, pair_cost = 4.8, wall_candidate_cost = 7.0, late_row_cost = 28.0;
    std::vector<std::uint32_t> block_start;  // block b: rows [block_start[b], block_start[b + 1])
    std::uint32_t max_block_rows = 0;        // of the current list

    std::vector<std::uint32_t> i, j;  // rows, i < j, sorted by i (a row's partners in cell order)
    std::vector<std::uint32_t> start; // row r's pairs are [start[r], start[r+1])
    // Contact history: history_size doubles per pair, as the contact law declares them
    // (physics/contact_law.hpp), all 0 when apart; slot c of every pair together (pair k's at
    // hist[c * size() + k]), so that the pass reads and writes each slot contiguously.
    std::size_t history_size = 1;
    std::vector<double> hist;
    double &history(std::size_t k, std::size_t c) { return hist[c * size() + k]; }
    double history(std::size_t k, std::size_t c) const { return hist[c * size() + k]; }
    // Each pair's force of the current pass lives only while its block is swept, in the sweeping
    // thread's scratch (per pair of the block: force on i from j, x and y interleaved (N/m); with
    // rotation the torques on i and j (N m/m); with energy tracking the dissipated work (J/m)):
    // a list-sized array would stream through memory twice per step for nothing. scratch holds
    // one slice of scratch_stride doubles per thread, sized for the largest block.
    std::vector<double> scratch;
    std::size_t scratch_stride = 0;
    // The scratch also holds, from scratch_acc on, the accumulators of the block being swept: per
    // row the force collected so far (x and y side by side), from its own pairs, the reactions
    // of the pairs of its block and its walls, then max_block_rows torques (rotation), then the
    // block's late-row mask (1.0 at a late row while its block is finished). Zero between blocks.
    // A late row's sum moves to late_acc (late_acc_t) at the end of its block and is completed
    // there.
    std::size_t scratch_acc = 0;
    std::vector<double> late_acc, late_acc_t;
    // Cross-block pairs (partner j in a later block than row i), numbered in pair order; block b's
    // are [block_cross[b], block_cross[b+1]). Their forces (x, y interleaved) and partner torques
    // are kept for the late rows.
    std::vector<std::uint32_t> block_cross;
    std::vector<double> cross_f, cross_tj;
    // Late rows (a pair from an earlier block acts on them), ascending, and for late row m its
    // cross-block pairs (numbers as above) late_pair[late_start[m] .. late_start[m+1]). Block b's
    // late rows are late_rows[block_late[b] .. block_late[b+1]) (block 0 has none).
    std::vector<std::uint32_t> late_rows, late_start, late_pair, block_late;

    std::size_t size() const { return i.size(); }
    std::size_t memory_bytes() const {
        std::size_t b = 0;
        auto add = [&b](const auto &v) { b += v.capacity() * sizeof(v[0]); };
        add(i); add(j); add(start); add(block_start); add(hist); add(scratch); add(late_acc); add(late_acc_t);
        add(block_cross); add(cross_f); add(cross_tj);
        add(late_rows); add(late_start); add(late_pair); add(block_late);
        return b;
    }
};

struct WallList {
    // Candidates sorted by disc row: for row p, entries [start[p], start[p+1]).
    std::vector<std::uint32_t> start, segment;
    std::vector<std::uint32_t> row;    // each candidate's row (the pass sweeps a block's candidates in one loop)
    std::size_t history_size = 1;      // contact history as in PairList
    std::vector<double> hist;
    double &history(std::size_t w, std::size_t c) { return hist[c * size() + w]; }
    double history(std::size_t w, std::size_t c) const { return hist[c * size() + w]; }
    std::vector<std::int32_t> side;    // side of the segment when the contact began (+1, -1); 0 = apart
                                       // (32-bit, the width of the pass's other integers, so its loop vectorises)
    std::size_t size() const { return segment.size(); }
    std::size_t memory_bytes() const {
        return start.capacity() * 4 + segment.capacity() * 4 + row.capacity() * 4 + hist.capacity() * 8 + side.capacity() * 4;
    }
};

}  // namespace sedem
