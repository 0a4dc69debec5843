"""What accuracy costs in time: the delta of Exp 1 (paper scale) under each numerical knob.

    .venv/bin/python bench/accuracy_cost/study.py [--duration KA] [--jobs N] [--quick]

Every run is examples/scenes/exp1_footwall_fault.yaml cut to its first DURATION ka (default 50;
output at the end only, no strain tracking), run by ./build/tools/cli/sedem on one thread. The
reference is the finest affordable setting (time-step factor 0.1) with seeds 1, 2 and 3: DEM is
chaotic, so a setting counts as converged when it deviates from the seed-1 reference by no more
than the seed-to-seed spread (seeds 2 and 3 against seed 1). Each knob is varied around the
shipped standard (factor 0.3), one at a time:

    time_step_safety      0.2, 0.3 (standard), 0.5, 0.8
    normal stiffness      1e9, 3e9 N/m (standard 1e10; K_s = 2/7 K_n)
    time compression      0.5x and 2x model seconds per ka (standard 79.488 s/ka)
    settle period         0.5x and 2x (standard 5 s)
    viscous damping       0.5x and 2x (standard 1e5 kg/s per m)
    neighbour skin        0.5x and 2x of the automatic skin (0.2 mean diameters)
    resolution            radii x2 (exp1_half_resolution.yaml)

Error measures (last snapshot, against the seed-1 reference): RMS of the surface-profile
difference over the deposit (m), toe position (m), brink position (m), foreset dip (degrees).
Cost: CPU time of the run (s, user + system of the one-thread process: it does not depend on what
else the machine runs, unlike wall time). --quick runs 25 ka and drops the 2x-cost variants.

Writes bench/results/accuracy_cost-<stamp>.{csv,md,png}; the .md table is what
docs/accuracy-cost.md quotes.
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import datetime as dt
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from compare_profiles import profile_and_toe, write_csv  # noqa: E402

import h5py  # noqa: E402

FULL = os.path.join(ROOT, "examples", "scenes", "exp1_footwall_fault.yaml")
HALF = os.path.join(ROOT, "examples", "scenes", "exp1_half_resolution.yaml")
CLI = os.environ.get("SEDEM_CLI", os.path.join(ROOT, "build", "tools", "cli", "sedem"))  # a copy keeps a rebuild out of a running study
AUTO_SKIN = 0.2 * 2 * 7.71  # the automatic skin: 0.2 mean diameters of the supply (m)


def set_key(text: str, block: str | None, key: str, value: str) -> str:
    """Set `key: value` inside top-level `block:` (or at top level when block is None); add it
    at the block's start when absent."""
    if block is None:
        pat = re.compile(rf"^{key}:.*$", re.M)
        if pat.search(text):
            return pat.sub(f"{key}: {value}", text, count=1)
        return f"{key}: {value}\n" + text
    m = re.search(rf"^{block}:.*\n", text, re.M)
    if not m:
        raise ValueError(f"no block {block!r}")
    start = m.end()
    nxt = re.search(r"^\S", text[start:], re.M)
    end = start + (nxt.start() if nxt else len(text) - start)
    body = text[start:end]
    pat = re.compile(rf"^(\s+){key}:.*$", re.M)
    if pat.search(body):
        body = pat.sub(lambda mm: f"{mm.group(1)}{key}: {value}", body, count=1)
    else:
        body = f"  {key}: {value}\n" + body
    return text[:start] + body + text[end:]


def scene_text(base: str, duration: float, edits: dict) -> str:
    t = open(base).read()
    t = set_key(t, "time", "duration_ka", f"{duration:g}")
    t = set_key(t, "time", "output_ka", f"[{duration:g}]")
    t = set_key(t, None, "effects", "[viscous_damping, body_motion]")
    for (block, key), value in edits.items():
        if key == "normal_stiffness":  # the one material; K_s follows as 2/7 K_n
            t = re.sub(r"^(\s+normal_stiffness:).*$", rf"\g<1> {value:g}", t, count=1, flags=re.M)
            t = re.sub(r"^(\s+shear_stiffness:).*$", rf"\g<1> {value * 2 / 7:.10g}", t, count=1, flags=re.M)
        else:
            t = set_key(t, block, key, f"{value:g}" if isinstance(value, float) else str(value))
    return t


def runs_for(quick: bool):
    """(knob, level label, base scene, edits) of every run; the reference runs first."""
    ts = ("time", "time_step_safety")
    std = {ts: 0.3}
    out = [("reference", f"factor 0.1 seed {s}", FULL, {ts: 0.1, (None, "seed"): s}) for s in (1, 2, 3)]
    out.append(("standard", "factor 0.3", FULL, dict(std)))
    for f in (0.2, 0.5, 0.8):
        if quick and f == 0.2:
            continue
        out.append(("time-step factor", f"{f:g}", FULL, {ts: f}))
    for k in (1e9, 3e9):
        out.append(("normal stiffness", f"{k:.0e} N/m", FULL, {**std, ("materials", "normal_stiffness"): k}))
    for x in (0.5, 2.0):
        if quick and x == 2.0:
            continue
        out.append(("time compression", f"x{x:g}", FULL, {**std, ("time", "model_seconds_per_ka"): 79.488 * x}))
    for x in (0.5, 2.0):
        out.append(("settle period", f"x{x:g}", FULL, {**std, ("time", "settle_model_seconds"): 5.0 * x}))
    for x in (0.5, 2.0):
        out.append(("viscous damping", f"x{x:g}", FULL, {**std, (None, "viscous_damping"): 1e5 * x}))
    for x in (0.5, 2.0):
        out.append(("neighbour skin", f"x{x:g}", FULL, {**std, (None, "neighbour_skin_m"): AUTO_SKIN * x}))
    out.append(("resolution", "radii x2", HALF, dict(std)))
    return out


def run_one(work: str, idx: int, spec, duration: float):
    knob, label, base, edits = spec
    d = os.path.join(work, f"run{idx:02d}")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "scene.yaml"), "w") as f:
        f.write(scene_text(base, duration, edits))
    with open(os.path.join(d, "log.txt"), "w") as log:
        p = subprocess.Popen([CLI, "run", os.path.join(d, "scene.yaml"), "--out", d, "--quiet", "--threads", "1", "--overwrite"],
                             stdout=log, stderr=subprocess.STDOUT,
                             env={**os.environ, "OMP_NUM_THREADS": "1", "OMP_WAIT_POLICY": "passive"})
        # CPU time of this child alone (user + system): unlike wall time it does not depend on what
        # else the machine runs meanwhile.
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise RuntimeError(f"run {idx} ({knob} {label}) failed; see {d}/log.txt")
    return idx, usage.ru_utime + usage.ru_stime


def last_state(path: str):
    with h5py.File(path, "r") as f:
        g = f["snapshots"][sorted(f["snapshots"].keys())[-1]]
        front = {k: float(v) for k, v in g["front"].attrs.items()} if "front" in g else {}
        return g["x"][...], g["z"][...], g["radius"][...], front


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=None, help="ka of Exp 1 per run (default 50; --quick 25)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (each on one thread)")
    ap.add_argument("--quick", action="store_true", help="25 ka, fewer variants (minutes)")
    a = ap.parse_args(argv)
    duration = a.duration or (25.0 if a.quick else 50.0)
    specs = runs_for(a.quick)
    work = tempfile.mkdtemp(prefix="sedem-accuracy-")
    print(f"{len(specs)} runs of {duration:g} ka, {a.jobs} at a time, in {work}", flush=True)
    walls = {}
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = [ex.submit(run_one, work, i, s, duration) for i, s in enumerate(specs)]
        for fu in cf.as_completed(futs):
            i, w = fu.result()
            walls[i] = w
            print(f"  done {specs[i][0]} {specs[i][1]}: {w:.0f} CPU s", flush=True)

    states = [last_state(os.path.join(work, f"run{i:02d}", "run.h5")) for i in range(len(specs))]
    lo = min(np.min(s[0] - s[2]) for s in states)
    hi = max(np.max(s[0] + s[2]) for s in states)
    grid = np.arange(lo, hi, 5.0)
    ref = states[0]

    def deviation(s):
        rms, toe = profile_and_toe(s, ref, grid)
        brink = s[3].get("brink_x_m", math.nan) - ref[3].get("brink_x_m", math.nan)
        dip = s[3].get("foreset_dip_deg", math.nan) - ref[3].get("foreset_dip_deg", math.nan)
        return rms, toe, float(brink), float(dip)

    rows = []
    for i, (knob, label, _, _) in enumerate(specs):
        rms, toe, brink, dip = deviation(states[i])
        rows.append(dict(knob=knob, level=label, discs=len(states[i][0]), cpu_s=walls[i], profile_rms_m=rms,
                         toe_m=toe, brink_m=brink, dip_deg=dip, cost_vs_standard=math.nan))
    std_cpu = next(r["cpu_s"] for r in rows if r["knob"] == "standard")
    for r in rows:
        r["cost_vs_standard"] = r["cpu_s"] / std_cpu
    spread = {k: float(np.mean([abs(rows[i][k]) for i in (1, 2)])) for k in ("profile_rms_m", "toe_m", "brink_m", "dip_deg")}

    stamp = dt.datetime.now().strftime("%Y-%m-%d-%H%M%S")
    base = os.path.join(ROOT, "bench", "results", f"accuracy_cost-{stamp}")
    write_csv(base + ".csv", rows)
    lines = [f"Exp 1 (paper scale), first {duration:g} ka, one thread per run (CPU seconds); "
             f"reference: time-step factor 0.1, seed 1 ({rows[0]['discs']} discs).",
             "", "| knob | level | discs | CPU (s) | cost / standard | profile RMS (m) | toe (m) | brink (m) | dip (deg) | within spread |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        ok = "" if r["knob"] == "reference" and r["level"].endswith("seed 1") else (
            "yes" if r["profile_rms_m"] <= spread["profile_rms_m"] else "no")
        lines.append(f"| {r['knob']} | {r['level']} | {r['discs']} | {r['cpu_s']:.0f} | {r['cost_vs_standard']:.2f} | "
                     f"{r['profile_rms_m']:.1f} | {r['toe_m']:+.0f} | {r['brink_m']:+.0f} | {r['dip_deg']:+.1f} | {ok} |")
    lines += ["", f"Seed-to-seed spread at the reference (seeds 2, 3 against 1, mean of |deviation|): profile RMS "
              f"{spread['profile_rms_m']:.1f} m, toe {spread['toe_m']:.0f} m, brink {spread['brink_m']:.0f} m, "
              f"dip {spread['dip_deg']:.1f} deg."]
    open(base + ".md", "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    knobs = [k for k in dict.fromkeys(r["knob"] for r in rows)]
    for k in knobs:
        pts = [r for r in rows if r["knob"] == k]
        ax.plot([r["cpu_s"] for r in pts], [r["profile_rms_m"] for r in pts], "o", label=k)
        for r in pts:
            ax.annotate(r["level"], (r["cpu_s"], r["profile_rms_m"]), fontsize=6, xytext=(3, 2),
                        textcoords="offset points")
    pareto, best = [], math.inf
    for r in sorted(rows, key=lambda r: r["cpu_s"]):
        if r["profile_rms_m"] < best:
            best = r["profile_rms_m"]
            pareto.append(r)
    ax.plot([r["cpu_s"] for r in pareto], [r["profile_rms_m"] for r in pareto], "k--", lw=0.8, label="Pareto front")
    ax.axhspan(0, spread["profile_rms_m"], color="0.85", zorder=0, label="seed-to-seed spread")
    ax.set_xlabel("CPU time of the run (s, one thread)")
    ax.set_ylabel("surface-profile RMS deviation from the reference (m)")
    ax.set_title(f"Exp 1, first {duration:g} ka: error against cost per knob", fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(base + ".png", dpi=130)
    print(f"wrote {base}.csv, .md, .png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
