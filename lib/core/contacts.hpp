// Neighbour pairs (a half Verlet list: each pair once, i < j as rows) with their per-contact
// history, and disc-segment candidates. Forces are written per pair and gathered per disc through
// an incidence list, so the parallel loops never write the same memory and the sum order does not
// depend on the thread count.
#pragma once
#include <cstdint>
#include <vector>

namespace sedem {

struct PairList {
    std::vector<std::uint32_t> i, j;  // rows, i < j, sorted by i then j
    std::vector<double> xs;           // tangential spring history (m); 0 when apart
    std::vector<double> fx, fy;       // force on i from j in the last evaluation (N/m)
    std::vector<double> ti, tj;       // torques on i and j (N m/m), rotation effect only
    std::vector<double> dissipated;   // work dissipated this step (J/m), energy effect only
    // Incidence: for row p, entries [start[p], start[p+1]) of pair indices; the high bit marks
    // that p is the pair's j (force enters with a minus sign).
    std::vector<std::uint32_t> start, entry;
    static constexpr std::uint32_t j_side = 1u << 31;

    std::size_t size() const { return i.size(); }
    std::size_t memory_bytes() const {
        std::size_t b = 0;
        auto add = [&b](const auto &v) { b += v.capacity() * sizeof(v[0]); };
        add(i); add(j); add(xs); add(fx); add(fy); add(ti); add(tj); add(dissipated); add(start); add(entry);
        return b;
    }
};

struct WallList {
    // Candidates sorted by disc row: for row p, entries [start[p], start[p+1]).
    std::vector<std::uint32_t> start, segment;
    std::vector<double> xs;            // tangential spring history (m)
    std::vector<std::int8_t> side;     // side of the segment when the contact began; 0 = apart
    std::size_t size() const { return segment.size(); }
    std::size_t memory_bytes() const {
        return start.capacity() * 4 + segment.capacity() * 4 + xs.capacity() * 8 + side.capacity();
    }
};

}  // namespace sedem
