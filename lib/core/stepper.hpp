// The stepping loop: velocity Verlet, compiled once per effect combination, each in a unit of its
// own (CMake generates one from stepper_effects.cpp.in per combination; stepper_table.cpp lists
// them), so that a combination's loop is the same machine code whatever else the build compiles.
//
// One pass over the discs per step, in fixed blocks of rows (about 2,048, or 1,024 below 16,384
// discs, an even number of them cut at equal estimated cost: PairList; a thread takes whole
// blocks). For each block:
//   1. pair forces   every half-list pair (i < j) of the block's rows, in one branch-free loop
//                    that vectorises: normal spring [+ dashpot], Coulomb-capped tangential spring
//                    [+ torques, dissipation]; written to the sweeping thread's scratch
//   2. row sums      one flat loop over the block's pairs: each adds its force to its row's
//                    accumulator and the reaction (Newton's third law) to its partner's, when the
//                    partner is in the block; x and y move as one 16-byte value
//   3. wall contacts every disc-segment candidate of the block in one branch-free loop that
//                    vectorises (boundaries/wall_contact.hpp), each then added to its row
//   3b. bonds        [bonds effect] each row's bonds, whose forces a pass over all bonds at the
//                    start of the step computed (bond_pass), added in the row's fixed order
//   4. end of step   gravity [+ viscous damping], the closing half-kick v += dt/2 F/m, then the next
//                    step's half-kick and drift v += dt/2 F/m, x += dt v [+ rotation]; vectorised
// Between passes the bodies move and the neighbour list is rebuilt when the displacement since the
// last build may close the skin; the passes from one rebuild to the next share one parallel region
// (run, below).
//
// Why finishing a row in place is safe: nothing in its block reads the row after step 1 (rows only
// read partners j > i, and all of the block's pair forces are computed first), and a row that a
// pair from an earlier block acts on is "late": its force is completed, and it is finished, after
// every block is done, from the forces the row sums kept for those cross-block pairs, by the
// thread that swept its block (each thread sweeps a fixed run of consecutive blocks). Blocks do
// not depend on the thread count and each is swept in order, so every disc's force is summed in
// the same order for any number of threads and the result is bitwise identical.
//
// Velocity-dependent forces (dashpot, viscous damping) use the predicted end-of-step velocity
// v(t+dt/2) + dt/2 F(t)/m, which keeps them second order (the bare half-step velocity lags by
// dt/2 and makes restitution first order in dt). The tangential spring grows by dt times the
// half-step relative tangential velocity, which is exactly the relative displacement of the drift.
#pragma once
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <thread>
#include <utility>

#include <omp.h>

#include "boundaries/wall_contact.hpp"
#include "core/fp_mode.hpp"
#include "core/simulation.hpp"
#include "physics/contact_law.hpp"
#include "physics/rotation.hpp"
#include "physics/viscous_damping.hpp"

namespace sedem {

namespace stepper_detail {
// Two doubles (x, y) moved and summed as one: the row sums scatter a pair's force to two
// accumulators, and one 16-byte load, subtract and store per accumulator halves that work.
// (A GCC/Clang vector extension; it compiles to SSE2 or NEON, or to scalar code elsewhere.)
typedef double vec2 __attribute__((vector_size(16)));

// How the threads of one parallel region share a pass's blocks and hand the pass over without a
// barrier between their blocks and their late rows (pass_share). Each thread owns a fixed run of
// blocks, sweeps it from the top down and finishes its late rows; a thread whose run is used up
// takes the bottom blocks of another's run that nobody has started (a thread that is slower for a
// while would otherwise leave the other idle: on a Zen 3 VM's 2 threads the second spent 13-16% of
// Scene A waiting for the first's blocks, which hold the same work; docs/performance.md). Whoever
// sweeps a block marks it done with the pass's number; a thread waits for the marks of every
// block before the end of its run before finishing its late rows (only those blocks' pairs reach
// them), and the last thread past the blocks runs the serial work between passes. Any thread may
// sweep any block: a block's sums do not depend on who sweeps it. One per region, so the marks
// and the count start from zero with the region's team.
struct PassSync {
    struct alignas(64) Mark {
        std::atomic<std::uint64_t> value{0};
    };
    std::unique_ptr<Mark[]> block_done;  // per block: the number of the pass that last swept it
    // Per pass parity and thread: the blocks of its run nobody has claimed yet, lo | hi << 32.
    // Passes alternate between two sets, so a thread can reset its run for the pass after next
    // while the others still claim from this pass's (the caller's barrier ends every pass).
    std::unique_ptr<Mark[]> unclaimed;
    std::size_t threads;
    alignas(64) std::atomic<std::uint32_t> finished{0};  // threads past the blocks, over all passes
    std::atomic<std::uint64_t> taken{0};                 // blocks taken from another's run

    // Thread t's run of blocks among nt threads: [run_lo, run_hi).
    static std::int64_t run_lo(std::int64_t blocks, std::int64_t t, std::int64_t nt) { return blocks * t / nt; }
    // Thread t's whole run, unclaimed, for pass `pass`.
    void reset(std::uint64_t pass, std::int64_t t, std::int64_t nt, std::int64_t blocks) {
        const std::uint64_t lo = static_cast<std::uint64_t>(run_lo(blocks, t, nt));
        const std::uint64_t hi = static_cast<std::uint64_t>(run_lo(blocks, t + 1, nt));
        unclaimed[(pass & 1) * threads + static_cast<std::size_t>(t)].value.store(lo | hi << 32, std::memory_order_relaxed);
    }
    // The next block of thread u's run for pass `pass`, from the top if its owner asks, else
    // from the bottom; -1 when none is left.
    std::int64_t claim(std::uint64_t pass, std::int64_t u, bool owner) {
        std::atomic<std::uint64_t> &w = unclaimed[(pass & 1) * threads + static_cast<std::size_t>(u)].value;
        std::uint64_t v = w.load(std::memory_order_relaxed);
        for (;;) {
            const std::uint64_t lo = v & 0xffffffffu, hi = v >> 32;
            if (lo >= hi) return -1;
            const std::uint64_t next = owner ? lo | (hi - 1) << 32 : (lo + 1) | hi << 32;
            if (w.compare_exchange_weak(v, next, std::memory_order_acquire, std::memory_order_relaxed))
                return static_cast<std::int64_t>(owner ? hi - 1 : lo);
        }
    }
    // A spinning thread's pause; on a machine with more threads than cores it yields its core to
    // the thread it waits for.
    static void relax(unsigned spins) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
        if (spins >= (1u << 12)) std::this_thread::yield();
    }
    PassSync(int team, std::int64_t blocks)
        : block_done(new Mark[static_cast<std::size_t>(std::max<std::int64_t>(blocks, 1))]),
          unclaimed(new Mark[2 * static_cast<std::size_t>(std::max(team, 1))]),
          threads(static_cast<std::size_t>(std::max(team, 1))) {}
};
}  // namespace stepper_detail

template <std::uint32_t Mask> struct Simulation::Stepper {
    using E = Effects<Mask>;
    using Law = ContactLaw<E>;
    static_assert(Law::history_size == contact_history_size(Mask), "contact_history_size disagrees with the law");
    using PassSync = stepper_detail::PassSync;
    using vec2 = stepper_detail::vec2;

    // Where a block's pair terms sit in the thread's scratch, for a block of np pairs: forces
    // (x, y side by side), then [torques on i, torques on j] (rotation), then [dissipation]
    // (energy). The one definition of the layout that pair_block writes and the row sums read.
    struct BlockTerms {
        double *f, *ti, *tj, *diss;
    };
    static BlockTerms block_terms(double *scratch, std::size_t np) {
        double *ti = scratch + 2 * np;
        return {scratch, ti, ti + np, scratch + (E::rotation ? 4 : 2) * np};
    }

    struct Reach {  // what a drift found: the largest squared displacement since the build, escapes
        double d2max = 0.0;
        int out = 0;
    };

    // Phase 1 of a block: the force of every pair k in [k0, k1), written to the thread's scratch at
    // k - k0 (force on i from j, torques on i and j, dissipation; layout in PairList::scratch),
    // from positions and velocities no row of the block has changed yet. Branch-free so that it
    // vectorises (gathers of the discs' state): a pair that does not touch computes the same
    // arithmetic and is masked to zero.
    template <bool OneMaterial>
    static void pair_block(Simulation &s, std::size_t k0, std::size_t k1, double dt_incr, BlockTerms out) {
        const ParticleStore &p = s.p_;
        PairList &pl = s.pairs_;
        const double *__restrict x = p.x.data(), *__restrict y = p.y.data();
        const double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data();
        const double *__restrict f_x = p.fx.data(), *__restrict f_y = p.fy.data();
        const double *__restrict rad = p.radius.data(), *__restrict im = p.inv_mass.data();
        const double *__restrict omega = p.omega.data();
        const std::int32_t *__restrict mat = p.material.data();
        const std::uint32_t *__restrict pi = pl.i.data(), *__restrict pj = pl.j.data();
        const double *__restrict rim_coef = s.table_.rim_coef.data();
        const double one_rim = rim_coef[0];
        double *__restrict hist = pl.hist.data();
        const std::size_t nhist = pl.size();  // the stride of its slots
        double *__restrict pf = out.f, *__restrict pti = out.ti, *__restrict ptj = out.tj, *__restrict pdiss = out.diss;
        const ContactParams *table = s.table_.pair.data();
        const int nmat = s.table_.n;
        const ContactParams one = table[0];
        const double h = 0.5 * dt_incr;
#pragma omp simd
        for (std::size_t k = k0; k < k1; ++k) {
            const std::uint32_t i = pi[k], j = pj[k];
            const double dx = x[j] - x[i], dy = y[j] - y[i];
            const double R = rad[i] + rad[j];
            // The fused multiply-adds are written out (mul_add): this file is compiled without
            // implicit contraction (CMakeLists.txt), so every copy of the loop rounds alike.
            const double d2 = mul_add(dx, dx, dy * dy);
            const bool touch = d2 < R * R;
            const double d = std::sqrt(d2);
            const bool apart = d > 0.0;  // coincident centres: normal along +x
            const double inv = apart ? 1.0 / d : 0.0;
            const double nx = apart ? dx * inv : 1.0, ny = apart ? dy * inv : 0.0;
            const double delta = R - d;
            double kn = one.kn, ks = one.ks, mu = one.mu, zeta = one.zeta, inv_ks = one.inv_ks;
            if constexpr (!OneMaterial) {
                const ContactParams &cp = table[mat[i] * nmat + mat[j]];
                kn = cp.kn; ks = cp.ks; mu = cp.mu; zeta = cp.zeta; inv_ks = cp.inv_ks;
            }
            const double dvx = vx[j] - vx[i], dvy = vy[j] - vy[i];
            double vn = 0.0;
            if constexpr (E::dashpot) {
                const double pvx = mul_add(h, mul_add(f_x[j], im[j], -f_x[i] * im[i]), dvx);
                const double pvy = mul_add(h, mul_add(f_y[j], im[j], -f_y[i] * im[i]), dvy);
                vn = mul_add(pvx, nx, pvy * ny);
            }
            const double tx = -ny, ty = nx;
            double vt = mul_add(dvx, tx, dvy * ty);
            double ai = 0.0, aj = 0.0;
            if constexpr (E::rotation) {
                rotation::lever_arms(rad[i], rad[j], delta, ai, aj);
                vt -= omega[i] * ai + omega[j] * aj;
            }
            typename Law::Rolling rl{};
            if constexpr (E::rolling) {
                double mu_r = one.mu_r, eta_r = one.eta_r, root_kn = one.root_kn;
                if constexpr (!OneMaterial) {
                    const ContactParams &cp = table[mat[i] * nmat + mat[j]];
                    mu_r = cp.mu_r; eta_r = cp.eta_r; root_kn = cp.root_kn;
                }
                // The rolling radius and inertia as physics/rolling_resistance.hpp defines them for
                // a pair, from what the loop holds (no division or root of their own).
                double ci = one_rim, cj = one_rim;
                if constexpr (!OneMaterial) { ci = rim_coef[mat[i]]; cj = rim_coef[mat[j]]; }
                const double ri = rad[i] * rad[i] * ci, rj = rad[j] * rad[j] * cj;
                rl = {omega[i] - omega[j], rad[i] * rad[j] * inv, (ri < rj ? ri : rj) * rolling_resistance::half_root,
                      mu_r, eta_r, root_kn};
            }
            double fn, ft, diss, mr = 0.0;
            Law::evaluate(touch, delta, vn, vt * dt_incr, kn, ks, inv_ks, mu, zeta,
                          E::dashpot ? 1.0 / (im[i] + im[j]) : 0.0, dt_incr, hist + k, nhist, fn, ft, diss,
                          rl, &mr);
            const std::size_t m = k - k0;  // the pair's place in the scratch
            pf[2 * m] = mul_add(ft, tx, -fn * nx);
            pf[2 * m + 1] = mul_add(ft, ty, -fn * ny);
            if constexpr (E::rolling) { pti[m] = mul_add(ai, ft, mr); ptj[m] = mul_add(aj, ft, -mr); }
            else if constexpr (E::rotation) { pti[m] = ai * ft; ptj[m] = aj * ft; }
            if constexpr (E::energy) pdiss[m] = diss;
        }
    }

    // Where a block's wall-candidate terms sit in the thread's scratch (the pairs' space, free once
    // the row sums have read it), for nw candidates: forces (x, y side by side), [torques],
    // [dissipation].
    struct WallTerms {
        double *f, *t, *diss;
    };
    static WallTerms wall_terms(double *scratch, std::size_t nw) {
        return {scratch, scratch + 2 * nw, scratch + (E::rotation ? 3 : 2) * nw};
    }

    // Phase 3 of a block: the force of every disc-segment candidate w in [w0, w1) on its disc,
    // written to the scratch at w - w0, with the candidates' spring histories and sides updated.
    // Branch-free like pair_block (boundaries/wall_contact.hpp), so that it vectorises: whether a
    // disc touches a wall is as unpredictable as whether it touches a disc. In Exp 1 the scalar
    // loop with its branches took 21-23 ns a candidate (five pairs), this one 13-18 ns
    // (docs/performance.md).
    template <bool OneMaterial>
    static void wall_block(Simulation &s, std::size_t w0, std::size_t w1, double dt_incr, WallTerms out) {
        const ParticleStore &p = s.p_;
        WallList &wl = s.walls_;
        const Segments &sg = s.segments_;
        const double *__restrict x = p.x.data(), *__restrict y = p.y.data();
        const double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data();
        const double *__restrict f_x = p.fx.data(), *__restrict f_y = p.fy.data();
        const double *__restrict rad = p.radius.data(), *__restrict im = p.inv_mass.data();
        const double *__restrict mass = p.mass.data(), *__restrict omega = p.omega.data();
        const std::int32_t *__restrict mat = p.material.data();
        const double *__restrict rim_coef = s.table_.rim_coef.data();
        const double one_rim = rim_coef[0];
        const double *__restrict sax = sg.ax.data(), *__restrict say = sg.ay.data();
        const double *__restrict sbx = sg.bx.data(), *__restrict sby = sg.by.data();
        const double *__restrict shas_prev = sg.has_prev.data(), *__restrict shas_next = sg.has_next.data();
        const double *__restrict sinv_len2 = sg.inv_len2.data(), *__restrict sinv_len = sg.inv_len.data();
        const double *__restrict srad = sg.radius.data();
        const std::uint32_t *__restrict spred = sg.pred.data();
        const std::int32_t *__restrict sbody = sg.body.data();
        const BodyArrays &ba = s.body_arrays_;
        const double *__restrict bfric = ba.friction.data(), *__restrict brfric = ba.rolling_friction.data();
        const double *__restrict bvx = ba.vx.data(), *__restrict bvy = ba.vy.data();
        const double *__restrict bomega = ba.omega.data(), *__restrict bpx = ba.pivot_x.data(), *__restrict bpy = ba.pivot_y.data();
        const std::uint32_t *__restrict wrow = wl.row.data(), *__restrict wseg = wl.segment.data();
        double *__restrict whist = wl.hist.data();
        const std::size_t nwhist = wl.size();
        std::int32_t *__restrict wside = wl.side.data();
        double *__restrict pf = out.f, *__restrict pt = out.t, *__restrict pdiss = out.diss;
        const ContactParams *table = s.table_.pair.data();
        const int nmat = s.table_.n;
        const ContactParams one = table[0];
        const double h = 0.5 * dt_incr;
#pragma omp simd
        for (std::size_t w = w0; w < w1; ++w) {
            const std::uint32_t i = wrow[w], sgi = wseg[w];
            const std::uint32_t q = spred[sgi];
            double nx, ny, overlap, cx, cy, arm, side;  // scalars, not a WallGeometry: wall_contact's note
            double touched;
            wall_contact(sax[sgi], say[sgi], sbx[sgi], sby[sgi], sinv_len2[sgi], sinv_len[sgi], shas_prev[sgi],
                         shas_next[sgi], sax[q], say[q], sbx[q], sby[q], sinv_len2[q], srad[sgi], x[i], y[i], rad[i], wside[w], nx, ny,
                         overlap, cx, cy, arm, side, touched);
            const bool touch = touched > 0.0;
            // A disc's own material against a wall: the table's diagonal, whose damping ratio (the
            // mean of two equal ratios) is the material's exactly.
            double kn = one.kn, ks = one.ks, zeta = one.zeta, inv_ks = one.inv_ks;
            if constexpr (!OneMaterial) {
                const ContactParams &cp = table[static_cast<std::ptrdiff_t>(mat[i]) * nmat + mat[i]];
                kn = cp.kn; ks = cp.ks; zeta = cp.zeta; inv_ks = cp.inv_ks;
            }
            const std::int32_t b = sbody[sgi];
            double wvx = 0.0, wvy = 0.0;
            if constexpr (E::motion) {
                wvx = bvx[b] - bomega[b] * (cy - bpy[b]);
                wvy = bvy[b] + bomega[b] * (cx - bpx[b]);
            }
            const double dvx = vx[i] - wvx, dvy = vy[i] - wvy;
            double vn = 0.0;
            if constexpr (E::dashpot) {
                // Predicted end-of-step velocity for the velocity-dependent forces (see top).
                const double pvx = mul_add(h * f_x[i], im[i], vx[i]), pvy = mul_add(h * f_y[i], im[i], vy[i]);
                vn = mul_add(pvx - wvx, nx, (pvy - wvy) * ny);
            }
            const double tx = -ny, ty = nx;
            double vt = mul_add(dvx, tx, dvy * ty);
            if constexpr (E::rotation) vt -= arm * omega[i];
            // The wall is the contact's a, the disc its b; the wall's friction and rolling friction
            // are its body's, its rotation rate its body's (0 when bodies do not move).
            typename Law::Rolling rl{};
            if constexpr (E::rolling) {
                double eta_r = one.eta_r, root_kn = one.root_kn;
                if constexpr (!OneMaterial) {
                    const ContactParams &cp = table[static_cast<std::ptrdiff_t>(mat[i]) * nmat + mat[i]];
                    eta_r = cp.eta_r; root_kn = cp.root_kn;
                }
                const double wa = E::motion ? bomega[b] : 0.0;
                const double ci = OneMaterial ? one_rim : rim_coef[mat[i]];
                rl = {wa - omega[i], rad[i], rad[i] * rad[i] * ci, brfric[b], eta_r, root_kn};
            }
            double fn, ft, diss, mr = 0.0;
            Law::evaluate(touch, overlap, vn, vt * dt_incr, kn, ks, inv_ks, bfric[b], zeta, E::dashpot ? mass[i] : 0.0,
                          dt_incr, whist + w, nwhist, fn, ft, diss, rl, &mr);
            wside[w] = static_cast<std::int32_t>(touch ? side : 0.0);
            const std::size_t m = w - w0;
            pf[2 * m] = mul_add(fn, nx, -ft * tx);
            pf[2 * m + 1] = mul_add(fn, ny, -ft * ty);
            if constexpr (E::rolling) pt[m] = mul_add(arm, ft, -mr);
            else if constexpr (E::rotation) pt[m] = arm * ft;
            if constexpr (E::energy) pdiss[m] = diss;
        }
    }

    // Step 4 for a run of `count` rows: the rows from, from + 1, ... of a block, or with Indexed
    // the rows rows[0], rows[1], ... (the late rows, scattered through their blocks): viscous
    // damping and gravity, then the end of the step (see pass). acc and acc_t hold the a-th row's
    // collected force at acc[2a], acc[2a + 1] and torque at acc_t[a]; they are zeroed. With
    // Masked, the rows whose late[a] is not 0 are left alone (their state is not written; they
    // are finished after every block): a block's late rows then cost a masked lane each instead
    // of splitting the vectorised loop into a short run with its own remainder at every late
    // row. Its own function with __restrict arrays, so that the loop vectorises (with Indexed,
    // by gathers and scatters: a late row finished alone cost 28 ns in Exp 1).
    template <bool Drift, bool Masked, bool Indexed>
    static void finish_run(Simulation &s, std::size_t from, std::size_t count, const std::uint32_t *__restrict rows,
                           double *__restrict acc, double *__restrict acc_t, const double *__restrict late,
                           double dt_incr, double kick, double dt, double &d2max, double &escaped) {
        ParticleStore &p = s.p_;
        double *__restrict x = p.x.data(), *__restrict y = p.y.data();
        double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data();
        double *__restrict f_x = p.fx.data(), *__restrict f_y = p.fy.data();
        const double *__restrict im = p.inv_mass.data(), *__restrict mass = p.mass.data();
        const double *__restrict xb = p.x_built.data(), *__restrict yb = p.y_built.data();
        double *__restrict omega = p.omega.data(), *__restrict angle = p.angle.data();
        double *__restrict torque = p.torque.data();
        const double *__restrict inv_inertia = p.inv_inertia.data();
        double *__restrict disc_diss = p.dissipated.data();
        const double gx = s.opt_.gravity[0], gy = s.opt_.gravity[1], nu = s.opt_.viscous_damping;
        const double h = 0.5 * dt_incr, hd = 0.5 * dt;
        const double xmin = s.opt_.domain_min[0], ymin = s.opt_.domain_min[1];
        const double xmax = s.opt_.domain_max[0], ymax = s.opt_.domain_max[1];
        double d2m = d2max, esc = escaped;
        // A 64-bit index: with a 32-bit one the compiler must allow for wrap-around and emits
        // gathers and scatters instead of contiguous loads and stores.
#pragma omp simd reduction(max : d2m) reduction(min : esc)
        for (std::size_t a = 0; a < count; ++a) {
            const std::size_t i = Indexed ? static_cast<std::size_t>(rows[a]) : from + a;
            const bool finish = !Masked || late[a] == 0.0;
            double fx = acc[2 * a], fy = acc[2 * a + 1];
            acc[2 * a] = 0.0;
            acc[2 * a + 1] = 0.0;
            const double imi = im[i];
            if constexpr (E::viscous) {
                const double pvx = mul_add(h * f_x[i], imi, vx[i]), pvy = mul_add(h * f_y[i], imi, vy[i]);
                fx += viscous_damping::force(nu, pvx);
                fy += viscous_damping::force(nu, pvy);
                if constexpr (E::energy) {
                    if (finish) disc_diss[i] += nu * (pvx * pvx + pvy * pvy) * dt_incr;
                }
            }
            fx = mul_add(mass[i], gx, fx);
            fy = mul_add(mass[i], gy, fy);
            if (finish) {
                f_x[i] = fx;
                f_y[i] = fy;
            }
            const double ax = fx * imi, ay = fy * imi;
            double vxi = mul_add(kick, ax, vx[i]), vyi = mul_add(kick, ay, vy[i]);
            if constexpr (E::rotation) {
                const double tq = acc_t[a];
                acc_t[a] = 0.0;
                double om = mul_add(kick * tq, inv_inertia[i], omega[i]);
                if (finish) torque[i] = tq;
                if constexpr (Drift) {
                    om = mul_add(hd * tq, inv_inertia[i], om);
                    if (finish) angle[i] = mul_add(dt, om, angle[i]);
                }
                if (finish) omega[i] = om;
            }
            if constexpr (Drift) {
                vxi = mul_add(hd, ax, vxi);
                vyi = mul_add(hd, ay, vyi);
                const double xi = mul_add(dt, vxi, x[i]), yi = mul_add(dt, vyi, y[i]);
                if (finish) {
                    x[i] = xi;
                    y[i] = yi;
                }
                const double ddx = xi - xb[i], ddy = yi - yb[i];
                double d2 = mul_add(ddx, ddx, ddy * ddy);  // as in drift()
                // NaN fails every comparison and so counts as outside.
                const bool inside = (xi >= xmin) & (xi <= xmax) & (yi >= ymin) & (yi <= ymax);
                d2 = inside ? d2 : -1.0;
                d2 = finish ? d2 : 0.0;
                d2m = d2 > d2m ? d2 : d2m;
                esc = d2 < esc ? d2 : esc;
            }
            if (finish) {
                vx[i] = vxi;
                vy[i] = vyi;
            }
        }
        d2max = d2m;
        escaped = esc;
    }

    // The bonds' forces of the current positions (physics/bond.hpp), each thread of the region
    // taking a fixed share of the bonds, then a barrier that makes every force visible to the
    // blocks, which add each row's bonds in its fixed order (pass_share). Branch-free so that it
    // vectorises like the pair loop; a bond that breaks exerts nothing from this evaluation on,
    // and the rare breaks are recorded afterwards by a scalar scan of the share that found them.
    static void bond_pass(Simulation &s, double dt_incr) {
        BondStore &bs = s.bonds_;
        const ParticleStore &p = s.p_;
        const std::int64_t nb = static_cast<std::int64_t>(bs.size());
        const std::int64_t nt = omp_get_num_threads(), t = omp_get_thread_num();
        const std::size_t k0 = static_cast<std::size_t>(nb * t / nt), k1 = static_cast<std::size_t>(nb * (t + 1) / nt);
        const double *__restrict x = p.x.data(), *__restrict y = p.y.data();
        const double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data();
        const double *__restrict rad = p.radius.data(), *__restrict omega = p.omega.data();
        const std::uint32_t *__restrict ra = bs.row_a.data(), *__restrict rb = bs.row_b.data();
        double *__restrict rest = bs.rest.data(), *__restrict kn = bs.kn.data(), *__restrict ks = bs.ks.data();
        double *__restrict tensile = bs.tensile.data(), *__restrict strength = bs.shear.data();
        double *__restrict us = bs.us.data(), *__restrict f = bs.f.data(), *__restrict fsh = bs.fs.data();
        int found = 0;
        // A bond broken earlier in the run has no stiffness and infinite strengths (settle
        // removes it): it exerts nothing and never breaks again, with no test of its state here.
#pragma omp simd reduction(+ : found)
        for (std::size_t k = k0; k < k1; ++k) {
            const std::uint32_t i = ra[k], j = rb[k];
            const double dx = x[j] - x[i], dy = y[j] - y[i];
            const double d = std::sqrt(mul_add(dx, dx, dy * dy));
            const double inv = 1.0 / (d > 0.0 ? d : 1.0);  // coincident centres: no normal force
            const double nx = dx * inv, ny = dy * inv;
            const double tx = -ny, ty = nx;
            double vt = mul_add(vx[j] - vx[i], tx, (vy[j] - vy[i]) * ty);
            if constexpr (E::rotation) vt -= mul_add(omega[i], rad[i], omega[j] * rad[j]);
            const double u = mul_add(vt, dt_incr, us[k]);
            us[k] = u;
            const double stretch = d - rest[k];
            const double tension = stretch > 0.0 ? kn[k] * stretch : 0.0, shear = ks[k] * u;
            const bool holds = (tension < tensile[k]) & (std::fabs(shear) < strength[k]);
            const double fn = holds ? tension : 0.0, fs = holds ? shear : 0.0;
            f[2 * k] = mul_add(fn, nx, fs * tx);
            f[2 * k + 1] = mul_add(fn, ny, fs * ty);
            if constexpr (E::rotation) fsh[k] = fs;
            found += holds ? 0 : 1;
        }
        if (found > 0) {
            std::vector<BondBreak> &rec = bs.pending[static_cast<std::size_t>(t)];
            for (std::size_t k = k0; k < k1; ++k) {
                const std::uint32_t i = ra[k], j = rb[k];
                const double dx = x[j] - x[i], dy = y[j] - y[i];
                const double d = std::sqrt(mul_add(dx, dx, dy * dy));
                const double stretch = d - rest[k];
                const double tension = stretch > 0.0 ? kn[k] * stretch : 0.0, shear = ks[k] * us[k];
                const bool by_tension = !(tension < tensile[k]), by_shear = !(std::fabs(shear) < strength[k]);
                if (!by_tension && !by_shear) continue;
                const bond::Mode m = by_tension ? bond::tension : bond::shear;
                bs.state[k] = m;
                rec.push_back({bs.id_a[k], bs.id_b[k], s.time_, 0.5 * (x[i] + x[j]), 0.5 * (y[i] + y[j]),
                               by_tension ? tension : shear, bond::energy(d, rest[k], us[k], bs.params(k)),
                               static_cast<std::uint8_t>(m)});
                kn[k] = ks[k] = 0.0;
                tensile[k] = strength[k] = INFINITY;
            }
        }
#pragma omp barrier
    }

    // The pass's blocks (none before the first build).
    static std::int64_t block_count(const Simulation &s) {
        return s.pairs_.block_late.empty() ? 0 : static_cast<std::int64_t>(s.pairs_.block_start.size()) - 1;
    }
    // Every thread of a region, before its first pass (numbered `pass`), then a barrier: the
    // thread's own run of blocks to claim from (PassSync; each later pass resets the next).
    static void start_region(const Simulation &s, PassSync &sync, std::uint64_t pass) {
        sync.reset(pass, omp_get_thread_num(), omp_get_num_threads(), block_count(s));
    }

    // One force evaluation of the current positions, then for every disc
    //   v += kick F/m                         (the end of the current step)
    //   if Drift: v += dt/2 F/m, x += dt v    (the start of the next one)
    // dt_incr: time over which the tangential springs accumulate (0 re-evaluates the same state).
    //
    // pass_share is one thread's part of a pass, called by every thread of a parallel region
    // (the bodies' pose, body_arrays_, already set for it, and its runs of blocks by
    // start_region or the pass before). The last thread past the blocks calls between() (the
    // serial work before the next step: nothing after that point reads the bodies) while the
    // others finish their late rows (sync, pass_number: PassSync); the caller's barrier ends the
    // pass. d2max and out collect what the thread's drifts found.
    template <bool Drift, class Between>
    static void pass_share(Simulation &s, double dt_incr, double kick, double dt, double &d2max, int &out,
                           PassSync &sync, std::uint64_t pass_number, Between &&between) {
        ParticleStore &p = s.p_;
        PairList &pl = s.pairs_;
        const WallList &wl = s.walls_;
        const int nmat = s.table_.n;
        double *__restrict disc_diss = p.dissipated.data();

        const std::uint32_t *__restrict start = pl.start.data(), *__restrict pj = pl.j.data();
        const std::uint32_t *__restrict pi = pl.i.data();

        double *__restrict late_acc = pl.late_acc.data(), *__restrict late_acc_t = pl.late_acc_t.data();
        vec2 *__restrict late_acc2 = reinterpret_cast<vec2 *>(late_acc);
        vec2 *__restrict cross2 = reinterpret_cast<vec2 *>(pl.cross_f.data());
        double *__restrict cross_tj = pl.cross_tj.data();
        const std::uint32_t *__restrict block_cross = pl.block_cross.data();
        const std::uint32_t *late_rows = pl.late_rows.data(), *late_start = pl.late_start.data();
        const std::uint32_t *late_pair = pl.late_pair.data(), *block_late = pl.block_late.data();

        const std::uint32_t *__restrict wstart = wl.start.data(), *__restrict wrow = wl.row.data();

        const std::uint32_t *__restrict block_start = pl.block_start.data();
        const std::int64_t nblocks = block_count(s);
        const std::size_t max_rows = pl.max_block_rows;
        const bool bonded = E::bonds && s.bonds_.size() > 0;
        if constexpr (E::bonds)
            if (bonded) bond_pass(s, dt_incr);  // ends in a barrier
        {
            // This thread's slice of the scratch: the block's pair forces, then its accumulators.
            double *const scratch = pl.scratch.data() + pl.scratch_stride * static_cast<std::size_t>(omp_get_thread_num());
            // The block's accumulators: row i's at acc[2(i - r0)], acc_t[i - r0].
            double *__restrict acc = scratch + pl.scratch_acc;
            double *__restrict acc_t = E::rotation ? acc + 2 * max_rows : nullptr;
            // The block's late-row mask (1.0 for a late row), after the accumulators; zero between blocks.
            double *__restrict late_mask = acc + (E::rotation ? 3 : 2) * max_rows;
            vec2 *__restrict acc2 = reinterpret_cast<vec2 *>(acc);
            // A thread owns a fixed run of blocks [b_lo, b_hi), and it finishes their late rows
            // (below): a late row finished by another thread would move its cache lines to that
            // core and back every pass (in Exp 1 that made the second thread's first block 19%
            // dearer than on one thread). It sweeps them last first: any order gives the same sums
            // (a block reads only its own rows and late rows of later blocks, which wait for the
            // end), and this one reads the next thread's late rows at the start of the pass and
            // writes its own first block, whose lines the previous thread reads, at the end,
            // rather than both threads at the same lines at the same time (Exp 1 on 2 threads:
            // the second thread's first block 30% dearer than its others in order, 19% so). Once
            // its run is used up it takes other runs' bottom blocks (PassSync).
            const std::int64_t nt = omp_get_num_threads(), t = omp_get_thread_num();
            const std::int64_t b_lo = PassSync::run_lo(nblocks, t, nt), b_hi = PassSync::run_lo(nblocks, t + 1, nt);
            sync.reset(pass_number + 1, t, nt, nblocks);  // for the next pass (see PassSync)
            std::int64_t victim = 0;  // offset of the run taken from, 0 = its own
            for (;;) {
                std::int64_t b = -1;
                for (; victim < nt && b < 0; victim += b < 0 ? 1 : 0)
                    b = sync.claim(pass_number, (t + victim) % nt, victim == 0);
                if (b < 0) break;
                if (victim > 0) sync.taken.fetch_add(1, std::memory_order_relaxed);
                const std::uint32_t r0 = block_start[b], r1 = block_start[b + 1];
                // 1. Every pair force of the block (vectorised).
                const std::size_t k0 = start[r0], k1 = start[r1], np = k1 - k0;
                const BlockTerms terms = block_terms(scratch, np);
                if (nmat == 1) pair_block<true>(s, k0, k1, dt_incr, terms);
                else pair_block<false>(s, k0, k1, dt_incr, terms);
                // 2. Row sums and reactions, in one flat loop over the block's pairs: a pair adds
                //    its force to its row and its reaction to its partner if the partner is in
                //    this block; else the partner is late and the force is kept for it (below). A
                //    loop per row would mispredict at the end of every row. (A branch-free form,
                //    the reaction of a cross-block pair into a sink row, was no faster in Exp 1.)
                {
                    const vec2 *__restrict f2 = reinterpret_cast<const vec2 *>(terms.f);
                    const double *__restrict bti = terms.ti, *__restrict btj = terms.tj, *__restrict bdiss = terms.diss;
                    std::uint32_t c = block_cross[b];
                    for (std::size_t m = 0; m < np; ++m) {
                        const std::size_t k = k0 + m;
                        const std::uint32_t i = pi[k] - r0, j = pj[k] - r0;  // places in the block
                        const vec2 f = f2[m];
                        acc2[i] += f;
                        if constexpr (E::rotation) acc_t[i] += bti[m];
                        if constexpr (E::energy) disc_diss[pi[k]] += bdiss[m];
                        if (j < r1 - r0) {
                            acc2[j] -= f;
                            if constexpr (E::rotation) acc_t[j] += btj[m];
                        } else {
                            cross2[c] = f;
                            if constexpr (E::rotation) cross_tj[c] = btj[m];
                            ++c;
                        }
                    }
                }
                // 3. Disc-segment contacts of the block's rows: every candidate's force (vectorised),
                //    then added to its row.
                {
                    const std::size_t w0 = wstart[r0], w1 = wstart[r1];
                    if (w1 > w0) {
                        const WallTerms wt = wall_terms(scratch, w1 - w0);
                        if (nmat == 1) wall_block<true>(s, w0, w1, dt_incr, wt);
                        else wall_block<false>(s, w0, w1, dt_incr, wt);
                        const vec2 *__restrict wf2 = reinterpret_cast<const vec2 *>(wt.f);
                        for (std::size_t w = w0; w < w1; ++w) {
                            const std::uint32_t i = wrow[w];
                            acc2[i - r0] += wf2[w - w0];
                            if constexpr (E::rotation) acc_t[i - r0] += wt.t[w - w0];
                            if constexpr (E::energy) disc_diss[i] += wt.diss[w - w0];
                        }
                    }
                }
                // 3b. Bond forces of the block's rows, each row's bonds in their fixed order (an
                //     entry 2 k + end: + the bond's force on its first disc, - on its second).
                if constexpr (E::bonds) {
                    if (bonded) {
                        const std::uint32_t *__restrict bstart = s.bonds_.row_start.data(), *__restrict bent = s.bonds_.row_entry.data();
                        const vec2 *__restrict bf2 = reinterpret_cast<const vec2 *>(s.bonds_.f.data());
                        const double *__restrict bfs = s.bonds_.fs.data(), *__restrict brad = s.p_.radius.data();
                        for (std::uint32_t r = r0; r < r1; ++r) {
                            vec2 sum = acc2[r - r0];
                            double tq = 0.0;
                            for (std::uint32_t e = bstart[r]; e < bstart[r + 1]; ++e) {
                                const std::uint32_t c = bent[e];
                                sum += (1.0 - 2.0 * static_cast<double>(c & 1u)) * bf2[c >> 1];
                                if constexpr (E::rotation) tq += bfs[c >> 1];
                            }
                            acc2[r - r0] = sum;
                            if constexpr (E::rotation) acc_t[r - r0] = mul_add(brad[r], tq, acc_t[r - r0]);
                        }
                    }
                }
                // 4. Body forces and the end of the step, vectorised over the block's rows. A late row
                //    is masked: its force so far moves to late_acc, to be completed and finished
                //    after every block is done.
                double d2m = 0.0, escaped = 0.0;
                const std::uint32_t *lr = late_rows + block_late[b], *le = late_rows + block_late[b + 1];
                if (lr == le) {
                    finish_run<Drift, false, false>(s, r0, r1 - r0, nullptr, acc, acc_t, nullptr, dt_incr, kick, dt, d2m,
                                                    escaped);
                } else {
                    for (const std::uint32_t *q = lr; q != le; ++q) {
                        const std::size_t m = static_cast<std::size_t>(q - late_rows), a = *q - r0;
                        late_acc2[m] = acc2[a];
                        acc2[a] = vec2{0.0, 0.0};
                        if constexpr (E::rotation) {
                            late_acc_t[m] = acc_t[a];
                            acc_t[a] = 0.0;
                        }
                        late_mask[a] = 1.0;
                    }
                    finish_run<Drift, true, false>(s, r0, r1 - r0, nullptr, acc, acc_t, late_mask, dt_incr, kick, dt, d2m,
                                                   escaped);
                    for (const std::uint32_t *q = lr; q != le; ++q) late_mask[*q - r0] = 0.0;
                }
                d2max = d2m > d2max ? d2m : d2max;
                out |= escaped < 0.0;
                sync.block_done[b].value.store(pass_number, std::memory_order_release);
            }
            // Late rows of this thread's run: add the forces of pairs from earlier blocks (kept as
            // the force on the pair's i, so minus here), in a fixed order, then finish them as
            // step 4 does. No barrier before them: the last thread past the blocks (every wall
            // loop then done) moves the bodies, and a thread waits only for the blocks that can
            // hold a pair acting on its late rows, the ones before the end of its run (a pair's
            // partner is never in an earlier block; its own blocks may have been taken by another
            // thread); their marks also say that those pairs have read its late rows' state. No
            // barrier after them either: the caller's ends the pass (a second cost 0.5-1 us a pass).
            if (sync.finished.fetch_add(1, std::memory_order_acq_rel) % static_cast<std::uint32_t>(nt) ==
                static_cast<std::uint32_t>(nt - 1))
                between();
            const std::int64_t m0 = nblocks > 0 ? block_late[b_lo] : 0, m1 = nblocks > 0 ? block_late[b_hi] : 0;
            if (m1 > m0)
                for (std::int64_t u = 0; u < b_hi; ++u)
                    for (unsigned spins = 0; sync.block_done[u].value.load(std::memory_order_acquire) != pass_number; ++spins)
                        PassSync::relax(spins);
            for (std::int64_t m = m0; m < m1; ++m)
                for (std::uint32_t e = late_start[m]; e < late_start[m + 1]; ++e) {
                    const std::uint32_t c = late_pair[e];
                    late_acc2[m] -= cross2[c];
                    if constexpr (E::rotation) late_acc_t[m] += cross_tj[c];
                }
            if (m1 > m0) {
                double d2m = d2max, escaped = 0.0;
                finish_run<Drift, false, true>(s, 0, static_cast<std::size_t>(m1 - m0), late_rows + m0, late_acc + 2 * m0,
                                               E::rotation ? late_acc_t + m0 : nullptr, nullptr, dt_incr, kick, dt, d2m,
                                               escaped);
                d2max = d2m;
                out |= escaped < 0.0;
            }
        }
    }

    // One pass in its own parallel region.
    template <bool Drift> static Reach pass(Simulation &s, double dt_incr, double kick, double dt) {
        if (s.walls_.size() > 0) s.body_arrays_.assign(s.bodies_);  // the bodies' pose of this pass
        double d2max = 0.0;
        int out = 0;
        const int team = s.team(static_cast<std::int64_t>(s.p_.size()));
        PassSync sync(team, block_count(s));
#pragma omp parallel num_threads(team) reduction(max : d2max) reduction(| : out)
        {
            const FlushSubnormals flush;  // core/fp_mode.hpp: why, and why per region
            start_region(s, sync, 1);
#pragma omp barrier
            double d2 = 0.0;
            int o = 0;
            pass_share<Drift>(s, dt_incr, kick, dt, d2, o, sync, 1, [] {});
            d2max = d2 > d2max ? d2 : d2max;
            out |= o;
        }
        s.blocks_taken_over_ += sync.taken.load(std::memory_order_relaxed);
        return {d2max, out};
    }

    // Only the first half of a step (v += dt/2 F/m, x += dt v): the start of every run, since
    // between runs the state is at whole steps.
    static Reach drift(Simulation &s, double dt) {
        ParticleStore &p = s.p_;
        const double h = 0.5 * dt;
        const double xmin = s.opt_.domain_min[0], ymin = s.opt_.domain_min[1];
        const double xmax = s.opt_.domain_max[0], ymax = s.opt_.domain_max[1];
        const std::int64_t n = static_cast<std::int64_t>(p.size());
        double d2max = 0.0;
        int out = 0;
#pragma omp parallel num_threads(s.team(n)) reduction(max : d2max) reduction(| : out)
        {
            const FlushSubnormals flush;  // as in a pass, so that the two drifts agree bitwise
#pragma omp for schedule(static) nowait
            for (std::int64_t ii = 0; ii < n; ++ii) {
                const std::size_t i = static_cast<std::size_t>(ii);
                // The same arithmetic as the drift inside a pass (h (F/m), not (h F)/m), so that a run of
                // n steps equals n runs of one step, bitwise (a host that steps one at a time gets the
                // same result as one that asks for many).
                const double im = p.inv_mass[i];
                const double vx = mul_add(h, p.fx[i] * im, p.vx[i]);
                const double vy = mul_add(h, p.fy[i] * im, p.vy[i]);
                const double x = mul_add(dt, vx, p.x[i]);
                const double y = mul_add(dt, vy, p.y[i]);
                p.vx[i] = vx; p.vy[i] = vy; p.x[i] = x; p.y[i] = y;
                if constexpr (E::rotation) {
                    p.omega[i] = mul_add(h * p.torque[i], p.inv_inertia[i], p.omega[i]);  // (h tau) / I, as in a pass
                    p.angle[i] = mul_add(dt, p.omega[i], p.angle[i]);
                }
                const double ddx = x - p.x_built[i], ddy = y - p.y_built[i];
                const double d2 = mul_add(ddx, ddx, ddy * ddy);  // as in a pass
                d2max = d2 > d2max ? d2 : d2max;
                out |= !(x >= xmin && x <= xmax && y >= ymin && y <= ymax);
            }
        }
        return {d2max, out};
    }

    static void forces(Simulation &s) { pass<false>(s, 0.0, 0.0, 0.0); }

    // The start of a step before its pass: the bodies move, time and step count advance.
    static void begin_step(Simulation &s, double dt) {
        if constexpr (E::motion) s.segments_.advance(s.bodies_, dt);
        s.time_ += dt;
        ++s.steps_;
    }

    // Step k: the bodies move, the lists are rebuilt if a disc or a wall may have closed the
    // skin, then the pass (the last of a run without the next step's drift). The passes between
    // two rebuilds (~340 steps in a delta) run in one parallel region: a region per pass cost a
    // fork per step besides its barriers. The serial work between passes (the bodies) is done by
    // one thread inside the pass (between, in pass_share) and each thread then decides from the
    // same shared figures whether a rebuild is due, so all leave the region together.
    static void run(Simulation &s, std::uint64_t nsteps, double dt) {
        const double h = 0.5 * dt;
        const Reach reach = drift(s, dt);
        begin_step(s, dt);
        bool rebuild_due = reach.out || s.needs_rebuild(std::sqrt(reach.d2max), s.segment_displacement());
        // Each thread's finding of the last pass, on its own cache line (the team never exceeds
        // the simulator's threads).
        struct alignas(64) Slot {
            double d2max;
            int out;
        };
        // Two sets, for even and odd steps: with no barrier inside a pass a thread can finish the
        // next pass and write its finding while a slower one still reads this pass's.
        const std::size_t slots = static_cast<std::size_t>(std::max(s.threads_, 1));
        std::vector<Slot> slot(2 * slots);
        std::uint64_t k = 0;
        while (k < nsteps) {
            if (rebuild_due) s.rebuild();
            double seg_disp = 0.0;          // the walls' displacement since the build, after they moved
            std::uint64_t resume = nsteps;  // where the next region starts (nsteps: the run is done)
            if (s.walls_.size() > 0) s.body_arrays_.assign(s.bodies_);
            const int team = s.team(static_cast<std::int64_t>(s.p_.size()));
            PassSync sync(team, block_count(s));
#pragma omp parallel num_threads(team)
            {
                const FlushSubnormals flush;  // core/fp_mode.hpp: why, and why per region
                const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
                const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
                start_region(s, sync, k + 1);
#pragma omp barrier
                for (std::uint64_t q = k;; ++q) {
                    const bool last = q + 1 == nsteps;
                    auto between = [&] {  // the next step's bodies (the last thread past its blocks)
                        if (last) return;
                        begin_step(s, dt);
                        seg_disp = s.segment_displacement();
                        if (s.walls_.size() > 0) s.body_arrays_.assign(s.bodies_);
                    };
                    double d2 = 0.0;
                    int o = 0;
                    if (last) pass_share<false>(s, dt, h, 0.0, d2, o, sync, q + 1, between);
                    else pass_share<true>(s, dt, h, dt, d2, o, sync, q + 1, between);
                    Slot *const found = slot.data() + (q & 1) * slots;
                    found[t] = {d2, o};
#pragma omp barrier
                    if (last) break;
                    Reach r;
                    for (std::size_t e = 0; e < nt; ++e) {
                        r.d2max = found[e].d2max > r.d2max ? found[e].d2max : r.d2max;
                        r.out |= found[e].out;
                    }
                    if (r.out || s.needs_rebuild(std::sqrt(r.d2max), seg_disp)) {
                        if (t == 0) resume = q + 1;
                        break;
                    }
                }
            }
            s.blocks_taken_over_ += sync.taken.load(std::memory_order_relaxed);
            k = resume;
            rebuild_due = true;  // a region ends early only for a rebuild
        }
    }
};

// A combination's two entry points (simulation.hpp); explicitly instantiated per combination. A
// combination that cannot run (effect::valid) gets empty ones, which the table never lists.
template <std::uint32_t Mask> void Simulation::step_with(Simulation &s, std::uint64_t nsteps, double dt) {
    if constexpr (effect::valid(Mask)) Stepper<Mask>::run(s, nsteps, dt);
    else (void)s, (void)nsteps, (void)dt;
}
template <std::uint32_t Mask> void Simulation::forces_with(Simulation &s) {
    if constexpr (effect::valid(Mask)) Stepper<Mask>::forces(s);
    else (void)s;
}

}  // namespace sedem
