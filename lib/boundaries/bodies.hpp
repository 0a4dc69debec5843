// Rigid boundaries: segments grouped into bodies. A segment is a capsule: the points within its
// radius of the line a-b. Polyline segments have radius 0 (a line with rounded zero-radius end
// caps); a fixed element is a zero-length segment with the radius of a disc, so a row of them is
// a basement that stays rough at the element scale even when its friction is 0. Each body
// has a prescribed rigid motion: translation velocity and rotation rate about a pivot that moves
// with the translation. Segment endpoints are recomputed from reference coordinates and the body
// pose every step, so rotation does not accumulate rounding drift in the geometry.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

namespace sedem {

struct Body {
    double friction = 0.5;
    double rolling_friction = 0.0;  // mu_r against discs, with rolling resistance
    // Motion (constant until changed).
    double vx = 0.0, vy = 0.0, omega = 0.0;
    // Pose: rotation angle since the reference and the pivot's current and reference positions.
    double angle = 0.0;
    double pivot_x = 0.0, pivot_y = 0.0;        // current (m)
    double pivot_ref_x = 0.0, pivot_ref_y = 0.0;  // where the pivot was at angle 0 (m)
    bool moving() const { return vx != 0.0 || vy != 0.0 || omega != 0.0; }
};

struct Segments {
    // Current endpoints a=(ax,ay), b=(bx,by); reference endpoints at the body's zero pose.
    std::vector<double> ax, ay, bx, by;
    std::vector<double> ref_ax, ref_ay, ref_bx, ref_by;
    std::vector<std::int32_t> body;
    // Capsule radius (m): 0 for a polyline segment, the element's radius for a fixed element.
    std::vector<double> radius;
    // Connected neighbours in a polyline (-1: free end). prev shares our a, next shares our b.
    std::vector<std::int32_t> prev, next;
    // The same for the force pass's vectorised wall loop, which must not mix integer and double
    // comparisons (boundaries/wall_contact.hpp): 1.0 where prev (next) exists, else 0.0, and the
    // predecessor's index, or the segment's own at a free start.
    std::vector<double> has_prev, has_next;
    std::vector<std::uint32_t> pred;
    // 1/|b - a|^2 (1 for a zero-length segment) and 1/|b - a| (0 for one), kept with the
    // endpoints (place): the wall loop multiplies by them instead of dividing, per disc-segment
    // candidate and step three divisions and a square root fewer (boundaries/wall_contact.hpp;
    // Exp 1 on Zen 3 ~8% faster).
    std::vector<double> inv_len2, inv_len;
    // Displacement of each endpoint since the last neighbour-list build (max of the two ends).
    std::vector<double> ax_built, ay_built, bx_built, by_built;

    std::size_t size() const { return ax.size(); }

    void push(std::int32_t b, double x0, double y0, double x1, double y1, std::int32_t p,
              std::int32_t n, const Body &bd, double capsule_radius = 0.0) {
        ax.push_back(x0); ay.push_back(y0); bx.push_back(x1); by.push_back(y1);
        // Reference coordinates: undo the body's current pose.
        double rx0, ry0, rx1, ry1;
        to_reference(bd, x0, y0, rx0, ry0);
        to_reference(bd, x1, y1, rx1, ry1);
        ref_ax.push_back(rx0); ref_ay.push_back(ry0); ref_bx.push_back(rx1); ref_by.push_back(ry1);
        body.push_back(b); radius.push_back(capsule_radius); prev.push_back(p); next.push_back(n);
        has_prev.push_back(p >= 0 ? 1.0 : 0.0); has_next.push_back(n >= 0 ? 1.0 : 0.0);
        pred.push_back(p >= 0 ? static_cast<std::uint32_t>(p) : static_cast<std::uint32_t>(pred.size()));
        ax_built.push_back(x0); ay_built.push_back(y0); bx_built.push_back(x1); by_built.push_back(y1);
        inv_len2.push_back(0.0); inv_len.push_back(0.0);
        place(size() - 1);
    }
    // Segment s's inverse lengths from its current endpoints.
    void place(std::size_t s) {
        const double ex = bx[s] - ax[s], ey = by[s] - ay[s], len2 = ex * ex + ey * ey;
        const double len = std::sqrt(len2);
        inv_len2[s] = 1.0 / (len2 > 0.0 ? len2 : 1.0);
        inv_len[s] = len > 0.0 ? 1.0 / len : 0.0;
    }

    static void to_reference(const Body &bd, double x, double y, double &rx, double &ry) {
        const double c = std::cos(bd.angle), s = std::sin(bd.angle);
        const double dx = x - bd.pivot_x, dy = y - bd.pivot_y;
        rx = bd.pivot_ref_x + c * dx + s * dy;
        ry = bd.pivot_ref_y - s * dx + c * dy;
    }
    static void from_reference(const Body &bd, double rx, double ry, double &x, double &y) {
        from_reference(bd, std::cos(bd.angle), std::sin(bd.angle), rx, ry, x, y);
    }
    // The same with the pose's cosine c and sine s given.
    static void from_reference(const Body &bd, double c, double s, double rx, double ry, double &x, double &y) {
        const double dx = rx - bd.pivot_ref_x, dy = ry - bd.pivot_ref_y;
        x = bd.pivot_x + c * dx - s * dy;
        y = bd.pivot_y + s * dx + c * dy;
    }

    // Advance every moving body by dt and place its segments. The pose's cosine and sine are
    // computed once per body, so a basement of many elements costs two multiply-adds per endpoint.
    void advance(std::vector<Body> &bodies, double dt) {
        pose_cos.resize(bodies.size());
        pose_sin.resize(bodies.size());
        for (std::size_t k = 0; k < bodies.size(); ++k) {
            Body &bd = bodies[k];
            if (!bd.moving()) continue;
            bd.angle += bd.omega * dt;
            bd.pivot_x += bd.vx * dt;
            bd.pivot_y += bd.vy * dt;
            pose_cos[k] = std::cos(bd.angle);
            pose_sin[k] = std::sin(bd.angle);
        }
        for (std::size_t s = 0; s < size(); ++s) {
            const Body &bd = bodies[body[s]];
            if (!bd.moving()) continue;
            const double c = pose_cos[body[s]], sn = pose_sin[body[s]];
            from_reference(bd, c, sn, ref_ax[s], ref_ay[s], ax[s], ay[s]);
            from_reference(bd, c, sn, ref_bx[s], ref_by[s], bx[s], by[s]);
            place(s);
        }
    }
    std::vector<double> pose_cos, pose_sin;  // advance's per-body scratch

    // Largest endpoint displacement since the last list build (rigid motion: the largest
    // displacement along a segment is at one of its ends).
    double max_displacement() const {
        double m2 = 0.0;
        for (std::size_t s = 0; s < size(); ++s) {
            const double da = (ax[s] - ax_built[s]) * (ax[s] - ax_built[s]) + (ay[s] - ay_built[s]) * (ay[s] - ay_built[s]);
            const double db = (bx[s] - bx_built[s]) * (bx[s] - bx_built[s]) + (by[s] - by_built[s]) * (by[s] - by_built[s]);
            m2 = std::fmax(m2, std::fmax(da, db));
        }
        return std::sqrt(m2);
    }
    void mark_built() { ax_built = ax; ay_built = ay; bx_built = bx; by_built = by; }

    std::size_t memory_bytes() const {
        std::size_t b = 0;
        auto add = [&b](const auto &v) { b += v.capacity() * sizeof(v[0]); };
        add(ax); add(ay); add(bx); add(by); add(ref_ax); add(ref_ay); add(ref_bx); add(ref_by);
        add(body); add(radius); add(prev); add(next); add(has_prev); add(has_next); add(pred); add(ax_built); add(ay_built); add(bx_built); add(by_built);
        add(inv_len2); add(inv_len);
        return b;
    }
};

// The bodies' friction and motion as arrays, refreshed before each force pass: the pass's
// vectorised wall loop reads them per disc-segment candidate, and GCC does not vectorise gathers
// of fields from an array of Body structs.
struct BodyArrays {
    std::vector<double> friction, rolling_friction, vx, vy, omega, pivot_x, pivot_y;
    void assign(const std::vector<Body> &bodies) {
        const std::size_t n = bodies.size();
        friction.resize(n); rolling_friction.resize(n); vx.resize(n); vy.resize(n); omega.resize(n); pivot_x.resize(n); pivot_y.resize(n);
        for (std::size_t b = 0; b < n; ++b) {
            friction[b] = bodies[b].friction;
            rolling_friction[b] = bodies[b].rolling_friction;
            vx[b] = bodies[b].vx; vy[b] = bodies[b].vy; omega[b] = bodies[b].omega;
            pivot_x[b] = bodies[b].pivot_x; pivot_y[b] = bodies[b].pivot_y;
        }
    }
};

// Closest point on segment s to (px,py): parameter u in [0,1] (clamped), point (cx,cy).
inline double closest_on_segment(double ax, double ay, double bx, double by, double px, double py,
                                 double &cx, double &cy, double &u_unclamped) {
    const double ex = bx - ax, ey = by - ay;
    const double len2 = ex * ex + ey * ey;
    double u = len2 > 0.0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0.0;
    u_unclamped = u;
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    cx = ax + u * ex;
    cy = ay + u * ey;
    return u;
}

}  // namespace sedem
