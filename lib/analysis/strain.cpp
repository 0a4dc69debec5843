// Incremental strain: neighbourhoods from a cell grid on the reference centres, least-squares
// deformation gradient per disc, closed-form 2x2 decomposition. See strain.hpp and docs/analysis.md.
#include "analysis/strain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"

namespace sedem::analysis {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

void check_state(const StateView &s, const char *n_name, const char *xy_name, const char *what) {
    if (s.n == 0) fail(SEDEM_ERR_INVALID_ARGUMENT, n_name, " is 0: the ", what, " state has no disc");
    for (std::size_t k = 0; k < s.n; ++k)
        if (!std::isfinite(s.xz[2 * k]) || !std::isfinite(s.xz[2 * k + 1]))
            fail(SEDEM_ERR_INVALID_ARGUMENT, xy_name, ": disc ", k, " (id ", s.ids[k], ") has a non-finite coordinate (",
                 s.xz[2 * k], ", ", s.xz[2 * k + 1], ")");
}

// (id, row) sorted by id; a repeated id is an error naming the argument.
std::vector<std::pair<std::uint64_t, std::size_t>> sorted_ids(const StateView &s, const char *ids_name) {
    std::vector<std::pair<std::uint64_t, std::size_t>> v(s.n);
    for (std::size_t k = 0; k < s.n; ++k) v[k] = {s.ids[k], k};
    std::sort(v.begin(), v.end());
    for (std::size_t k = 1; k < v.size(); ++k)
        if (v[k].first == v[k - 1].first)
            fail(SEDEM_ERR_INVALID_ARGUMENT, ids_name, ": id ", v[k].first, " appears twice (rows ", v[k - 1].second, " and ",
                 v[k].second, ")");
    return v;
}

// One disc common to both states, filed in the cell of its reference centre.
struct Entry {
    std::uint64_t key;
    std::size_t cur;   // row in cur
    double ax, az;     // reference centre
    double bx, bz;     // current centre
};

constexpr std::int64_t max_cell = std::int64_t(1) << 30;  // clamping keeps adjacency (monotone)

// Division (not a product with 1/size, which can overflow to inf) keeps the map monotone for any
// positive size.
std::int64_t cell_of(double v, double lo, double size) {
    const double c = std::floor((v - lo) / size);
    if (!(c > 0)) return 0;
    if (c >= double(max_cell)) return max_cell;
    return static_cast<std::int64_t>(c);
}

std::uint64_t key_of(std::int64_t row, std::int64_t col) {
    return (static_cast<std::uint64_t>(row) << 31) | static_cast<std::uint64_t>(col);
}

}  // namespace

Strain2 decompose(const double f[4]) {
    const double E = 0.5 * (f[0] + f[3]), D = 0.5 * (f[0] - f[3]);
    const double G = 0.5 * (f[2] + f[1]), H = 0.5 * (f[2] - f[1]);
    const double Q = std::hypot(E, H), R = std::hypot(D, G);
    const double det = f[0] * f[3] - f[1] * f[2];
    const double s1 = Q + R, s2 = std::fabs(Q - R);
    Strain2 s;
    // (S1^2 - S2^2) / (2 S1 S2) = 2 Q R / |det F|, free of the cancellation in S1 - S2.
    s.max_shear = 2.0 * Q * R / std::fabs(det);
    s.dilation = det - 1.0;
    s.rotation = std::atan2(H, E);
    s.extension = s1 - 1.0;
    s.shortening = s2 - 1.0;
    return s;
}

namespace {
void check_options(const StrainOptions &opt) {
    if (!std::isfinite(opt.neighbour_radius_m) || !(opt.neighbour_radius_m > 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "neighbour_radius_m (m) must be finite and > 0 (e.g. 1.5 to 2 mean disc "
             "diameters), got ", opt.neighbour_radius_m);
    if (opt.min_neighbours < 2)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "min_neighbours must be >= 2 (a 2D gradient needs two independent "
             "directions), got ", opt.min_neighbours);
}
}  // namespace

Gradients deformation_gradients(const StateView &ref, const StateView &cur, const StrainOptions &opt) {
    check_options(opt);
    const double radius = opt.neighbour_radius_m;
    check_state(ref, "n_ref", "ref_xy", "reference");
    check_state(cur, "n_cur", "cur_xy", "current");
    const auto ref_sorted = sorted_ids(ref, "ref_ids");
    const auto cur_sorted = sorted_ids(cur, "cur_ids");

    // Row in ref of every row of cur (npos: absent, a new deposit).
    constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> ref_row(cur.n, npos);
    std::size_t common = 0;
    for (std::size_t a = 0, b = 0; a < ref_sorted.size() && b < cur_sorted.size();) {
        if (ref_sorted[a].first < cur_sorted[b].first) ++a;
        else if (cur_sorted[b].first < ref_sorted[a].first) ++b;
        else {
            ref_row[cur_sorted[b].second] = ref_sorted[a].second;
            ++common; ++a; ++b;
        }
    }
    if (common == 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "ref_ids, cur_ids: the two states share no disc: different particle sets");

    // Cell grid of side = radius on the reference centres of the common discs: every neighbour of a
    // disc lies in its own or one of the 8 adjacent cells. Entries sorted by (row, column, cur row).
    double xmin = INFINITY, zmin = INFINITY;
    for (std::size_t c = 0; c < cur.n; ++c)
        if (ref_row[c] != npos) {
            xmin = std::min(xmin, ref.xz[2 * ref_row[c]]);
            zmin = std::min(zmin, ref.xz[2 * ref_row[c] + 1]);
        }
    std::vector<Entry> cells;
    cells.reserve(common);
    for (std::size_t c = 0; c < cur.n; ++c) {
        if (ref_row[c] == npos) continue;
        const double ax = ref.xz[2 * ref_row[c]], az = ref.xz[2 * ref_row[c] + 1];
        cells.push_back({key_of(cell_of(az, zmin, radius), cell_of(ax, xmin, radius)), c, ax, az, cur.xz[2 * c],
                         cur.xz[2 * c + 1]});
    }
    std::sort(cells.begin(), cells.end(), [](const Entry &a, const Entry &b) {
        return a.key != b.key ? a.key < b.key : a.cur < b.cur;
    });
    const auto first_at_or_after = [&](std::uint64_t key) {
        return std::lower_bound(cells.begin(), cells.end(), key,
                                [](const Entry &e, std::uint64_t k) { return e.key < k; });
    };

    const double r2 = radius * radius;
    Gradients out;
    out.f.assign(4 * cur.n, nan_v);
    out.neighbours.assign(cur.n, 0);
    for (std::size_t i = 0; i < cur.n; ++i) {
        if (ref_row[i] == npos) continue;
        const double px = ref.xz[2 * ref_row[i]], pz = ref.xz[2 * ref_row[i] + 1];
        const double qx = cur.xz[2 * i], qz = cur.xz[2 * i + 1];
        const std::int64_t ci = cell_of(pz, zmin, radius), cj = cell_of(px, xmin, radius);
        double a11 = 0, a12 = 0, a22 = 0, b11 = 0, b12 = 0, b21 = 0, b22 = 0;
        std::size_t count = 0;
        for (std::int64_t r = std::max<std::int64_t>(ci - 1, 0); r <= std::min(ci + 1, max_cell); ++r) {
            const std::uint64_t last = key_of(r, std::min(cj + 1, max_cell));
            for (auto e = first_at_or_after(key_of(r, std::max<std::int64_t>(cj - 1, 0))); e != cells.end() && e->key <= last;
                 ++e) {
                if (e->cur == i) continue;
                const double dax = e->ax - px, daz = e->az - pz;
                if (dax * dax + daz * daz > r2) continue;
                const double dbx = e->bx - qx, dbz = e->bz - qz;
                a11 += dax * dax; a12 += dax * daz; a22 += daz * daz;
                b11 += dbx * dax; b12 += dbx * daz; b21 += dbz * dax; b22 += dbz * daz;
                ++count;
            }
        }
        out.neighbours[i] = static_cast<std::int32_t>(count);
        if (count < static_cast<std::size_t>(opt.min_neighbours)) continue;
        // Eigenvalues of the symmetric A = sum dA dA^T: the largest from the half-trace and the
        // half-difference, the smallest as det / largest (accurate when it is tiny).
        const double det_a = a11 * a22 - a12 * a12;
        const double lmax = 0.5 * (a11 + a22) + std::hypot(0.5 * (a11 - a22), a12);
        if (!(lmax > 0) || !(det_a / lmax >= min_eigenvalue_ratio * lmax)) continue;  // collinear
        // F = B A^-1, A^-1 = [a22 -a12; -a12 a11] / det A.
        const double f[4] = {(b11 * a22 - b12 * a12) / det_a, (b12 * a11 - b11 * a12) / det_a,
                             (b21 * a22 - b22 * a12) / det_a, (b22 * a11 - b21 * a12) / det_a};
        if (!(f[0] * f[3] - f[1] * f[2] > 0)) continue;  // inverted or collapsed neighbourhood
        std::copy(f, f + 4, &out.f[4 * i]);
    }
    return out;
}

std::vector<double> incremental_strain(const StateView &ref, const StateView &cur, const StrainOptions &opt) {
    const Gradients g = deformation_gradients(ref, cur, opt);
    std::vector<double> out(cur.n * strain_component_count, nan_v);
    for (std::size_t i = 0; i < cur.n; ++i) {
        double *row = &out[i * strain_component_count];
        row[neighbours] = static_cast<double>(g.neighbours[i]);
        const double *f = &g.f[4 * i];
        if (std::isnan(f[0])) continue;
        const Strain2 s = decompose(f);
        row[max_shear] = s.max_shear;
        row[dilation] = s.dilation;
        row[rotation] = s.rotation;
        row[extension] = s.extension;
        row[shortening] = s.shortening;
    }
    return out;
}

void StrainAccumulator::update(const StateView &cur, const StrainOptions &opt) {
    check_options(opt);
    if (cur.n > 0) check_state(cur, "n_cur", "cur_xy", "current");
    std::size_t common = 0;
    for (std::size_t i = 0; i < cur.n; ++i) common += acc_.count(cur.ids[i]);
    Gradients g;
    if (common > 0) g = deformation_gradients({last_ids_.size(), last_ids_.data(), last_xz_.data()}, cur, opt);
    std::unordered_map<std::uint64_t, Finite> next;
    next.reserve(cur.n);
    for (std::size_t i = 0; i < cur.n; ++i) {
        const auto it = common > 0 ? acc_.find(cur.ids[i]) : acc_.end();
        if (it == acc_.end()) {  // first seen now (deposited since the last state): undeformed from here on
            next[cur.ids[i]] = Finite{};
            continue;
        }
        Finite a = it->second;
        ++a.increments;
        const double *d = &g.f[4 * i];
        if (std::isnan(d[0])) {
            ++a.skipped;  // no increment measurable: counted, and taken as none
        } else {
            // F <- dF F: the increment acts on the configuration reached so far.
            const std::array<double, 4> f = a.f;
            a.f = {d[0] * f[0] + d[1] * f[2], d[0] * f[1] + d[1] * f[3], d[2] * f[0] + d[3] * f[2],
                   d[2] * f[1] + d[3] * f[3]};
        }
        next[cur.ids[i]] = a;
    }
    acc_ = std::move(next);
    last_ids_.assign(cur.ids, cur.ids + cur.n);
    last_xz_.assign(cur.xz, cur.xz + 2 * cur.n);
}

const StrainAccumulator::Finite *StrainAccumulator::find(std::uint64_t id) const {
    const auto it = acc_.find(id);
    return it == acc_.end() ? nullptr : &it->second;
}

StrainAccumulator::Arrays StrainAccumulator::arrays() const {
    Arrays a;
    a.ids = last_ids_;
    a.xz = last_xz_;
    for (std::uint64_t id : last_ids_) {
        const Finite &e = acc_.at(id);
        a.f.insert(a.f.end(), e.f.begin(), e.f.end());
        a.increments.push_back(e.increments);
        a.skipped.push_back(e.skipped);
    }
    return a;
}

void StrainAccumulator::assign(const Arrays &a) {
    const std::size_t n = a.ids.size();
    if (a.xz.size() != 2 * n || a.f.size() != 4 * n || a.increments.size() != n || a.skipped.size() != n)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "cumulative strain state: arrays of inconsistent lengths for ", n, " discs");
    std::unordered_map<std::uint64_t, Finite> acc;
    acc.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        Finite e;
        for (int c = 0; c < 4; ++c) e.f[c] = a.f[4 * i + c];
        e.increments = a.increments[i];
        e.skipped = a.skipped[i];
        if (!acc.emplace(a.ids[i], e).second) fail(SEDEM_ERR_INVALID_ARGUMENT, "cumulative strain state: disc ", a.ids[i], " twice");
    }
    acc_ = std::move(acc);
    last_ids_ = a.ids;
    last_xz_ = a.xz;
}

void check_grid(const Grid &g) {
    if (!std::isfinite(g.x0) || !std::isfinite(g.z0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "grid origin (x0, z0) must be finite, got (", g.x0, ", ", g.z0, ")");
    if (!std::isfinite(g.dx) || !(g.dx > 0) || !std::isfinite(g.dz) || !(g.dz > 0))
        fail(SEDEM_ERR_INVALID_ARGUMENT, "grid spacing dx, dz (m) must be finite and > 0, got (", g.dx, ", ", g.dz, ")");
    if (g.nx == 0 || g.nz == 0)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "grid nx and nz must be >= 1, got ", g.nx, " x ", g.nz);
    if (g.nx > std::numeric_limits<std::size_t>::max() / sizeof(double) / g.nz)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "grid nx x nz = ", g.nx, " x ", g.nz, " is too large");
}

std::size_t grid_cells(const Grid &g) { return g.nx * g.nz; }

std::vector<double> grid_mean(const Grid &g, std::size_t n, const double *xz, const double *values, std::size_t stride) {
    const std::size_t cells = grid_cells(g);
    std::vector<double> sum(cells, 0.0);
    std::vector<std::size_t> count(cells, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const double v = values[k * stride];
        if (!std::isfinite(v)) continue;
        const double fi = std::floor((xz[2 * k] - g.x0) / g.dx), fk = std::floor((xz[2 * k + 1] - g.z0) / g.dz);
        if (!(fi >= 0 && fi < double(g.nx) && fk >= 0 && fk < double(g.nz))) continue;
        const std::size_t c = static_cast<std::size_t>(fk) * g.nx + static_cast<std::size_t>(fi);
        sum[c] += v;
        ++count[c];
    }
    for (std::size_t c = 0; c < cells; ++c) sum[c] = count[c] ? sum[c] / double(count[c]) : nan_v;
    return sum;
}

std::vector<double> strain_grid(const StateView &ref, const StateView &cur, const StrainOptions &opt, int component,
                                const Grid &g) {
    if (component < 0 || component >= strain_component_count)
        fail(SEDEM_ERR_INVALID_ARGUMENT, "component: unknown strain component ", component, " (valid: 0 to ",
             strain_component_count - 1, ")");
    check_grid(g);
    const std::vector<double> per_disc = incremental_strain(ref, cur, opt);
    return grid_mean(g, cur.n, cur.xz, per_disc.data() + component, strain_component_count);
}

}  // namespace sedem::analysis
