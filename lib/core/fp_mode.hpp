// Subnormal numbers flushed to zero while the stepping loop runs, for the calling thread only.
//
// Why: a disc resting alone on a flat wall loses its sideways velocity to viscous damping
// exponentially, with nothing to stop the decay, until the velocity is subnormal (below
// 2.2e-308 m/s). On x86 an operation with a subnormal operand or result takes a microcode assist
// of ~100 cycles, and in a vectorised loop one such lane slows the whole instruction. In the
// paper-scale Exp 1 some 15 discs left on the landward footwall did this and made its first
// 200 ka 7% slower (docs/performance.md). Flush-to-zero and denormals-are-zero read and write
// such values as 0, which is the velocity they stand for.
//
// The previous mode is restored when the guard goes out of scope, so a host's floating-point
// environment (and that of OpenMP's pooled threads, which the host may share) is left as it was.
// Every thread of a parallel region sets the same mode, so results stay bitwise the same on any
// number of threads. On targets without such a mode the guard does nothing.
#pragma once

#include <cmath>

#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

namespace sedem {

// a * b + c, rounded once where the CPU has a fused multiply-add and twice where it has not, the
// same at every call site either way. GCC fuses a * b + c wherever it chooses (-ffp-contract=fast,
// its default), and the choice can change between two copies of one expression when unrelated
// code around them changes: the kick and drift inside a pass and the drift that starts a run must
// agree bitwise (a run of n steps equals n runs of one), so they say where the fused operations are.
inline double mul_add(double a, double b, double c) {
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
    return std::fma(a, b, c);
#else
    return a * b + c;  // no fused operation to contract into
#endif
}

class FlushSubnormals {
public:
#if defined(__SSE__) || defined(_M_X64)
    // MXCSR bit 15: flush-to-zero (results); bit 6: denormals-are-zero (operands).
    static constexpr unsigned mode_bits = 0x8040u;
    FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | mode_bits); }
    ~FlushSubnormals() { _mm_setcsr(saved_); }
    static constexpr bool supported = true;
    static bool active() { return (_mm_getcsr() & mode_bits) == mode_bits; }

private:
    unsigned saved_;
#elif defined(__aarch64__)
    // FPCR bit 24 (FZ) flushes both operands and results.
    static constexpr unsigned long mode_bits = 1ul << 24;
    FlushSubnormals() : saved_(__builtin_aarch64_get_fpcr64()) { __builtin_aarch64_set_fpcr64(saved_ | mode_bits); }
    ~FlushSubnormals() { __builtin_aarch64_set_fpcr64(saved_); }
    static constexpr bool supported = true;
    static bool active() { return (__builtin_aarch64_get_fpcr64() & mode_bits) == mode_bits; }

private:
    unsigned long saved_;
#else
    static constexpr bool supported = false;
    static bool active() { return false; }
#endif
public:
    FlushSubnormals(const FlushSubnormals &) = delete;
    FlushSubnormals &operator=(const FlushSubnormals &) = delete;
};

}  // namespace sedem
