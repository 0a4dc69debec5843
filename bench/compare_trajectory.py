#!/usr/bin/env python3
"""Same physics before and after an optimisation: a 10^4-step trajectory of Scene A.

    .venv/bin/python bench/compare_trajectory.py --ref 15e73aa         # builds the reference
    .venv/bin/python bench/compare_trajectory.py --ref-binary PATH     # or uses a built one

Runs Scene A (the sedem-settled pile, bench/.cache/settled_sedem.dump, which bench/perf.py writes)
for N steps (default 10,000) with
  A  the reference build,
  B  this build, 1 thread, and B2 this build, 2 threads,
  C  the reference build with the first disc moved by one unit in the last place of x,
and compares the final positions. A change of the summation order (an optimisation that is
physically neutral) moves the trajectory by the same amount as a one-ulp nudge does, because the
pile amplifies any rounding difference: so |A - B| is judged against |A - C|. B and B2 must be
bitwise identical (the documented determinism: any thread count, the same result).
The reference is built from `git archive REF` with this checkout's bench/scene_a.c (the C API it
uses is stable), in build-bench/ref-REF.
"""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CACHE = os.environ.get("SEDEM_BENCH_CACHE", os.path.join(ROOT, "bench", ".cache"))


def build_ref(ref):
    src = os.path.join(ROOT, "build-bench", f"ref-{ref}-src")
    bld = os.path.join(ROOT, "build-bench", f"ref-{ref}")
    if not os.path.exists(src):
        os.makedirs(src)
        archive = subprocess.run(["git", "-C", ROOT, "archive", ref], check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", src], input=archive, check=True)
    shutil.copy(os.path.join(ROOT, "bench", "scene_a.c"), os.path.join(src, "bench", "scene_a.c"))
    if not os.path.exists(os.path.join(bld, "CMakeCache.txt")):
        subprocess.run(["cmake", "-S", src, "-B", bld, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release", "-DSEDEM_BUILD_TESTS=OFF",
                        "-DSEDEM_BUILD_EXAMPLES=OFF", "-DSEDEM_BUILD_PYTHON=OFF", "-DSEDEM_BUILD_FORTRAN=OFF"],
                       check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", bld, "--target", "bench_scene_a", "-j", "2"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(bld, "bench", "bench_scene_a")


def state(binary, dump, steps, threads, out, extra=()):
    subprocess.run([binary, "--dump", dump, "--warmup", "0", "--steps", str(steps), "--threads", str(threads),
                    "--write-state", out, *extra], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return np.loadtxt(out, skiprows=9)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--ref", help="git commit of the reference build")
    g.add_argument("--ref-binary", help="a built bench_scene_a of the reference")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "bench", "bench_scene_a"))
    ap.add_argument("--steps", type=int, default=10000)
    ap.add_argument("--dump", default=os.path.join(CACHE, "settled_sedem.dump"))
    a = ap.parse_args()
    if not os.path.exists(a.dump):
        sys.exit(f"{a.dump} missing: bench/perf.py writes it (or bench_scene_a --write-state after a warm-up)")
    ref = a.ref_binary or build_ref(a.ref)
    tmp = os.path.join(CACHE, "trajectory")
    os.makedirs(tmp, exist_ok=True)
    A = state(ref, a.dump, a.steps, 1, os.path.join(tmp, "A.dump"))
    B = state(a.binary, a.dump, a.steps, 1, os.path.join(tmp, "B.dump"))
    B2 = state(a.binary, a.dump, a.steps, 2, os.path.join(tmp, "B2.dump"))
    C = state(ref, a.dump, a.steps, 1, os.path.join(tmp, "C.dump"), ["--perturb"])

    def dist(p, q):
        assert (p[:, 0] == q[:, 0]).all()
        return np.hypot(p[:, 1] - q[:, 1], p[:, 2] - q[:, 2])

    r = A[:, 5]
    print(f"Scene A, {len(A)} discs, {a.steps} steps from the sedem-settled pile; positions after the run")
    print(f"{'comparison':44s} {'max |dx| (m)':>13s} {'median (m)':>11s} {'max/radius':>11s}")
    for label, p, q in [("reference vs this build (1 thread)", A, B),
                        ("reference vs reference, 1-ulp nudge of disc 1", A, C),
                        ("this build 1 thread vs 2 threads", B, B2)]:
        d = dist(p, q)
        print(f"{label:44s} {d.max():13.3e} {np.median(d):11.3e} {(d / r).max():11.3e}")
    same = bool((B[:, 1:] == B2[:, 1:]).all())
    print(f"1 and 2 threads bitwise identical: {'yes' if same else 'NO'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
