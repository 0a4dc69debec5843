"""Scenes and the analysis calls: a small delta run to a time, its surface profile and front, and
the analysis functions on arrays with known answers."""
import math
import os

import numpy as np
import pytest

import sedem
from sedem import capi
from conftest import SCENE


@pytest.fixture(scope="module")
def scene():
    s = sedem.Scene.from_text(SCENE, name="inline.yaml")
    assert s.time_ka == 0.0
    s.run_until(25.0)
    yield s
    s.close()


def test_scene_runs_to_a_time(scene):
    assert isinstance(scene, sedem.Simulation)
    assert scene.time_ka == 25.0
    assert scene.sea_level_m == pytest.approx(12.5, abs=1e-12)
    assert (scene.duration_ka, scene.package_interval_ka, scene.profile_spacing_m) == (40.0, 10.0, 20.0)
    n = scene.disc_count
    assert n > 0
    dep = scene.deposition_times
    assert dep.shape == (n,) and dep.dtype == np.float64
    assert set(np.unique(dep)) <= {0.0, 10.0, 20.0}
    assert scene.positions.shape == (n, 2)
    assert np.all(np.diff(scene.ids.astype(np.int64)) > 0)
    with pytest.raises(sedem.InvalidArgumentError, match="current time"):
        scene.run_until(10.0)
    with pytest.raises(sedem.InvalidArgumentError, match="duration"):
        scene.run_until(41.0)
    assert scene.time_ka == 25.0


def test_scene_disc_records(scene):
    dep = scene.disc_record("deposition_time")
    np.testing.assert_array_equal(dep, scene.deposition_times)
    np.testing.assert_array_equal(scene.disc_record(sedem.DiscRecord.PACKAGE), dep / 10.0)
    assert np.all(scene.disc_record("deposition_depth") > 0)
    with pytest.raises(sedem.EffectOffError, match="cumulative_strain"):
        scene.disc_record("cumulative_max_shear")
    with pytest.raises(ValueError, match="unknown disc record"):
        scene.disc_record("porosity")


def test_cumulative_strain_records():
    text = SCENE.replace("effects: [viscous_damping]", "effects: [viscous_damping, cumulative_strain]")
    assert text != SCENE
    s = sedem.Scene.from_text(text, name="inline.yaml")
    s.run_until(25.0)
    g = s.disc_record("cumulative_max_shear")
    assert g.shape == (s.disc_count,)
    finite = np.isfinite(g)
    assert finite.sum() > s.disc_count / 2
    assert np.all(g[finite] >= 0)


def test_scene_surface_profile_and_front(scene):
    x = np.linspace(-550.0, 1550.0, 1051)
    z = scene.surface_profile(x)
    assert z.shape == x.shape and z.dtype == np.float64
    assert np.all(np.isnan(z[x < -500.0])) and np.all(np.isnan(z[x > 1500.0]))
    inside = (x > -500.0) & (x < 1500.0)
    assert np.all(np.isfinite(z[inside]))
    # Nothing is below the basin floor, and the discs raise the profile somewhere.
    floor = np.where(x < 0.0, -80.0 * (x + 500.0) / 500.0, -80.0)
    assert np.all(z[inside] >= floor[inside] - 1e-9)
    assert np.any(z[inside] > floor[inside] + 10.0)
    # The same profile from the arrays the simulator reports.
    z_of = sedem.surface_profile_of(x, scene.positions, scene.radii, scene.segments)
    np.testing.assert_array_equal(z_of, z)
    np.testing.assert_array_equal(sedem.surface_profile(scene, x), z)
    keep = np.isfinite(z)
    front = sedem.measure_front(x[keep], z[keep], sea_level_m=scene.sea_level_m, gap_fill_m=50.0)
    assert isinstance(front, sedem.Front) and isinstance(front.flags, sedem.FrontFlag)
    assert front.window_used_m > 0
    if front.flags & sedem.FrontFlag.SHORELINE:
        assert math.isfinite(front.shoreline_x_m)
    else:
        assert math.isnan(front.shoreline_x_m)


def wedge():
    """A flat topset at z = 0 to x = 1000 m, a 32 degree foreset to z = -200 m, then flat."""
    x = 2.0 * np.arange(1001)
    z = np.where(x <= 1000.0, 0.0, np.maximum(-200.0, -(x - 1000.0) * np.tan(np.radians(32.0))))
    return x, z


def test_measure_front_of_a_wedge():
    x, z = wedge()
    f = sedem.measure_front(x, z, window_m=6.0)
    want = (sedem.FrontFlag.SHORELINE | sedem.FrontFlag.BRINK | sedem.FrontFlag.TOE
            | sedem.FrontFlag.FORESET)
    assert f.flags == want
    assert f.shoreline_x_m == 1000.0
    assert f.brink_x_m == pytest.approx(1000.0, abs=2.0)
    assert f.toe_z_m == -200.0 and f.front_height_m == 200.0
    assert f.foreset_dip_deg == pytest.approx(32.0, abs=1e-9)
    assert f.foreset_samples > 90 and f.window_used_m == 6.0
    g = sedem.measure_front(x, z, sea_level_m=-500.0)
    assert not g.flags & sedem.FrontFlag.SHORELINE and math.isnan(g.shoreline_x_m)
    with pytest.raises(ValueError, match="z: expected 1001 values"):
        sedem.measure_front(x, z[:-1])
    with pytest.raises(sedem.InvalidArgumentError, match="sedem_measure_front"):
        sedem.measure_front(x[::-1], z)                  # x not ascending
    with pytest.raises(TypeError, match="unknown option 'window'"):
        sedem.measure_front(x, z, window=3.0)


def test_measure_failure_depth_of_a_column():
    """A square lattice of unit discs under the wedge; a localised column at x = 25 m down to
    z = -19 m lies 14 m below the profile there (-5 m), 0.7 of the 20 m front."""
    def surface(x):
        return np.where(x <= 20, 0.0, np.where(x >= 40, -20.0, -(x - 20)))
    xs, zs = np.meshgrid(1.0 + 2 * np.arange(30), -39.0 + 2 * np.arange(20))
    xs, zs = xs.ravel(), zs.ravel()
    keep = zs + 1 <= surface(xs)
    xz = np.column_stack([xs[keep], zs[keep]])
    strain = np.where((xz[:, 0] == 25) & (xz[:, 1] >= -19), 0.5, 0.001)
    px = 0.5 * np.arange(121)
    pz = surface(px)
    front = sedem.measure_front(px, pz, window_m=2.0, min_front_height_m=5.0)
    assert front.brink_x_m == pytest.approx(20.0, abs=1.0) and front.front_height_m == 20.0
    f = sedem.measure_failure_depth(xz, np.ones(len(xz)), strain, px, pz, front)
    assert f.flags == sedem.FailureFlag.FRONT | sedem.FailureFlag.BAND
    assert f.depth_m == 14.0 and f.depth_fraction == 0.7
    assert (f.deepest_x_m, f.deepest_z_m) == (25.0, -19.0)
    assert f.band_discs == 7 and f.bands == 1
    g = sedem.measure_failure_depth(xz, np.ones(len(xz)), strain, px, pz, front, band_strain=0.6)
    assert g.flags == sedem.FailureFlag.FRONT and math.isnan(g.depth_m)
    with pytest.raises(ValueError, match="shear_strain: expected"):
        sedem.measure_failure_depth(xz, np.ones(len(xz)), strain[:-1], px, pz, front)
    with pytest.raises(TypeError, match="front: expected a sedem.Front"):
        sedem.measure_failure_depth(xz, np.ones(len(xz)), strain, px, pz, None)
    with pytest.raises(sedem.InvalidArgumentError, match="sedem_measure_failure_depth"):
        sedem.measure_failure_depth(xz, np.ones(len(xz)), strain, px, pz, front, link_factor=0.5)


def test_surface_profile_of_known_arrangement():
    segs = [[0.0, 0.0, 10.0, 0.0], [10.0, 0.0, 10.0, 4.0]]   # a floor and a wall
    discs, r = [[1.0, 1.0], [3.0, 1.0]], [1.0, 1.0]
    x = [-1.0, 0.5, 1.0, 2.0, 5.0, 10.0, 10.5]
    z = sedem.surface_profile_of(x, discs, r, segs)
    assert math.isnan(z[0]) and math.isnan(z[6])
    assert z[1] == pytest.approx(1.0 + math.sqrt(0.75), rel=1e-15)
    assert z[2:6].tolist() == [2.0, 1.0, 0.0, 4.0]
    assert np.isnan(sedem.surface_profile_of(x, discs, r)[4])   # no segments
    assert sedem.surface_profile_of(x, segments=segs)[2] == 0.0  # no discs
    with pytest.raises(ValueError, match="both or neither"):
        sedem.surface_profile_of(x, discs)
    with pytest.raises(ValueError, match="segments: expected an array of shape \\(n, 4\\)"):
        sedem.surface_profile_of(x, segments=[0, 0, 1, 1])


def lattice(nx=9, nz=9):
    k = np.arange(nx * nz)
    i, j = k % nx, k // nx
    return (100 + k).astype(np.uint64), np.column_stack([i + 0.5 * (j % 2), j * math.sqrt(3.0) / 2.0])


def test_strain_between_simple_shear():
    ids, ref = lattice()
    g = 0.5
    cur = ref @ np.array([[1.0, g], [0.0, 1.0]]).T + [2.0, -1.0]
    cur_ids = np.append(ids[::-1], np.uint64(9999))       # reverse order, plus a new disc
    cur_xy = np.vstack([cur[::-1], [[50.0, 50.0]]])
    s = sedem.strain_between(ids, ref, cur_ids, cur_xy, neighbour_radius_m=1.5)
    assert s.shape == (len(cur_ids), 6) and s.dtype == np.float64
    C = sedem.StrainComponent
    ok = ~np.isnan(s[:, C.MAX_SHEAR])
    assert ok.sum() >= len(ids) - 2
    np.testing.assert_allclose(s[ok, C.MAX_SHEAR], g * math.sqrt(g * g + 4.0) / 2.0, rtol=1e-9)
    np.testing.assert_allclose(s[ok, C.DILATION], 0.0, atol=1e-12)
    assert s[-1, C.NEIGHBOURS] == 0.0 and np.all(np.isnan(s[-1, :5]))   # the new disc is flagged
    grid = sedem.strain_grid(ids, ref, cur_ids, cur_xy, "max_shear", 1.5, nx=4, nz=3, dx=5.0, dz=3.0,
                             x0=0.0, z0=-1.0)
    assert grid.shape == (3, 4)
    assert np.nanmax(np.abs(grid - g * math.sqrt(g * g + 4.0) / 2.0)) < 1e-9
    with pytest.raises(ValueError, match="cur_xy: expected 82 rows"):
        sedem.strain_between(ids, ref, cur_ids, cur_xy[:-1], 1.5)
    with pytest.raises(sedem.InvalidArgumentError, match="neighbour_radius_m"):
        sedem.strain_between(ids, ref, cur_ids, cur_xy, 0.0)
    with pytest.raises(sedem.InvalidArgumentError, match="share no disc"):
        sedem.strain_between(ids, ref, ids + np.uint64(1000), ref, 1.5)
    with pytest.raises(sedem.InvalidArgumentError):
        sedem.strain_grid(ids, ref, ids, ref, "max_shear", 1.5, nx=0, nz=3)


def test_classify_trajectory():
    brink = [[0, 0], [10, 1], [11, 20], [5, 20], [5, 10], [5, 10]]
    c = sedem.classify_trajectory(brink, direction=1, tol_m=0.5)
    T = sedem.TrajectoryClass
    assert c.dtype == np.int32
    assert [T(v) for v in c] == [T.PROGRADATION, T.AGGRADATION, T.RETROGRADATION, T.FALL, T.STATIONARY]
    assert sedem.classify_trajectory([[0, 0]]).shape == (0,)
    assert sedem.classify_trajectory(brink, direction=-1)[0] == T.RETROGRADATION
    with pytest.raises(sedem.InvalidArgumentError):
        sedem.classify_trajectory(brink, direction=0)


def test_host_discs_in_a_scene_have_no_deposition_time():
    with sedem.Scene.from_text(SCENE) as s:
        s.add_discs([[700.0, 0.0]], 20.0, 0)
        assert np.isnan(s.deposition_times[-1])
        assert capi.scene_get_time(s.handle) == 0.0


def test_host_sets_sea_level_and_supply():
    """The coupling calls are wired through (their run semantics are the C API tests')."""
    with sedem.Scene.from_text(SCENE) as s:
        assert s.supply_rate == 1000.0                     # the scene's area_m2_per_ka
        s.set_supply_rate(3000.0)
        assert s.supply_rate == 3000.0
        s.set_sea_level(-30.0)
        assert s.sea_level_m == -30.0
        s.run_until(5.0)
        assert s.sea_level_m == -30.0                      # held: the scene's rate no longer applies
        with pytest.raises(sedem.InvalidArgumentError, match="sea level"):
            s.set_sea_level(np.nan)
        with pytest.raises(sedem.InvalidArgumentError, match="supply rate"):
            s.set_supply_rate(-1.0)
        assert s.sea_level_m == -30.0 and s.supply_rate == 3000.0
        # Where the supply went (the overfilled-basin figures are the C API test's).
        b = s.area_balance
        assert isinstance(b, sedem.AreaBalance) and b.packages >= 1
        assert b.supplied_m2 == pytest.approx(b.placed_m2 + b.unplaced_m2 + b.carried_m2, rel=1e-12)
    with sedem.Simulation() as plain:
        with pytest.raises(sedem.WrongOrderError, match="scene"):
            capi.scene_set_sea_level(plain.handle, 1.0)
        with pytest.raises(sedem.WrongOrderError, match="scene"):
            capi.scene_get_supply_rate(plain.handle)


def test_calibrate_repose_and_biaxial_of_a_soft_material():
    """The calibration calls on metre-sized discs with soft springs (seconds): results follow the
    material; bad options raise with the C function's name."""
    soft = dict(density=2000.0, normal_stiffness=2e7, shear_stiffness=2.0 / 7.0 * 2e7)
    small = dict(radius_min=0.5, radius_max=1.0, radius_mean=0.0, viscous_damping=1e3)
    r = sedem.calibrate_repose(dict(soft, friction=0.3), discs=200, **small)
    assert r["settled"] == 1 and r["lost"] == 0
    assert 5.0 < r["angle_deg"] < 80.0 and r["steps"] > 0
    b = sedem.calibrate_biaxial([2e4, 1e5], dict(soft, friction=0.5), discs=150, compaction_friction=0.0,
                                max_axial_strain=0.04, critical_from=0.025, **small)
    assert b["compacted"] == 1
    assert b["peak_friction_angle_deg"] > 20.0
    assert b["bulk_friction"] == pytest.approx(math.tan(math.radians(b["peak_friction_angle_deg"])), rel=1e-12)
    with pytest.raises(TypeError, match="unknown option 'pressures'"):
        sedem.calibrate_biaxial([1e5], pressures=3)
    with pytest.raises(sedem.InvalidArgumentError, match="sedem_calibrate_biaxial.*compaction_friction"):
        sedem.calibrate_biaxial([1e5], dict(soft), compaction_friction=-1.0, **small)


def test_checkpoint_continues_bitwise(tmp_path):
    """A scene and a plain simulator saved, loaded and continued match the originals exactly."""
    s = sedem.Scene.from_text(SCENE, name="inline.yaml")
    s.run_until(15.0)
    s.set_supply_rate(1500.0)
    s.save(tmp_path / "scene.h5")
    s.run_until(40.0)
    back = sedem.load(tmp_path / "scene.h5")
    assert isinstance(back, sedem.Scene)
    assert back.time_ka == 15.0 and back.supply_rate == 1500.0
    back.run_until(40.0)
    assert np.array_equal(back.ids, s.ids)
    assert np.array_equal(back.positions, s.positions)
    assert np.array_equal(back.velocities, s.velocities)
    assert back.area_balance == s.area_balance

    sim = sedem.Simulation(effects=["rotation", "viscous_damping"], viscous_damping=1.0, domain_min=(-5, -5),
                           domain_max=(5, 5))
    m = sim.add_material(density=2000, normal_stiffness=1e6, shear_stiffness=2e5, friction=0.5)
    floor = sim.add_body(0.5)
    sim.add_polyline(floor, [(-4, 0), (4, 0)])
    sim.add_discs([(x * 0.25, 0.5 + 0.01 * x) for x in range(-8, 8)], radius=0.1, material=m)
    sim.step(2000)
    sim.save(str(tmp_path / "sim.h5"))
    sim.step(2000)
    plain = sedem.Simulation.load(tmp_path / "sim.h5")
    assert type(plain) is sedem.Simulation
    plain.step(2000)
    assert np.array_equal(plain.positions, sim.positions)
    assert np.array_equal(plain.get_field(sedem.Field.ANGULAR_VELOCITY), sim.get_field(sedem.Field.ANGULAR_VELOCITY))
    assert plain.time == sim.time


def test_checkpoint_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        sedem.load(tmp_path / "missing.h5")
    (tmp_path / "text.h5").write_text("not a checkpoint\n")
    with pytest.raises(sedem.InvalidArgumentError, match="not an HDF5 file"):
        sedem.load(tmp_path / "text.h5")
    s = sedem.Scene.from_text(SCENE, name="inline.yaml")
    with pytest.raises(sedem.InvalidArgumentError, match="cannot create"):
        s.save(tmp_path / "no" / "dir" / "x.h5")


def _same_groups(a, b, where=""):
    """Every dataset and attribute below two HDF5 groups equal (NaN equal to NaN)."""
    assert sorted(a.keys()) == sorted(b.keys()), where
    assert sorted(a.attrs.keys()) == sorted(b.attrs.keys()), where
    for k in a.attrs:
        assert np.array_equal(a.attrs[k], b.attrs[k], equal_nan=a.attrs[k].dtype.kind == "f"
                              if hasattr(a.attrs[k], "dtype") else False), f"{where}@{k}"
    for k in a:
        if hasattr(a[k], "keys"):
            _same_groups(a[k], b[k], f"{where}/{k}")
        else:
            x, y = a[k][()], b[k][()]
            assert np.array_equal(x, y, equal_nan=getattr(x, "dtype", None) is not None and x.dtype.kind == "f"), \
                f"{where}/{k}"


def test_run_file_is_what_the_command_line_writes(tmp_path):
    """A host writing a run file through the C API at the scene's output times gets the snapshots
    `sedem run` writes, dataset for dataset (outputs between package times, where both see the
    same state), and the VTK series beside it."""
    import subprocess

    h5py = pytest.importorskip("h5py")
    cli = os.environ.get("SEDEM_CLI")
    if not cli or not os.path.exists(cli):
        pytest.skip("SEDEM_CLI does not name the sedem command")
    text = SCENE.replace("output_ka: [20, 40]", "output_ka: [15, 25, 40]")
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    subprocess.run([cli, "run", str(path), "--out", str(tmp_path / "cli"), "--quiet", "--threads", "1"],
                   check=True, capture_output=True)
    s = sedem.Scene.from_file(path)
    with sedem.RunFile(tmp_path / "api.h5", s, vtk_series=True) as f:
        for t in (15.0, 25.0, 40.0):
            s.run_until(t)
            f.write()
        assert f.snapshot_count == 3
    with h5py.File(tmp_path / "cli" / "run.h5", "r") as a, h5py.File(tmp_path / "api.h5", "r") as b:
        assert a["run"].attrs["scene_path"] == b["run"].attrs["scene_path"]
        assert a["run/scene_text"][()] == b["run/scene_text"][()]
        _same_groups(a["snapshots"], b["snapshots"], "snapshots")
    assert (tmp_path / "api.xdmf").exists() and (tmp_path / "api.pvd").exists()
    assert sorted(p.name for p in (tmp_path / "api_vtk").iterdir()) == ["000000.vtu", "000001.vtu", "000002.vtu"]


def test_run_file_of_a_plain_simulator_and_errors(tmp_path):
    h5py = pytest.importorskip("h5py")
    sim = sedem.Simulation(effects=["viscous_damping"], viscous_damping=1.0, domain_min=(-5, -5), domain_max=(5, 5))
    m = sim.add_material(density=2000, normal_stiffness=1e6, shear_stiffness=2e5, friction=0.5)
    sim.add_polyline(sim.add_body(0.5), [(-4, 0), (4, 0)])
    sim.add_discs([(0.0, 0.5), (0.3, 0.5)], radius=0.1, material=m)
    f = sedem.RunFile(tmp_path / "plain.h5", sim)
    with pytest.raises(sedem.InvalidArgumentError, match="finite time_ka"):
        f.write()
    f.write(time_ka=1.0, sea_level_m=0.0)
    sim.step(100)
    f.write(time_ka=2.0, sea_level_m=0.5)
    with pytest.raises(sedem.InvalidArgumentError, match="time"):
        f.write(time_ka=1.5, sea_level_m=0.5)   # earlier than the last snapshot
    assert f.snapshot_count == 2
    f.close()
    f.close()
    with pytest.raises(ValueError, match="closed"):
        f.write(time_ka=3.0, sea_level_m=0.0)
    with h5py.File(tmp_path / "plain.h5", "r") as h:
        g = h["snapshots/000001"]
        assert g.attrs["time_ka"] == 2.0 and g.attrs["step"] == 100
        assert np.array_equal(g["x"][()], sim.positions[:, 0])
        assert np.all(np.isnan(g["deposition_time_ka"][()]))
    with pytest.raises(sedem.InvalidArgumentError, match="cannot create"):
        sedem.RunFile(tmp_path / "no" / "dir" / "x.h5", sim)
