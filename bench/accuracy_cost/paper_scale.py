"""Is a time-step factor converged over the whole paper-scale Exp 1 (500 ka), not only its first 50 ka?

    .venv/bin/python bench/accuracy_cost/paper_scale.py [--base 0.5] [--factors 0.8] [--seeds 1,2,3]
                        [--factor-seeds 1] [--jobs 2] [--threads 1] [--work out/paper_scale]

study.py decides convergence on the first 50 ka of Exp 1, where the front is a few packages high.
This script runs the whole scene (examples/scenes/exp1_footwall_fault.yaml, snapshots at 100, 200,
300, 400 and 500 ka) at the base factor with every seed, and at each other factor with the seeds of
--factor-seeds (default: seed 1), one thread per run unless --threads says otherwise. At every
snapshot it measures the seed-1 base run against

  * the other seeds at the base factor: the seed-to-seed spread (mean of |deviation|), what DEM's
    chaos alone makes of the same delta;
  * each run at another factor: its deviation.

A factor is converged at a snapshot when its deviation is no larger than the spread, measure by
measure (the surface-profile RMS, the toe, the brink position and height, the foreset dip), the
criterion of docs/accuracy-cost.md. With several seeds at a factor the two ensembles are also
compared (below): whether the factor shifts the delta, rather than whether one run lands inside
the scatter of two.

Runs are kept in WORK/f<factor>-s<seed>/ and a run whose run.h5 holds the 500 ka snapshot is not
repeated (delete the folder to redo it); WORK/<run>/commit names the build that made it. Each run
takes 20-60 CPU minutes (factor 0.8 to 0.3). Writes bench/results/paper_scale-<stamp>.{csv,md} (and -ensembles.csv with several seeds at a factor).
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import datetime as dt
import itertools
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from compare_profiles import profile_and_toe, write_csv  # noqa: E402
from study import CLI, FULL, set_key  # noqa: E402

import h5py  # noqa: E402

OUTPUTS_KA = (100, 200, 300, 400, 500)
MEASURES = ("profile_rms_m", "toe_m", "brink_x_m", "brink_z_m", "dip_deg")


def run_dir(work: str, factor: float, seed: int) -> str:
    return os.path.join(work, f"f{factor:g}-s{seed}")


def complete(d: str) -> bool:
    try:
        with h5py.File(os.path.join(d, "run.h5"), "r") as f:
            return any(abs(float(g.attrs["time_ka"]) - OUTPUTS_KA[-1]) < 1e-6 for g in f["snapshots"].values())
    except (OSError, KeyError):
        return False


def run_one(work: str, factor: float, seed: int, threads: int = 1) -> str:
    d = run_dir(work, factor, seed)
    if complete(d):
        return d
    os.makedirs(d, exist_ok=True)
    t = open(FULL).read()
    t = set_key(t, "time", "time_step_safety", f"{factor:g}")
    t = set_key(t, "time", "output_ka", "[" + ", ".join(str(o) for o in OUTPUTS_KA) + "]")
    t = set_key(t, None, "seed", str(seed))
    with open(os.path.join(d, "scene.yaml"), "w") as f:
        f.write(t)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    with open(os.path.join(d, "commit"), "w") as f:
        f.write((commit or "unknown") + "\n")
    with open(os.path.join(d, "log.txt"), "w") as log:
        r = subprocess.run([CLI, "run", os.path.join(d, "scene.yaml"), "--out", d, "--quiet", "--threads", str(threads), "--overwrite"],
                           stdout=log, stderr=subprocess.STDOUT,
                           env={**os.environ, "OMP_NUM_THREADS": str(threads)})
    if r.returncode != 0 or not complete(d):
        raise RuntimeError(f"run f{factor:g} s{seed} failed; see {d}/log.txt")
    return d


def snapshots(d: str):
    """{time_ka: (x, z, radius, front attrs)} of a run."""
    out = {}
    with h5py.File(os.path.join(d, "run.h5"), "r") as f:
        for g in f["snapshots"].values():
            t = round(float(g.attrs["time_ka"]), 6)
            front = {k: float(v) for k, v in g["front"].attrs.items()} if "front" in g else {}
            out[t] = (g["x"][...], g["z"][...], g["radius"][...], front)
    return out


def deviation(s, ref):
    """Measures of state s against ref (as study.py, plus the brink height), on a grid over both."""
    lo = min(np.min(s[0] - s[2]), np.min(ref[0] - ref[2]))
    hi = max(np.max(s[0] + s[2]), np.max(ref[0] + ref[2]))
    rms, toe = profile_and_toe(s, ref, np.arange(lo, hi, 5.0))
    f, fr = s[3], ref[3]
    return {
        "profile_rms_m": rms,
        "toe_m": toe,
        "brink_x_m": f.get("brink_x_m", math.nan) - fr.get("brink_x_m", math.nan),
        "brink_z_m": f.get("brink_z_m", math.nan) - fr.get("brink_z_m", math.nan),
        "dip_deg": f.get("foreset_dip_deg", math.nan) - fr.get("foreset_dip_deg", math.nan),
    }


def partitions(n: int, sizes):
    """Every split of items 0..n-1 into groups of the given sizes, each once (groups unordered)."""
    out = set()

    def fill(rest, sizes, done):
        if not sizes:
            out.add(frozenset(done))
            return
        for g in itertools.combinations(rest, sizes[0]):
            fill([i for i in rest if i not in g], sizes[1:], done + [frozenset(g)])

    fill(list(range(n)), list(sizes), [])
    return out


def grouping_ranks(pool, sizes):
    """For runs pooled in consecutive groups of the given sizes, per measure: the mean |deviation|
    over pairs across the groups and within them, the rank of (across - within) among every
    partition into groups of those sizes (1 = the largest), and the number of partitions."""
    dev = {(p, q): {m: abs(v) for m, v in deviation(pool[q], pool[p]).items()}
           for p, q in itertools.combinations(range(len(pool)), 2)}

    def gap(groups, m):
        where = {i: gi for gi, g in enumerate(groups) for i in g}
        cross = [d[m] for (p, q), d in dev.items() if where[p] != where[q]]
        within = [d[m] for (p, q), d in dev.items() if where[p] == where[q]]
        return float(np.mean(cross)), float(np.mean(within))

    bounds = np.cumsum([0] + list(sizes))
    given = [range(bounds[k], bounds[k + 1]) for k in range(len(sizes))]
    parts = partitions(len(pool), sizes)
    ranks = {}
    for m in MEASURES:
        c, w = gap(given, m)
        diffs = [cc - ww for cc, ww in (gap(list(g), m) for g in parts)]
        ranks[m] = (c, w, 1 + sum(x > c - w + 1e-12 for x in diffs), len(diffs))
    return ranks


def rank_cells(r):
    """Table cells of one grouping test row: per measure, across / within (m or deg) and the rank."""
    return " | ".join(f"{r[m][0]:.1f} / {r[m][1]:.1f}, rank {r[m][2]} of {r[m][3]}" for m in MEASURES)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", type=float, default=0.5, help="factor whose seeds give the spread (default 0.5, the draft preset)")
    ap.add_argument("--factors", default="0.8", help="factors to test, comma-separated (default 0.8)")
    ap.add_argument("--seeds", default="1,2,3", help="seeds at the base factor (the first is the reference)")
    ap.add_argument("--factor-seeds", default="1", help="seeds at each tested factor (default 1; several give an ensemble comparison)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time")
    ap.add_argument("--threads", type=int, default=1, help="threads per run (default 1; results do not depend on it)")
    ap.add_argument("--work", default=os.path.join(ROOT, "out", "paper_scale"), help="where the runs are kept")
    a = ap.parse_args(argv)
    seeds = [int(s) for s in a.seeds.split(",")]
    factors = [float(f) for f in a.factors.split(",")]
    if len(seeds) < 2:
        ap.error("the spread needs at least two seeds")
    fseeds = [int(s) for s in a.factor_seeds.split(",")]
    jobs = [(a.base, s) for s in seeds] + [(f, s) for f in factors for s in fseeds]
    print(f"{len(jobs)} runs of Exp 1 at paper scale in {a.work} ({sum(not complete(run_dir(a.work, *j)) for j in jobs)} to do)", flush=True)
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for d in ex.map(lambda j: run_one(a.work, *j, a.threads), jobs):
            print(f"  have {d}", flush=True)

    runs = {j: snapshots(run_dir(a.work, *j)) for j in jobs}
    ref = runs[(a.base, seeds[0])]
    rows = []
    for t in OUTPUTS_KA:
        devs = [deviation(runs[(a.base, s)][t], ref[t]) for s in seeds[1:]]
        spread = {m: float(np.mean([abs(d[m]) for d in devs])) for m in MEASURES}
        for s, d in zip(seeds[1:], devs):
            rows.append(dict(time_ka=t, run=f"factor {a.base:g} seed {s}", role="seed", discs=len(runs[(a.base, s)][t][0]), **d))
        rows.append(dict(time_ka=t, run="spread", role="spread", discs=0, **spread))
        for f in factors:
            for s in fseeds:
                d = deviation(runs[(f, s)][t], ref[t])
                within = all(abs(d[m]) <= spread[m] for m in MEASURES if not math.isnan(d[m]))
                rows.append(dict(time_ka=t, run=f"factor {f:g} seed {s}", role="within" if within else "outside",
                                 discs=len(runs[(f, s)][t][0]), **d))

    # Ensembles: with several seeds at a factor, is its delta distributed as the base factor's?
    # Mean |deviation| over the pairs across the two ensembles against the pairs within them; and
    # the rank of that difference among every split of the pooled runs into two groups of the
    # same sizes (rank 1: no other split separates the runs as well; with 3 + 3 runs there are 10
    # splits, so rank 1 is the strongest evidence of a shift that 6 runs can give).
    # All factors at once (with two or more tested factors, each with several seeds): the same
    # statistic for the grouping by factor among all partitions into groups of the same sizes (9
    # runs in 3 groups of 3: 280). A pairwise split can single out one ensemble whose seeds happen
    # to agree closely; this cannot.
    ens_rows, pooled_rows = [], []
    if len(fseeds) > 1:
        base_keys = [(a.base, s) for s in seeds]
        for f in factors:
            keys = base_keys + [(f, s) for s in fseeds]
            for t in OUTPUTS_KA:
                ens_rows.append(dict(time_ka=t, factor=f, **grouping_ranks([runs[k][t] for k in keys], [len(seeds), len(fseeds)])))
        if len(factors) > 1:
            keys = base_keys + [(f, s) for f in factors for s in fseeds]
            for t in OUTPUTS_KA:
                pooled_rows.append(dict(time_ka=t, factor="all", **grouping_ranks(
                    [runs[k][t] for k in keys], [len(seeds)] + [len(fseeds)] * len(factors))))

    stamp = dt.datetime.now().strftime("%Y-%m-%d-%H%M%S")
    base = os.path.join(ROOT, "bench", "results", f"paper_scale-{stamp}")
    write_csv(base + ".csv", rows)
    if ens_rows:  # one row per snapshot, factor (or "all") and measure
        write_csv(base + "-ensembles.csv", [
            dict(time_ka=r["time_ka"], factor=r["factor"], measure=m, across=r[m][0], within=r[m][1],
                 rank=r[m][2], splits=r[m][3]) for r in ens_rows + pooled_rows for m in MEASURES])
    commits = {j: open(os.path.join(run_dir(a.work, *j), "commit")).read().strip()
               if os.path.exists(os.path.join(run_dir(a.work, *j), "commit")) else "unknown" for j in jobs}
    lines = [f"Exp 1 at paper scale (500 ka); reference: factor {a.base:g} seed {seeds[0]}. "
             "Deviation from the reference at each snapshot; the spread is the mean |deviation| of the other seeds.",
             "", "| ka | run | discs | profile RMS (m) | toe (m) | brink x (m) | brink z (m) | dip (deg) | within spread |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        mark = {"within": "yes", "outside": "no"}.get(r["role"], "")
        sign = "" if r["role"] == "spread" else "+"
        lines.append(f"| {r['time_ka']} | {r['run']} | {r['discs'] or ''} | {r['profile_rms_m']:.1f} | {r['toe_m']:{sign}.0f} | "
                     f"{r['brink_x_m']:{sign}.0f} | {r['brink_z_m']:{sign}.1f} | {r['dip_deg']:{sign}.1f} | {mark} |")
    if ens_rows:
        lines += ["", f"Ensembles: seeds {a.seeds} at factor {a.base:g} against seeds {a.factor_seeds} at each other factor. "
                  "Per measure: mean |deviation| across the ensembles / within them, and the rank of (across - within) "
                  "among all splits of the pooled runs (1 = the largest).", "",
                  "| ka | factor | " + " | ".join(MEASURES) + " |", "| --- | --- | " + " | ".join("---" for _ in MEASURES) + " |"]
        for r in ens_rows:
            lines.append(f"| {r['time_ka']} | {r['factor']:g} | " + rank_cells(r) + " |")
    if pooled_rows:
        lines += ["", f"All factors together ({a.base:g}, {a.factors}; seeds as above): mean |deviation| across the factors' "
                  "ensembles / within them, and the rank of (across - within) of the partition by factor among all "
                  "partitions of the pooled runs into groups of the same sizes (1 = the largest).", "",
                  "| ka | " + " | ".join(MEASURES) + " |", "| --- | " + " | ".join("---" for _ in MEASURES) + " |"]
        for r in pooled_rows:
            lines.append(f"| {r['time_ka']} | " + rank_cells(r) + " |")
    lines += ["", "Builds: " + ", ".join(f"factor {f:g} seed {s}: {c}" for (f, s), c in commits.items()) + "."]
    open(base + ".md", "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {base}.csv{', -ensembles.csv' if ens_rows else ''}, .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
