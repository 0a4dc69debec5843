// Failure depth: localised discs, their connected bands (union-find over a cell grid), and the
// depth below the profile of each band's discs inside the front zone.
#include "analysis/failure.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"

namespace sedem::analysis {

namespace {

struct UnionFind {
    std::vector<std::size_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
    std::size_t find(std::size_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    }
    void join(std::size_t a, std::size_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// Linear interpolation of the finite samples of a profile; NaN outside their x-range.
struct ProfileAt {
    std::vector<double> x, z;
    double operator()(double p) const {
        if (x.empty() || p < x.front() || p > x.back()) return std::numeric_limits<double>::quiet_NaN();
        if (x.size() == 1) return z.front();
        std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), p) - x.begin());
        k = std::clamp<std::size_t>(k, 1, x.size() - 1);
        const double t = (p - x[k - 1]) / (x[k] - x[k - 1]);
        return z[k - 1] + t * (z[k] - z[k - 1]);
    }
};

}  // namespace

void check_failure_options(const FailureOptions &o) {
    if (o.direction != 1 && o.direction != -1)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "direction must be +1 (progradation towards +x) or -1, got ", o.direction);
    if (!(std::isfinite(o.band_strain) && o.band_strain > 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "band_strain (shear strain) must be finite and > 0, got ", o.band_strain);
    if (!(std::isfinite(o.link_factor) && o.link_factor >= 1))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "link_factor must be finite and >= 1 (1 = touching discs), got ", o.link_factor);
    if (!(std::isfinite(o.min_band_extent_m) && o.min_band_extent_m >= 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "min_band_extent_m (m) must be finite and >= 0 (0 = 10 mean radii), got ",
             o.min_band_extent_m);
    if (!(std::isfinite(o.landward_margin_fraction) && o.landward_margin_fraction >= 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "landward_margin_fraction must be finite and >= 0, got ",
             o.landward_margin_fraction);
}

Failure measure_failure_depth(const FailureInput &in, const FailureOptions &o) {
    check_failure_options(o);
    const std::size_t n = in.n_discs;
    if (n > 0 && (!in.disc_xz || !in.radii || !in.shear_strain))
        fail(SEDEM_ERR_NULL_ARGUMENT, "disc_xz, radii and shear_strain must not be NULL when n_discs > 0");
    if (in.n_profile > 0 && (!in.profile_x || !in.profile_z))
        fail(SEDEM_ERR_NULL_ARGUMENT, "profile_x and profile_z must not be NULL when n_profile > 0");
    double r_sum = 0, r_max = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = in.disc_xz[2 * i], z = in.disc_xz[2 * i + 1], r = in.radii[i];
        if (!std::isfinite(x) || !std::isfinite(z)) fail(SEDEM_ERR_INVALID_ARGUMENT, "disc_xz[", i, "] is not finite");
        if (!(std::isfinite(r) && r > 0)) fail(SEDEM_ERR_INVALID_ARGUMENT, "radii[", i, "] must be finite and > 0, got ", r);
        if (std::isinf(in.shear_strain[i])) fail(SEDEM_ERR_INVALID_ARGUMENT, "shear_strain[", i, "] is infinite");
        r_sum += r;
        r_max = std::max(r_max, r);
    }
    ProfileAt prof;
    for (std::size_t k = 0; k < in.n_profile; ++k) {
        const double x = in.profile_x[k], z = in.profile_z[k];
        if (!std::isfinite(x)) fail(SEDEM_ERR_INVALID_ARGUMENT, "profile_x[", k, "] is not finite");
        if (k > 0 && !(x > in.profile_x[k - 1]))
            fail(SEDEM_ERR_INVALID_ARGUMENT, "profile_x must be strictly ascending (profile_x[", k, "] = ", x,
                 " after ", in.profile_x[k - 1], ")");
        if (std::isinf(z)) fail(SEDEM_ERR_INVALID_ARGUMENT, "profile_z[", k, "] is infinite");
        if (std::isnan(z)) continue;
        prof.x.push_back(x);
        prof.z.push_back(z);
    }
    for (double v : {in.brink_x_m, in.toe_x_m, in.front_height_m})
        if (std::isinf(v)) fail(SEDEM_ERR_INVALID_ARGUMENT, "the front's brink, toe and height must be finite or NaN");

    Failure out;
    out.min_band_extent_used_m = o.min_band_extent_m > 0 ? o.min_band_extent_m : (n > 0 ? 10.0 * r_sum / n : NAN);
    std::vector<std::size_t> loc;  // localised discs
    for (std::size_t i = 0; i < n; ++i)
        if (in.shear_strain[i] >= o.band_strain) loc.push_back(i);
    out.localised_discs = loc.size();
    const bool zone = std::isfinite(in.brink_x_m) && std::isfinite(in.toe_x_m) && std::isfinite(in.front_height_m) &&
                      in.front_height_m > 0;
    if (!zone) return out;
    out.flags |= failure_flag::front;
    if (loc.empty()) return out;

    // Bands: connected components of the localised discs. A cell of side >= the largest link
    // distance holds every partner of a disc in its own or the eight surrounding cells.
    const double cell = o.link_factor * 2.0 * r_max;
    auto key = [&](std::int64_t cx, std::int64_t cz) { return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cz); };
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
    std::vector<std::int64_t> cxs(loc.size()), czs(loc.size());
    for (std::size_t a = 0; a < loc.size(); ++a) {
        const double fx = std::floor(in.disc_xz[2 * loc[a]] / cell), fz = std::floor(in.disc_xz[2 * loc[a] + 1] / cell);
        if (std::fabs(fx) > 1e9 || std::fabs(fz) > 1e9)
            fail(SEDEM_ERR_INVALID_ARGUMENT, "disc_xz[", loc[a], "] lies more than 1e9 link distances (",
                 cell, " m) from the origin");
        cxs[a] = static_cast<std::int64_t>(fx);
        czs[a] = static_cast<std::int64_t>(fz);
        cells[key(cxs[a], czs[a])].push_back(a);
    }
    UnionFind uf(loc.size());
    for (std::size_t a = 0; a < loc.size(); ++a) {
        const std::size_t i = loc[a];
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dz = -1; dz <= 1; ++dz) {
                auto it = cells.find(key(cxs[a] + dx, czs[a] + dz));
                if (it == cells.end()) continue;
                for (std::size_t b : it->second) {
                    if (b <= a) continue;
                    const std::size_t j = loc[b];
                    const double ex = in.disc_xz[2 * j] - in.disc_xz[2 * i], ez = in.disc_xz[2 * j + 1] - in.disc_xz[2 * i + 1];
                    const double lim = o.link_factor * (in.radii[i] + in.radii[j]);
                    if (ex * ex + ez * ez <= lim * lim) uf.join(a, b);
                }
            }
    }

    struct Band {
        std::size_t discs = 0;
        double x0 = INFINITY, x1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
        double depth = -INFINITY;
        std::size_t deepest = 0;
        bool in_zone = false;
    };
    std::unordered_map<std::size_t, Band> bands;
    const double s_lo = o.direction * in.brink_x_m - o.landward_margin_fraction * in.front_height_m;
    const double s_hi = o.direction * in.toe_x_m;
    for (std::size_t a = 0; a < loc.size(); ++a) {
        const std::size_t i = loc[a];
        const double x = in.disc_xz[2 * i], z = in.disc_xz[2 * i + 1];
        Band &b = bands[uf.find(a)];
        ++b.discs;
        b.x0 = std::min(b.x0, x); b.x1 = std::max(b.x1, x);
        b.z0 = std::min(b.z0, z); b.z1 = std::max(b.z1, z);
        const double s = o.direction * x;
        if (s < s_lo || s > s_hi) continue;
        const double top = prof(x);
        if (std::isnan(top)) continue;
        b.in_zone = true;
        const double depth = std::max(0.0, top - z);
        if (depth > b.depth) { b.depth = depth; b.deepest = i; }
    }
    const Band *best = nullptr;
    for (const auto &[root, b] : bands) {
        (void)root;
        if (!b.in_zone || std::hypot(b.x1 - b.x0, b.z1 - b.z0) < out.min_band_extent_used_m) continue;
        ++out.bands;
        // Ties go to the band with the lower deepest-disc index, so the result does not depend on
        // the hash map's order.
        if (!best || b.depth > best->depth || (b.depth == best->depth && b.deepest < best->deepest)) best = &b;
    }
    if (!best) return out;
    out.flags |= failure_flag::band;
    out.depth_m = best->depth;
    out.depth_fraction = best->depth / in.front_height_m;
    out.deepest_x_m = in.disc_xz[2 * best->deepest];
    out.deepest_z_m = in.disc_xz[2 * best->deepest + 1];
    out.band_discs = best->discs;
    out.band_x_min_m = best->x0;
    out.band_x_max_m = best->x1;
    return out;
}

}  // namespace sedem::analysis
