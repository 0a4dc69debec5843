"""pytest: the measures of tools/fidelity.py on synthetic runs whose answer is known, and the
scorecard's verdict rule (runs without the C++ build: the runs are built in memory)."""
import math
import os
import sys

import numpy as np
import pytest

pytest.importorskip("h5py")
pytest.importorskip("yaml")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fidelity  # noqa: E402

R = 5.0  # disc radius (m)


def snap(t, x, z, ids=None, packet=None, max_shear=None, profile=None, segments=None, seg_r=None):
    n = len(x)
    px, pz = profile if profile is not None else (None, None)
    segs = np.zeros((0, 4)) if segments is None else np.asarray(segments, float)
    return fidelity.Snapshot(
        time_ka=t, x=np.asarray(x, float), z=np.asarray(z, float), r=np.full(n, R),
        ids=np.arange(n) if ids is None else np.asarray(ids), packet=np.zeros(n, int) if packet is None else np.asarray(packet),
        max_shear=None if max_shear is None else np.asarray(max_shear, float), cumulative_max_shear=None,
        profile_x=px, profile_z=pz, segments=segs, segment_radius=np.zeros(len(segs)) if seg_r is None else np.asarray(seg_r, float))


def run_of(snaps, front, scene=None):
    return fidelity.Run(path="mem", seed=1, scene=scene or {"supply": {"direction": 1}}, mean_radius=R,
                        snapshots={s.time_ka: s for s in snaps}, front=front)


def lattice(x0, x1, z0, z1, step=2 * R):
    xs, zs = np.meshgrid(np.arange(x0, x1, step), np.arange(z0, z1, step))
    return xs.ravel(), zs.ravel()


def test_toe_shortening_is_the_slope_of_the_horizontal_displacement():
    x, z = lattice(1000.0, 1500.0, -300.0, -200.0)
    a = snap(400.0, x, z)
    xb = 1000.0 + 0.9 * (x - 1000.0)  # 10 % horizontal shortening
    b = snap(500.0, xb, z)
    front = {400.0: {"brink_x_m": "900", "toe_z_m": "-300", "front_height_m": "300"}}
    run = run_of([a, b], front)
    assert fidelity.toe_horizontal_strain(run, 400.0, 500.0) == pytest.approx(-0.1, abs=1e-9)
    b_ext = snap(500.0, 1000.0 + 1.05 * (x - 1000.0), z)
    assert fidelity.toe_horizontal_strain(run_of([a, b_ext], front), 400.0, 500.0) == pytest.approx(0.05, abs=1e-9)
    # Discs above the lowest third of the front are not the toe.
    high = {400.0: {"brink_x_m": "900", "toe_z_m": "-600", "front_height_m": "300"}}
    assert math.isnan(fidelity.toe_horizontal_strain(run_of([a, b], high), 400.0, 500.0))


def test_topset_fanning_ranks_older_packets_steeper():
    xs, zs, packets = [], [], []
    for p, dip in enumerate([6.0, 4.0, 2.0, 0.5]):  # packet 0 oldest, tilted most
        x = np.arange(0.0, 1500.0, 2 * R)
        xs += list(x)
        zs += list(-100.0 + 20.0 * p - np.tan(np.radians(dip)) * x)
        packets += [p] * len(x)
    s = snap(200.0, xs, zs, packet=packets)
    run = run_of([s], {200.0: {"brink_x_m": "1600"}})
    assert fidelity.topset_fanning(run, 200.0) == pytest.approx(1.0)
    flat = snap(200.0, xs, zs, packet=packets[::-1])  # youngest tilted most
    assert fidelity.topset_fanning(run_of([flat], {200.0: {"brink_x_m": "1600"}}), 200.0) == pytest.approx(-1.0)


def test_bottomset_thickness_and_capsule_basement():
    px = np.arange(0.0, 3000.0, 5.0)
    floor = [[0.0, -300.0, 3000.0, -300.0]]
    thick = np.where((px > 2000.0) & (px < 2500.0), -300.0 + 20.0, -300.0)  # 20 m beyond the toe
    s = snap(100.0, [1.0], [0.0], profile=(px, thick), segments=floor)
    run = run_of([s], {100.0: {"toe_x_m": "2000"}})
    assert fidelity.bottomset_thickness(run, 100.0) == pytest.approx(20.0 / (2 * R), rel=0.02)
    # An element (zero-length capsule) is the top of a disc of its radius.
    e = snap(0.0, [1.0], [0.0], segments=[[10.0, 0.0, 10.0, 0.0]], seg_r=[3.0])
    top = fidelity.basement_top(e, np.array([10.0, 13.0, 20.0]))
    assert top[0] == 3.0 and top[1] == 0.0 and math.isnan(top[2])


def test_localised_fraction_and_max_failure_fraction():
    s = snap(300.0, [0.0, 10.0, 20.0, 30.0], [0.0] * 4, max_shear=[0.0, 0.02, np.nan, 0.5])
    run = run_of([s], {300.0: {"failure_bands": "1", "failure_depth_fraction": "0.4"},
                       400.0: {"failure_bands": "0", "failure_depth_fraction": "nan"},
                       500.0: {"failure_bands": "", "failure_depth_fraction": ""}})
    assert fidelity.localised_fraction(run, 300.0, -1.0, 35.0) == pytest.approx(2.0 / 3.0)
    assert fidelity.max_failure_fraction(run, (300.0, 400.0)) == 0.4
    assert fidelity.max_failure_fraction(run, (400.0,)) == 0.0   # strain, no band
    assert math.isnan(fidelity.max_failure_fraction(run, (500.0,)))  # no strain


def test_verdict_needs_two_thirds_of_the_seeds():
    c = fidelity.claims()[0]
    assert fidelity.Row(1, "s", c, [30.0, 31.0, 40.0], [True, True, False]).verdict() == "holds"
    assert fidelity.Row(1, "s", c, [30.0, 40.0, 40.0], [True, False, False]).verdict() == "not reproduced"
    assert fidelity.Row(1, "s", c, [], []).verdict() == "no runs"
    assert fidelity.Row(1, "s", c, [30.0, 31.0], [True, True]).verdict() == "too few seeds (2)"
    assert "±" in fidelity.Row(1, "s", c, [30.0, 31.0, 40.0], [True, True, False]).value_text()


def test_deposit_reach_is_an_area_quantile():
    x = np.arange(100.0)
    s = snap(0.0, x, np.zeros(100))
    run = run_of([s], {})
    assert fidelity.deposit_reach(run, 0.0, 0.99) == 98.0  # 99 of 100 equal discs lie at or before x = 98
    run.scene = {"supply": {"direction": -1}}
    assert fidelity.deposit_reach(run, 0.0, 0.99) == 1.0


def test_exp2_reference_falls_back_to_half_resolution():
    """At paper scale Exp 3's comparisons with Exp 2 use Exp 2's own runs when there are any, and
    the half-resolution ensemble (kept under its scene name) otherwise."""
    a, b = run_of([], {}), run_of([], {})
    half = fidelity.EXPERIMENTS[2][0]
    assert fidelity.reference({2: [], half: [a]}, 2) == half
    assert fidelity.reference({2: [b], half: [a]}, 2) == 2
    assert fidelity.reference({2: []}, 2) == 2
    front = lambda r: 10.0 if r is a else 30.0  # noqa: E731
    assert fidelity.ens_mean({2: [], half: [a]}, 2, front) == 10.0
    assert fidelity.ens_mean({2: [b], half: [a]}, 2, front) == 30.0
