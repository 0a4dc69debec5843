// Bonds between discs (the bonds effect; physics/bond.hpp): kept outside the neighbour lists, in
// their own pass at the start of every force evaluation (stepper.hpp), so that bonds neither
// depend on the skin nor cost the pair loop anything.
//
// A bond is keyed by the ids of its two discs (id_a < id_b); the rows of its discs are looked up
// again whenever rows change (rebuild, removal), and each row lists its bonds (row_start,
// row_entry) so that a disc's bond forces are summed in a fixed order whatever thread computed
// them. The bonds are stored in the order of their rows (re-sorted at each rebuild, which sorts
// the rows by cell), so that the pass reads the discs' state nearly in order: in id order it
// read it at random and cost 1.6x as much in a fully bonded Scene A. by_id lists them in
// (id_a, id_b) order, the order queries report and in which a duplicate is found.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "physics/bond.hpp"

namespace sedem {

// One bond that broke (= the fields of sedem_get_bond_breaks).
struct BondBreak {
    std::uint64_t a, b;      // disc ids, a < b
    double time;             // model time of the evaluation it broke at (s)
    double x, y;             // midpoint of the two centres then (m)
    double force;            // the tension or shear force it broke at (N/m)
    double energy;           // elastic energy it held (J/m), released as dissipation
    std::uint8_t mode;       // bond::Mode
    bool operator<(const BondBreak &o) const {
        return time < o.time || (time == o.time && (a < o.a || (a == o.a && b < o.b)));
    }
};

struct BondStore {
    std::vector<std::uint64_t> id_a, id_b;
    // Parameters, one array each (the pass loads them whole vectors at a time).
    std::vector<double> kn, ks, tensile, shear;
    bond::Params params(std::size_t k) const { return {kn[k], ks[k], tensile[k], shear[k]}; }
    std::vector<double> rest;     // equilibrium distance L (m; physics/bond.hpp)
    std::vector<double> us;       // shear displacement (m)
    std::vector<double> created;  // model time the bond was made (s)
    // Written by each pass: state (bond::Mode; a bond that broke stays in the arrays, exerting
    // nothing, until settle), the force on disc a (x, y) and, with rotation, the shear force
    // (its torques are r F_s).
    std::vector<std::uint8_t> state;
    std::vector<double> f, fs;
    // Rows of the two discs, and each row's bonds as 2 k + (0 for a, 1 for b).
    std::vector<std::uint32_t> row_a, row_b, row_start, row_entry;
    // Breaks found by each thread of the current run, not yet settled.
    std::vector<std::vector<BondBreak>> pending;
    std::vector<std::uint32_t> by_id;  // bond indices in (id_a, id_b) order
    double kn_max = 0.0, ks_max = 0.0;  // stiffest bond ever made (the time-step bound keeps it)

    std::size_t size() const { return id_a.size(); }

    // Index of the bond (a, b) (a < b), or size().
    std::size_t find(std::uint64_t a, std::uint64_t b) const {
        std::size_t lo = 0, hi = by_id.size();
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2, k = by_id[mid];
            if (id_a[k] < a || (id_a[k] == a && id_b[k] < b)) lo = mid + 1;
            else hi = mid;
        }
        return lo < by_id.size() && id_a[by_id[lo]] == a && id_b[by_id[lo]] == b ? by_id[lo] : size();
    }

    // by_id for the current storage order.
    void rekey() {
        by_id.resize(size());
        std::iota(by_id.begin(), by_id.end(), 0u);
        std::sort(by_id.begin(), by_id.end(), [this](std::uint32_t p, std::uint32_t q) {
            return id_a[p] < id_a[q] || (id_a[p] == id_a[q] && id_b[p] < id_b[q]);
        });
    }

    // Keep the bonds with keep[k], in order.
    template <class Keep> void compact(const Keep &keep) {
        std::size_t w = 0;
        for (std::size_t k = 0; k < size(); ++k) {
            if (!keep(k)) continue;
            if (w != k) {
                id_a[w] = id_a[k]; id_b[w] = id_b[k]; rest[w] = rest[k]; us[w] = us[k];
                kn[w] = kn[k]; ks[w] = ks[k]; tensile[w] = tensile[k]; shear[w] = shear[k];
                created[w] = created[k];
                state[w] = state[k]; row_a[w] = row_a[k]; row_b[w] = row_b[k];
            }
            ++w;
        }
        resize(w);
        rekey();
    }

    // Store the bonds in the order of their rows (row_a, row_b current): by the lower row, then
    // the higher, stable.
    void order_by_rows() {
        std::vector<std::uint32_t> order(size());
        std::iota(order.begin(), order.end(), 0u);
        auto lo = [this](std::uint32_t k) { return std::min(row_a[k], row_b[k]); };
        auto hi = [this](std::uint32_t k) { return std::max(row_a[k], row_b[k]); };
        std::stable_sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
            return lo(p) < lo(q) || (lo(p) == lo(q) && hi(p) < hi(q));
        });
        auto apply = [&order](auto &v) {
            auto out = v;
            for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
            v.swap(out);
        };
        apply(id_a); apply(id_b); apply(kn); apply(ks); apply(tensile); apply(shear); apply(rest); apply(us); apply(created); apply(state);
        apply(row_a); apply(row_b);
        rekey();
    }

    void push(std::uint64_t a, std::uint64_t b, const bond::Params &p, double L, double time) {
        id_a.push_back(a); id_b.push_back(b); rest.push_back(L); us.push_back(0.0);
        kn.push_back(p.kn); ks.push_back(p.ks); tensile.push_back(p.tensile); shear.push_back(p.shear);
        created.push_back(time);
        state.push_back(bond::intact);
        row_a.push_back(0); row_b.push_back(0);
        kn_max = std::max(kn_max, p.kn);
        ks_max = std::max(ks_max, p.ks);
    }

    // Each row's bonds, for n rows (row_a, row_b current), and the per-pass arrays sized.
    void index(std::size_t n, bool rotation) {
        row_start.assign(n + 1, 0);
        for (std::size_t k = 0; k < size(); ++k) { ++row_start[row_a[k] + 1]; ++row_start[row_b[k] + 1]; }
        for (std::size_t r = 0; r < n; ++r) row_start[r + 1] += row_start[r];
        row_entry.resize(2 * size());
        std::vector<std::uint32_t> fill(row_start.begin(), row_start.end() - 1);
        for (std::size_t k = 0; k < size(); ++k) {
            row_entry[fill[row_a[k]]++] = static_cast<std::uint32_t>(2 * k);
            row_entry[fill[row_b[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
        }
        f.assign(2 * size(), 0.0);
        fs.assign(rotation ? size() : 0, 0.0);
    }

    std::size_t memory_bytes() const {
        std::size_t m = 0;
        auto add = [&m](const auto &v) { m += v.capacity() * sizeof(v[0]); };
        add(id_a); add(id_b); add(kn); add(ks); add(tensile); add(shear); add(rest); add(us); add(created); add(state);
        add(f); add(fs); add(by_id); add(row_a); add(row_b); add(row_start); add(row_entry);
        for (const auto &p : pending) add(p);
        return m;
    }

private:
    void resize(std::size_t n) {
        id_a.resize(n); id_b.resize(n); kn.resize(n); ks.resize(n); tensile.resize(n); shear.resize(n); rest.resize(n); us.resize(n); created.resize(n); state.resize(n);
        row_a.resize(n); row_b.resize(n);
    }
};

}  // namespace sedem
