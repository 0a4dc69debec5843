#!/usr/bin/env python3
"""Fidelity scorecard: the claims Hardy (2018) makes about his five experiments, measured over
seed ensembles of sedem runs (docs/experiments.md, "Fidelity scorecard").

    .venv/bin/python tools/fidelity.py [--runs out] [--sedem build/tools/cli/sedem]
        [--markdown FILE] [--csv FILE] [--update-doc docs/experiments.md]

An ensemble is the run files out/<scene>/seed-*/run.h5 that scripts/run-seeds.sh writes. For each
experiment the half-resolution scene is read (and the paper-scale scene, as its own rows, when it
has runs). Every claim is measured per seed; a claim holds for the ensemble when it holds in at
least two thirds of its seeds (2 of 3). Front quantities (brink, toe, height, dip, trajectory
class, failure depth) are the library's own: `sedem analyse RUN.h5 --no-write` on every file, so
the scorecard applies exactly the rules of docs/analysis.md. Measures the library has no call for
(bottomset thickness, topset fanning, the strain above the fault, the horizontal strain of the toe)
are defined here, next to their claim.
"""
from __future__ import annotations

import argparse
import csv
import glob
import io
import math
import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from typing import Callable

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# Experiment -> its scenes (half resolution first).
EXPERIMENTS = {
    1: ("exp1_half_resolution", "exp1_footwall_fault"),
    2: ("exp2_half_resolution", "exp2_tilt_frictional"),
    3: ("exp3_half_resolution", "exp3_tilt_frictionless"),
    4: ("exp4_half_resolution", "exp4_slip_doubles"),
    5: ("exp5_half_resolution", "exp5_slip_halves"),
}
# A localised disc for the scorecard's strain measures: the failure-depth threshold of the library
# (sedem_failure_options_init), incremental max shear over the 1.5 ka window.
BAND_STRAIN = 0.01
# Ensembles of other scenes that some claims read: the Exp 1 failure-depth record (an output every
# 5 ka over 300-500 ka; examples/scenes/exp1_failure_record.yaml).
RECORDS = ("exp1_failure_record",)
FRACTION_DEEP = 1.0 / 3.0  # "deep": a band reaching a third of the front height
AGREE = 2.0 / 3.0          # a claim holds for an ensemble in at least this fraction of its seeds
MIN_SEEDS = 3              # ... of at least this many seeds


# ---- one run ------------------------------------------------------------------------------------
@dataclass
class Snapshot:
    time_ka: float
    x: np.ndarray
    z: np.ndarray
    r: np.ndarray
    ids: np.ndarray
    packet: np.ndarray
    max_shear: np.ndarray | None
    cumulative_max_shear: np.ndarray | None
    profile_x: np.ndarray | None
    profile_z: np.ndarray | None
    segments: np.ndarray
    segment_radius: np.ndarray


@dataclass
class Run:
    path: str
    seed: int
    scene: dict
    mean_radius: float
    snapshots: dict[float, Snapshot]
    front: dict[float, dict]  # time -> the row of `sedem analyse`
    classes: dict[tuple[float, float], str] = field(default_factory=dict)  # (t0, t1) -> class

    def at(self, t: float) -> Snapshot | None:
        return self.snapshots.get(t)

    def f(self, t: float, key: str) -> float:
        row = self.front.get(t)
        if row is None or row.get(key, "") in ("", None):
            return math.nan
        return float(row[key])


def analyse(path: str, sedem: str) -> list[dict]:
    """The front table of `sedem analyse` for every snapshot of a run file (the file unchanged)."""
    fd, tmp = tempfile.mkstemp(suffix=".front.csv")
    os.close(fd)
    try:
        subprocess.run([sedem, "analyse", path, "--no-write", "--csv", tmp], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        with open(tmp, newline="") as fh:
            return list(csv.DictReader(fh))
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def load_run(path: str, sedem: str) -> Run:
    snaps = {}
    with h5py.File(path, "r") as f:
        scene_text = f["run"].attrs["scene_text"] if "scene_text" in f["run"].attrs else None
        if scene_text is None:
            scene_text = f["run/scene_text"][()] if "scene_text" in f["run"] else ""
        if isinstance(scene_text, bytes):
            scene_text = scene_text.decode()
        seed = int(f["run"].attrs["seed"])
        for name in sorted(f["snapshots"].keys()):
            g = f["snapshots"][name]
            t = round(float(g.attrs["time_ka"]), 6)
            b = g["boundary"]
            segs = b["segments"][()].reshape(-1, 4) if "segments" in b else np.zeros((0, 4))
            srad = b["segment_radius"][()] if "segment_radius" in b else np.zeros(len(segs))
            snaps[t] = Snapshot(
                time_ka=t, x=g["x"][()], z=g["z"][()], r=g["radius"][()], ids=g["id"][()],
                packet=g["packet"][()],
                max_shear=g["strain/max_shear"][()] if "strain" in g else None,
                cumulative_max_shear=g["cumulative_strain/max_shear"][()] if "cumulative_strain" in g else None,
                profile_x=g["profile/x"][()] if "profile" in g else None,
                profile_z=g["profile/z"][()] if "profile" in g else None,
                segments=segs, segment_radius=srad)
    scene = yaml.safe_load(scene_text) if scene_text else {}
    rows = analyse(path, sedem)
    front = {round(float(row["time_ka"]), 6): row for row in rows}
    rad = scene.get("supply", {}).get("radius", {})
    mean_r = float(rad.get("mean_m", 0.5 * (rad.get("min_m", 0) + rad.get("max_m", 0))))
    run = Run(path=path, seed=seed, scene=scene, mean_radius=mean_r, snapshots=snaps, front=front)
    times = sorted(front)
    with_class = [t for t in times if front[t]["trajectory_since_previous"]]
    have_brink = [t for t in times if not math.isnan(run.f(t, "brink_x_m"))]
    for t in with_class:
        prev = [u for u in have_brink if u < t]
        if prev:
            run.classes[(prev[-1], t)] = front[t]["trajectory_since_previous"]
    return run


def basement_top(snap: Snapshot, x: np.ndarray) -> np.ndarray:
    """Upper envelope of the basement (segments, capsules of their radius) at x; NaN where none."""
    top = np.full(x.shape, -np.inf)
    for (x0, z0, x1, z1), rad in zip(snap.segments, snap.segment_radius):
        if x1 < x0:
            x0, z0, x1, z1 = x1, z1, x0, z0
        if rad > 0:  # a capsule: its straight part plus the end discs
            for cx, cz in ((x0, z0), (x1, z1)):
                m = np.abs(x - cx) <= rad
                top[m] = np.maximum(top[m], cz + np.sqrt(rad * rad - (x[m] - cx) ** 2))
        if x1 > x0:
            m = (x >= x0) & (x <= x1)
            top[m] = np.maximum(top[m], z0 + (x[m] - x0) * (z1 - z0) / (x1 - x0) + rad)
    top[~np.isfinite(top)] = np.nan
    return top


# ---- measures -------------------------------------------------------------------------------------
def median_dip(run: Run) -> float:
    """Median foreset dip over the run's snapshots from 100 ka on: one snapshot of a front a few
    discs high (a new wedge after a backstep) does not decide it."""
    dips = [run.f(t, "foreset_dip_deg") for t in run.front if t >= 100.0 - 1e-9]
    dips = [d for d in dips if math.isfinite(d)]
    return float(np.median(dips)) if dips else math.nan


def bottomset_thickness(run: Run, t: float, reach_m: float = 500.0) -> float:
    """Mean deposit thickness (profile minus basement) over reach_m seaward of the toe, in mean
    disc diameters: a foreset that downlaps onto the floor leaves ~0 there."""
    s = run.at(t)
    toe = run.f(t, "toe_x_m")
    if s is None or s.profile_x is None or not math.isfinite(toe):
        return math.nan
    d = int(run.scene.get("supply", {}).get("direction", 1)) or 1
    xs = s.profile_x
    m = (d * xs >= d * toe) & (d * xs <= d * toe + reach_m)
    if not m.any():
        return math.nan
    thick = s.profile_z[m] - basement_top(s, xs[m])
    thick = np.where(np.isfinite(thick), np.maximum(thick, 0.0), 0.0)
    return float(np.mean(thick) / (2.0 * run.mean_radius))


def topset_fanning(run: Run, t: float) -> float:
    """Rank correlation between packet age and the seaward dip of the packet's top over the topset
    (landward of the brink): fanning topsets (older packets tilted more) give a value near +1."""
    s = run.at(t)
    brink = run.f(t, "brink_x_m")
    if s is None or not math.isfinite(brink):
        return math.nan
    d = int(run.scene.get("supply", {}).get("direction", 1)) or 1
    w = 4.0 * run.mean_radius
    top = d * s.x < d * brink - w
    dips, ages = [], []
    for p in np.unique(s.packet[top]):
        if p < 0:
            continue
        m = top & (s.packet == p)
        if m.sum() < 10:
            continue
        bins = np.floor(d * s.x[m] / w)
        ub = np.unique(bins)
        if len(ub) < 5:
            continue
        bx = np.array([np.mean(d * s.x[m][bins == b]) for b in ub])
        bz = np.array([np.max(s.z[m][bins == b] + s.r[m][bins == b]) for b in ub])
        slope = np.polyfit(bx, bz, 1)[0]
        dips.append(-math.degrees(math.atan(slope)))
        ages.append(-float(p))  # lower packet number: older
    if len(dips) < 3:
        return math.nan
    ra = np.argsort(np.argsort(ages)).astype(float)
    rd = np.argsort(np.argsort(dips)).astype(float)
    return float(np.corrcoef(ra, rd)[0, 1])


def fault_localisation(run: Run, t: float) -> float:
    """Median cumulative max shear of the cover discs within two mean diameters of the basement
    fault's upward projection, over that of the other cover discs above the footwall cutoff's
    depth: > 1 where the fault has propagated into the delta."""
    s = run.at(t)
    fault = run.scene.get("fault")
    if s is None or not fault:
        return math.nan
    g = s.cumulative_max_shear if s.cumulative_max_shear is not None else s.max_shear
    if g is None:
        return math.nan
    tx, tz = fault.get("trace", [0.0, 0.0])
    dip = math.radians(float(fault.get("dip_deg", 60.0)))
    dd = int(fault.get("dip_direction", 1))
    # The plane through the trace, continued up into the cover: x = tx - dd (z - tz) / tan(dip).
    x_line = tx - dd * (s.z - tz) / math.tan(dip)
    near = np.abs(s.x - x_line) <= 4.0 * run.mean_radius
    cover = s.z > tz - 200.0
    far = cover & (np.abs(s.x - x_line) > 10.0 * run.mean_radius) & (np.abs(s.x - x_line) < 60.0 * run.mean_radius)
    a, b = g[near & cover], g[far]
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    if len(a) < 5 or len(b) < 5 or np.median(b) <= 0:
        return math.nan
    return float(np.median(a) / np.median(b))


def toe_horizontal_strain(run: Run, t0: float, t1: float) -> float:
    """Horizontal strain of the toe region between t0 and t1: the least-squares slope of the
    horizontal displacement against x for the discs that lie, at t0, seaward of the brink in the
    lowest third of the front. Negative: the toe shortens (folds, thrusts)."""
    a, b = run.at(t0), run.at(t1)
    brink, toe_z, h = run.f(t0, "brink_x_m"), run.f(t0, "toe_z_m"), run.f(t0, "front_height_m")
    if a is None or b is None or not all(math.isfinite(v) for v in (brink, toe_z, h)):
        return math.nan
    d = int(run.scene.get("supply", {}).get("direction", 1)) or 1
    sel = (d * a.x > d * brink) & (a.z < toe_z + h / 3.0)
    pos = {int(i): k for k, i in enumerate(b.ids)}
    xs, dxs = [], []
    for k in np.nonzero(sel)[0]:
        j = pos.get(int(a.ids[k]))
        if j is not None:
            xs.append(d * a.x[k])
            dxs.append(d * (b.x[j] - a.x[k]))
    if len(xs) < 10 or np.ptp(xs) <= 0:
        return math.nan
    return float(np.polyfit(xs, dxs, 1)[0])


def deposit_porosity(run: Run, t: float, samples: int = 20000, seed: int = 1) -> float:
    """Porosity of the deposit's interior: the fraction of random points, more than 6 mean radii
    below the surface profile and with a disc centre within 2 mean radii below them by 6 mean
    radii (inside the deposit, not above it or in the basement), that no disc covers."""
    s = run.at(t)
    if s is None or s.profile_x is None or len(s.x) < 50:
        return math.nan
    rm = run.mean_radius
    rng = np.random.default_rng(seed)
    px = rng.uniform(s.x.min(), s.x.max(), samples)
    pz = rng.uniform(s.z.min(), s.z.max(), samples)
    finite = np.isfinite(s.profile_z)
    top = np.interp(px, s.profile_x[finite], s.profile_z[finite])
    keep = pz < top - 6.0 * rm
    cell = 2.0 * float(s.r.max())
    key = {}
    for k, (cx, cz) in enumerate(zip(np.floor(s.x / cell).astype(int), np.floor(s.z / cell).astype(int))):
        key.setdefault((cx, cz), []).append(k)

    def near(x, z, reach):
        cx, cz = int(math.floor(x / cell)), int(math.floor(z / cell))
        n = int(math.ceil(reach / cell))
        for i in range(cx - n, cx + n + 1):
            for j in range(cz - n, cz + n + 1):
                yield from key.get((i, j), ())

    covered = inside = 0
    for x, z in zip(px[keep], pz[keep]):
        below = any(abs(s.x[k] - x) <= 2.0 * rm and z - 6.0 * rm - 2.0 * rm <= s.z[k] <= z - 6.0 * rm + 2.0 * rm
                    for k in near(x, z - 6.0 * rm, 4.0 * rm))
        if not below:
            continue
        inside += 1
        covered += any((s.x[k] - x) ** 2 + (s.z[k] - z) ** 2 < s.r[k] ** 2 for k in near(x, z, cell))
    return 1.0 - covered / inside if inside >= 100 else math.nan


def deposit_reach(run: Run, t: float, quantile: float = 0.99) -> float:
    """Seaward reach of the deposit (m): the x (along the supply direction) that this fraction of
    the disc area lies landward of. On a tilted floor the analysis's toe (slope below 5 degrees)
    can lie anywhere on the apron, so translation down the floor is measured with the reach."""
    s = run.at(t)
    if s is None or len(s.x) == 0:
        return math.nan
    d = int(run.scene.get("supply", {}).get("direction", 1)) or 1
    order = np.argsort(d * s.x)
    area = np.cumsum((s.r ** 2)[order])
    k = int(np.searchsorted(area, quantile * area[-1]))
    return float(s.x[order][min(k, len(order) - 1)])


def localised_fraction(run: Run, t: float, x_from: float, x_to: float) -> float:
    """Fraction of the discs with x in [x_from, x_to] whose incremental max shear is localised."""
    s = run.at(t)
    if s is None or s.max_shear is None or not (math.isfinite(x_from) and math.isfinite(x_to)):
        return math.nan
    lo, hi = min(x_from, x_to), max(x_from, x_to)
    m = (s.x >= lo) & (s.x <= hi) & np.isfinite(s.max_shear)
    return float(np.mean(s.max_shear[m] >= BAND_STRAIN)) if m.any() else math.nan


def max_failure_fraction(run: Run, times) -> float:
    """Largest failure depth / front height at these times; 0 where the snapshots have strain but
    no band reached the front, NaN where none has strain."""
    measured = [t for t in times if run.front.get(t, {}).get("failure_bands", "") != ""]
    if not measured:
        return math.nan
    v = [run.f(t, "failure_depth_fraction") for t in measured]
    return max(x if math.isfinite(x) else 0.0 for x in v)


def classes(run: Run, intervals) -> list[str]:
    return [run.classes.get(iv, "?") for iv in intervals]


# ---- claims ------------------------------------------------------------------------------------
@dataclass
class Claim:
    exp: int
    text: str
    paper: str
    measure: str
    value: Callable[[Run, dict], object]   # (run, ensembles) -> float or str
    holds: Callable[[object, Run, dict], bool]
    fmt: str = "{:.1f}"
    source: str | None = None  # a scene of RECORDS whose ensemble the claim reads instead


def ens_mean(ensembles, exp, fn):
    vals = [fn(r) for r in ensembles.get(reference(ensembles, exp), [])]
    vals = [v for v in vals if isinstance(v, float) and math.isfinite(v)]
    return float(np.mean(vals)) if vals else math.nan


def reference(ensembles, exp):
    """The ensemble that stands for experiment `exp` in another's claims: its own, or, when it has
    no runs at this scale, the half-resolution one find_ensembles added under its scene name."""
    if ensembles.get(exp):
        return exp
    half = EXPERIMENTS[exp][0]
    return half if ensembles.get(half) else exp


def seq_value(intervals):
    return lambda r, e: ",".join(classes(r, intervals))


def seq_holds(intervals, allowed):
    def holds(v, r, e):
        cl = classes(r, intervals)
        return all(c in a for c, a in zip(cl, allowed))
    return holds


ABBREV = {"progradation": "P", "aggradation": "A", "retrogradation": "R", "stationary": "S", "fall": "F", "?": "?"}


def old_front_fraction(r: Run, t: float, ref: float = 250.0) -> float:
    return localised_fraction(r, t, r.f(ref, "brink_x_m"), r.f(ref, "toe_x_m"))


def claims() -> list[Claim]:
    dip = Claim(0, "foresets dip c. 30-35 degrees", "30-35 deg", "median foreset dip over the snapshots, 100-500 ka (holds within 29-36 deg)",
                lambda r, e: median_dip(r), lambda v, r, e: 29.0 <= v <= 36.0)
    bottom = Claim(0, "true bottomsets practically absent at 100 ka", "absent",
                   "mean deposit thickness 0-500 m seaward of the toe at 100 ka, mean diameters (holds < 1)",
                   lambda r, e: bottomset_thickness(r, 100.0), lambda v, r, e: v < 1.0, "{:.2f}")
    out = []
    for exp in (1, 2, 3, 4, 5):
        out.append(Claim(exp, dip.text, dip.paper, dip.measure, dip.value, dip.holds))
        out.append(Claim(exp, bottom.text, bottom.paper, bottom.measure, bottom.value, bottom.holds, bottom.fmt))
    iv1 = [(100.0, 200.0), (200.0, 300.0), (300.0, 400.0), (400.0, 500.0)]
    out += [
        Claim(1, "stacking: slowing progradation, aggradation, then retrogradation (100-500 ka)",
              "P/A, A, R, A/R", "brink trajectory classes of 100-200, 200-300, 300-400, 400-500 ka",
              lambda r, e: ",".join(ABBREV[c] for c in classes(r, iv1)),
              seq_holds(iv1, [("progradation", "aggradation"), ("aggradation",), ("retrogradation",),
                              ("aggradation", "retrogradation")]), "{}"),
        Claim(1, "scoop-shaped slip surface at the front at 300 ka", "deep listric surface",
              "failure depth / front height at 300 ka (holds >= 1/3)",
              lambda r, e: max_failure_fraction(r, (300.0,)),
              lambda v, r, e: v >= FRACTION_DEEP, "{:.2f}"),
        Claim(1, "internal failure on large scoop-shaped surfaces at 300-500 ka", "deep listric surfaces",
              "largest failure depth / front height at 300, 400, 500 ka (holds >= 1/3)",
              lambda r, e: max_failure_fraction(r, (300.0, 400.0, 500.0)), lambda v, r, e: v >= FRACTION_DEEP, "{:.2f}"),
        Claim(1, "deep failure at the front at some time in 300-500 ka (1.5 ka windows every 5 ka)", "deep listric surfaces",
              "windows with a band reaching 1/3 of the front height, of 41 (holds >= 1)",
              lambda r, e: float(sum(1 for t in r.front if 300.0 <= t <= 500.0 and max_failure_fraction(r, (t,)) >= FRACTION_DEEP)),
              lambda v, r, e: v >= 1, "{:.1f}", source="exp1_failure_record"),
        Claim(1, "basement fault propagates up into the delta by 500 ka", "topsets cut and offset",
              "median cumulative shear within 4 mean radii of the fault's upward projection / elsewhere in the cover (holds >= 2)",
              lambda r, e: fault_localisation(r, 500.0), lambda v, r, e: v >= 2.0),
        Claim(2, "topsets fan basinward (200 ka)", "fanning topsets",
              "rank correlation of packet age with the dip of its top on the topset at 200 ka (holds >= 0.5)",
              lambda r, e: topset_fanning(r, 200.0), lambda v, r, e: v >= 0.5, "{:.2f}"),
        Claim(2, "dominant aggradation at 300-500 ka", "A, A", "brink trajectory classes of 300-400 and 400-500 ka",
              lambda r, e: ",".join(ABBREV[c] for c in classes(r, [(300.0, 400.0), (400.0, 500.0)])),
              seq_holds([(300.0, 400.0), (400.0, 500.0)], [("aggradation",), ("aggradation",)]), "{}"),
        Claim(2, "multiple slip surfaces at 500 ka", ">= 2 surfaces", "failure bands reaching the front at 500 ka (holds >= 2)",
              lambda r, e: r.f(500.0, "failure_bands"), lambda v, r, e: v >= 2, "{:.0f}"),
        Claim(3, "evolves like Exp 2 up to 200 ka: front height", "alike", "front height at 100 and 200 ka / Exp 2's ensemble mean (holds within 0.75-1.25 at both)",
              lambda r, e: min((r.f(t, "front_height_m") / ens_mean(e, 2, lambda q: q.f(t, "front_height_m"))
                                for t in (100.0, 200.0)), key=lambda q: -abs(q - 1.0)),
              lambda v, r, e: all(0.75 <= r.f(t, "front_height_m") / ens_mean(e, 2, lambda q: q.f(t, "front_height_m")) <= 1.25
                                  for t in (100.0, 200.0)), "{:.2f}"),
        Claim(3, "evolves like Exp 2 up to 200 ka: brink", "alike", "largest distance of the brink from Exp 2's ensemble mean brink at 100 and 200 ka, m (holds <= 300)",
              lambda r, e: max(abs(r.f(t, "brink_x_m") - ens_mean(e, 2, lambda q: q.f(t, "brink_x_m"))) for t in (100.0, 200.0)),
              lambda v, r, e: v <= 300.0, "{:.0f}"),
        Claim(3, "toe translates downslope from 300 ka", "toe translation",
              "seaward reach of the deposit (99 % of the disc area) at 500 ka minus Exp 2's ensemble mean, m (holds > 10 mean diameters)",
              lambda r, e: deposit_reach(r, 500.0) - ens_mean(e, 2, lambda q: deposit_reach(q, 500.0)),
              lambda v, r, e: v > 20.0 * r.mean_radius, "{:.0f}"),
        Claim(3, "folding and thrusting at the toe at 400-500 ka", "toe shortening",
              "horizontal strain of the lower third of the front, 400-500 ka (holds < 0)",
              lambda r, e: toe_horizontal_strain(r, 400.0, 500.0), lambda v, r, e: v < 0.0, "{:.4f}"),
        Claim(4, "the delta backsteps by 300 ka", "R", "brink trajectory class of 250-300 ka",
              lambda r, e: ABBREV[classes(r, [(250.0, 300.0)])[0]],
              seq_holds([(250.0, 300.0)], [("retrogradation",)]), "{}"),
        Claim(4, "the abandoned front stabilises (300-400 ka)", "failure almost ceases",
              "localised fraction of the discs of the 250 ka front at 300 and 400 ka, over the same in Exp 5 "
              "(the same delta until 250 ka, then loaded) (holds < 0.5)",
              lambda r, e: float(np.mean([old_front_fraction(r, t) for t in (300.0, 400.0)]))
              / max(ens_mean(e, 5, lambda q: float(np.mean([old_front_fraction(q, t) for t in (300.0, 400.0)]))), 1e-9),
              lambda v, r, e: v < 0.5, "{:.2f}"),
        Claim(5, "renewed progradation at 300-500 ka", "P, P, P", "brink trajectory classes of 250-300, 300-400, 400-500 ka",
              lambda r, e: ",".join(ABBREV[c] for c in classes(r, [(250.0, 300.0), (300.0, 400.0), (400.0, 500.0)])),
              seq_holds([(250.0, 300.0), (300.0, 400.0), (400.0, 500.0)], [("progradation",)] * 3), "{}"),
        Claim(5, "front failure reinvigorated, scoop-shaped surfaces at 300-500 ka", "major failure",
              "largest failure depth / front height at 300, 400, 500 ka (holds >= 1/3)",
              lambda r, e: max_failure_fraction(r, (300.0, 400.0, 500.0)), lambda v, r, e: v >= FRACTION_DEEP, "{:.2f}"),
    ]
    return out


# ---- scoring -----------------------------------------------------------------------------------
@dataclass
class Row:
    exp: int
    scene: str
    claim: Claim
    values: list
    agree: list

    def verdict(self) -> str:
        n = len(self.agree)
        if n == 0:
            return "no runs"
        if n < MIN_SEEDS:
            return f"too few seeds ({n})"
        k = sum(self.agree)
        return "holds" if k >= AGREE * n - 1e-9 else "not reproduced"

    def value_text(self) -> str:
        nums = [v for v in self.values if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)]
        if nums and len(nums) == len(self.values):
            m, sd = float(np.mean(nums)), float(np.std(nums, ddof=1)) if len(nums) > 1 else 0.0
            f = self.claim.fmt
            return f"{f.format(m)} ± {f.format(sd)} ({f.format(min(nums))} to {f.format(max(nums))})"
        return "; ".join(str(v) if not isinstance(v, float) else self.claim.fmt.format(v) for v in self.values)


def score(ensembles: dict[int, list[Run]], scene_of: dict[int, str]) -> list[Row]:
    rows = []
    for c in claims():
        runs = ensembles.get(c.source if c.source else c.exp, [])
        values, agree = [], []
        for r in runs:
            try:
                v = c.value(r, ensembles)
                ok = bool(c.holds(v, r, ensembles)) if not (isinstance(v, float) and math.isnan(v)) else False
            except (KeyError, ValueError, ZeroDivisionError, TypeError):
                v, ok = math.nan, False
            values.append(v)
            agree.append(ok)
        rows.append(Row(c.exp, c.source or scene_of.get(c.exp, ""), c, values, agree))
    return sorted(rows, key=lambda row: row.exp)


def spread(values, fmt="{:.0f}") -> str:
    v = [x for x in values if isinstance(x, (int, float)) and math.isfinite(x)]
    if not v:
        return "–"
    if len(v) == 1:
        return fmt.format(v[0])
    return f"{fmt.format(np.mean(v))} ± {fmt.format(np.std(v, ddof=1))}"


def fronts_table(ensembles, scene_of) -> str:
    """Per experiment and output time: brink x, front height, foreset dip, failure depth fraction
    and the discs' deposit porosity, mean ± sd over the seeds."""
    out = io.StringIO()
    for exp in sorted(e for e in ensembles if isinstance(e, int)):
        runs = ensembles[exp]
        if not runs:
            continue
        out.write(f"\n**Exp {exp}** (`{scene_of[exp]}`, seeds {', '.join(str(r.seed) for r in runs)}):\n\n")
        out.write("| time (ka) | brink x (m) | brink z (m) | toe x (m) | reach x (m) | front height (m) | foreset dip (°) | "
                  "failure depth / height | classes since previous |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
        times = sorted(set().union(*[set(r.front) for r in runs]))
        for t in times:
            cls = [r.front.get(t, {}).get("trajectory_since_previous", "") for r in runs]
            cls_text = ", ".join(ABBREV.get(c, c) for c in cls if c) or ""
            fail = [max_failure_fraction(r, (t,)) for r in runs]
            out.write(f"| {t:g} | {spread([r.f(t, 'brink_x_m') for r in runs])} | {spread([r.f(t, 'brink_z_m') for r in runs])} | "
                      f"{spread([r.f(t, 'toe_x_m') for r in runs])} | {spread([deposit_reach(r, t) for r in runs])} | "
                      f"{spread([r.f(t, 'front_height_m') for r in runs])} | "
                      f"{spread([r.f(t, 'foreset_dip_deg') for r in runs], '{:.1f}')} | {spread(fail, '{:.2f}')} | {cls_text} |\n")
        por = [deposit_porosity(r, t) for r in runs for t in (300.0, 400.0)]
        out.write(f"\nDeposit porosity at 300 and 400 ka: {spread(por, '{:.3f}')}.\n")
    out.write("\nClasses: P progradation, A aggradation, R retrogradation, S stationary, F fall (one per seed).\n")
    return out.getvalue()


def markdown(rows: list[Row], ensembles) -> str:
    out = io.StringIO()
    out.write("| exp | claim (Hardy 2018) | paper | measure | sedem: mean ± sd (min to max) | seeds agreeing | verdict |\n")
    out.write("| --- | --- | --- | --- | --- | --- | --- |\n")
    for r in rows:
        n = len(r.agree)
        out.write(f"| {r.exp} | {r.claim.text} | {r.claim.paper} | {r.claim.measure} | {r.value_text()} | "
                  f"{sum(r.agree)} of {n} | **{r.verdict()}** |\n")
    seeds = {e: sorted(x.seed for x in runs) for e, runs in ensembles.items()}
    label = lambda e: f"Exp {e}" if isinstance(e, int) else f"`{e}`"  # noqa: E731
    out.write("\nSeeds per ensemble: " + "; ".join(f"{label(e)}: {', '.join(map(str, s)) or 'none'}"
                                                   for e, s in sorted(seeds.items(), key=lambda kv: str(kv[0]))) + ".\n")
    if reference(ensembles, 2) != 2:
        out.write(f"Exp 2 has no runs at this scale: Exp 3's comparisons with it use `{reference(ensembles, 2)}`.\n")
    return out.getvalue()


def finished_runs(root: str, name: str, sedem: str, quiet: bool = False) -> list[Run]:
    """The runs of out/<name>/seed-*/ that reached the end of their scene; the others (unreadable,
    or still running) are skipped, saying why unless quiet."""
    runs = []
    for p in sorted(glob.glob(os.path.join(root, name, "seed-*", "run.h5"))):
        try:
            run = load_run(p, sedem)
        except (OSError, subprocess.CalledProcessError, KeyError) as e:
            print(f"fidelity: skipping {p}: {e}", file=sys.stderr)
            continue
        end = float(run.scene.get("time", {}).get("duration_ka", math.nan))
        if not any(abs(t - end) < 1e-6 for t in run.snapshots):
            if not quiet:
                print(f"fidelity: skipping {p}: no snapshot at the end of the run ({end:g} ka) yet", file=sys.stderr)
            continue
        runs.append(run)
    return runs


def find_ensembles(root: str, sedem: str, which: int) -> tuple[dict[int, list[Run]], dict[int, str]]:
    ens, scene_of = {}, {}
    for exp, scenes in EXPERIMENTS.items():
        ens[exp] = finished_runs(root, scenes[which], sedem)
        scene_of[exp] = scenes[which]
    for name in RECORDS if which == 0 else ():
        ens[name] = finished_runs(root, name, sedem, quiet=True)
    # Paper scale: Exp 3's claims compare it with Exp 2, which may have no paper-scale runs; the
    # half-resolution ensemble then stands in (reported as such).
    if which == 1 and not ens[2]:
        half = finished_runs(root, EXPERIMENTS[2][0], sedem, quiet=True)
        if half:
            ens[EXPERIMENTS[2][0]] = half
    return ens, scene_of


BEGIN, END = "<!-- fidelity:begin -->", "<!-- fidelity:end -->"


def update_doc(doc: str, text: str) -> None:
    with open(doc) as fh:
        s = fh.read()
    if BEGIN not in s or END not in s:
        raise SystemExit(f"fidelity: {doc} has no {BEGIN} ... {END} block")
    a, b = s.index(BEGIN) + len(BEGIN), s.index(END)
    with open(doc, "w") as fh:
        fh.write(s[:a] + "\n" + text + s[b:])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", default=os.path.join(ROOT, "out"), help="root of the ensembles (out/)")
    p.add_argument("--sedem", default=os.path.join(ROOT, "build", "tools", "cli", "sedem"), help="the sedem CLI")
    p.add_argument("--paper-scale", action="store_true", help="score the paper-scale scenes instead of half resolution")
    p.add_argument("--markdown", help="write the table (Markdown) here")
    p.add_argument("--csv", help="write one row per claim and seed here")
    p.add_argument("--update-doc", help="replace the fidelity block of this Markdown file with the table")
    a = p.parse_args(argv)
    ens, scene_of = find_ensembles(a.runs, a.sedem, 1 if a.paper_scale else 0)
    if not any(ens.values()):
        print(f"fidelity: no runs under {a.runs}/<scene>/seed-*/run.h5 (scripts/run-seeds.sh makes them)", file=sys.stderr)
        return 2
    rows = score(ens, scene_of)
    text = markdown(rows, ens) + fronts_table(ens, scene_of)
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as fh:
            fh.write(text)
    if a.csv:
        with open(a.csv, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["exp", "scene", "claim", "seed", "value", "agrees"])
            for r in rows:
                for run, v, ok in zip(ens.get(r.exp, []), r.values, r.agree):
                    w.writerow([r.exp, r.scene, r.claim.text, run.seed, v, int(ok)])
    if a.update_doc:
        update_doc(a.update_doc, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
