// Geometry of a disc-segment contact, shared by the force kernel and the diagnostics.
//  - Closest point on the segment; a zero-radius rounded cap at each free end.
//  - A vertex shared by two segments of a polyline is felt once: the segment that ends there
//    leaves it to the one that starts there, which in turn leaves it to its predecessor's interior
//    when the disc lies beside that interior.
//  - Side memory: a contact with the segment's interior keeps the side on which it began, so a
//    disc whose centre crosses the line is pushed back, not through (no tunnelling).
#pragma once
#include <cmath>
#include <cstdint>

#include "boundaries/bodies.hpp"

namespace sedem {

struct WallGeometry {
    double nx, ny;    // unit normal from the wall point towards the disc side
    double overlap;   // m, > 0 when in contact
    double cx, cy;    // contact point on the segment
    double arm;       // distance from disc centre to the contact point (m)
    std::int8_t side; // side to record for this contact
};

// Returns false if the disc does not touch segment s (or the contact belongs to a neighbour).
inline bool wall_geometry(const Segments &sg, std::uint32_t s, double px, double py, double r,
                          std::int8_t recorded_side, WallGeometry &g) {
    const double ax = sg.ax[s], ay = sg.ay[s], bx = sg.bx[s], by = sg.by[s];
    double cx, cy, u_raw;
    closest_on_segment(ax, ay, bx, by, px, py, cx, cy, u_raw);
    if (u_raw >= 1.0 && sg.next[s] >= 0) return false;  // shared end: the next segment owns it
    if (u_raw <= 0.0 && sg.prev[s] >= 0) {
        const std::uint32_t q = static_cast<std::uint32_t>(sg.prev[s]);
        double qx, qy, uq;
        closest_on_segment(sg.ax[q], sg.ay[q], sg.bx[q], sg.by[q], px, py, qx, qy, uq);
        if (uq > 0.0 && uq < 1.0) return false;  // beside the predecessor's interior
    }
    const double ex = bx - ax, ey = by - ay;
    const double cross = ex * (py - ay) - ey * (px - ax);
    const std::int8_t side_now = cross >= 0.0 ? 1 : -1;
    double dx = px - cx, dy = py - cy;
    double dist = std::sqrt(dx * dx + dy * dy);
    const bool interior = u_raw > 0.0 && u_raw < 1.0;
    std::int8_t side = recorded_side != 0 ? recorded_side : side_now;
    double overlap;
    if (interior && side != side_now) {
        // Centre has crossed the line during this contact: push back to the recorded side.
        overlap = r + dist;
        const double len = std::sqrt(ex * ex + ey * ey);
        g.nx = -ey / len * side;
        g.ny = ex / len * side;
    } else {
        overlap = r - dist;
        if (overlap <= 0.0) return false;
        if (dist > 0.0) {
            g.nx = dx / dist;
            g.ny = dy / dist;
        } else {  // centre exactly on the line: use the segment normal on the recorded side
            const double len = std::sqrt(ex * ex + ey * ey);
            g.nx = len > 0.0 ? -ey / len * side : 0.0;
            g.ny = len > 0.0 ? ex / len * side : 1.0;
        }
    }
    g.overlap = overlap;
    g.cx = cx;
    g.cy = cy;
    g.arm = dist;
    g.side = side;
    return true;
}

}  // namespace sedem
