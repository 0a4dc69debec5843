"""Compare delta runs by their surface profile and toe (see time_step_factor.sh).

Surface profile z(x): the upper envelope of the discs, max over discs of z_c + sqrt(r^2 - (x - x_c)^2),
on a 5 m grid over the deposit. Deviation of a run from the reference (finest factor, seed 1): RMS
of the profile difference where either has sediment; toe: the most seaward disc edge.
"""
import csv
import glob
import os
import sys

import h5py
import numpy as np


def last_snapshot(path):
    with h5py.File(path, "r") as f:
        g = f["snapshots"][sorted(f["snapshots"].keys())[-1]]
        return g["x"][...], g["z"][...], g["radius"][...]


def profile(x, z, r, grid):
    zs = np.full(grid.shape, np.nan)
    for xc, zc, rc in zip(x, z, r):
        lo, hi = np.searchsorted(grid, [xc - rc, xc + rc])
        dx = grid[lo:hi] - xc
        top = zc + np.sqrt(np.maximum(rc * rc - dx * dx, 0.0))
        zs[lo:hi] = np.fmax(zs[lo:hi], top)
    return zs


def profile_and_toe(s, ref, grid):
    """Deviation of run state s = (x, z, r, ...) from ref on grid: RMS of the surface-profile
    difference where either has sediment (no sediment counts as the basin floor, -80 m), and the
    toe difference (m)."""
    z, zr = profile(s[0], s[1], s[2], grid), profile(ref[0], ref[1], ref[2], grid)
    both = ~(np.isnan(z) & np.isnan(zr))
    diff = np.nan_to_num(z[both], nan=-80.0) - np.nan_to_num(zr[both], nan=-80.0)
    return float(np.sqrt(np.mean(diff ** 2))), float(np.max(s[0] + s[2]) - np.max(ref[0] + ref[2]))


def write_csv(path, rows):
    """rows (dicts with the same keys) as a CSV file with a header."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def main(work, finest):
    runs = {}
    for d in sorted(glob.glob(os.path.join(work, "f*-s*"))):
        f, s = os.path.basename(d)[1:].split("-s")
        runs[(f, int(s))] = last_snapshot(os.path.join(d, "run.h5"))
    times = {}
    for line in open(os.path.join(work, "times.txt")):
        f, s, t = line.split()
        times[(f, int(s))] = float(t)
    ref = runs[(finest, 1)]
    lo = min(np.min(v[0] - v[2]) for v in runs.values())
    hi = max(np.max(v[0] + v[2]) for v in runs.values())
    grid = np.arange(lo, hi, 5.0)
    toe_ref = np.max(ref[0] + ref[2])

    def deviation(key):
        return profile_and_toe(runs[key], ref, grid)

    print(f"reference: time-step factor {finest}, seed 1; {len(ref[0])} discs, toe at {toe_ref:.0f} m")
    print(f"{'factor':>7} {'seed':>4} {'discs':>6} {'wall s':>7} {'profile RMS dev (m)':>20} {'toe dev (m)':>12}")
    for key in sorted(runs, key=lambda k: (float(k[0]), k[1])):
        rms, dtoe = deviation(key)
        print(f"{key[0]:>7} {key[1]:>4} {len(runs[key][0]):>6} {times[key]:>7.1f} {rms:>20.2f} {dtoe:>12.1f}")
    spread = [deviation((finest, s))[0] for s in (2, 3) if (finest, s) in runs]
    if spread:
        print(f"seed-to-seed spread at factor {finest}: profile RMS {np.mean(spread):.2f} m (mean of seeds 2, 3 vs 1)")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
