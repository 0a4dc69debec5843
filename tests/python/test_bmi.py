"""The BMI 2.0 face (sedem.bmi.BmiSedem) on the small delta scene of conftest.py (a 2 km basin,
packages every 10 ka, 40 ka): time bookkeeping, inputs reaching the run, outputs equal to the
Pythonic layer's, buffer sizes, grids, and the errors of bad calls."""
import math
import subprocess
import sys

import numpy as np
import pytest

import sedem
from conftest import SCENE

bmipy = pytest.importorskip("bmipy")
from sedem.bmi import BmiSedem  # noqa: E402

SEA = "sea_water_surface__elevation"
SUPPLY = "channel_exit_water_sediment~bedload__volume-per-width_rate"
SURFACE = "sea_bottom_surface__elevation"
BEDROCK = "bedrock_surface__elevation"
THICKNESS = "sea_bottom_sediment__thickness"
AGE = "sediment_particle_deposition__age"
DEPTH = "sediment_particle_deposition__depth"
IDS = "sediment_particle__identification_number"
RADIUS = "sediment_particle__radius"
SHEAR = "sediment_particle__cumulative_max_shear_strain"


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE)
    return str(path)


@pytest.fixture
def bmi(scene_file):
    b = BmiSedem()
    b.initialize(scene_file)
    yield b
    b.finalize()


def value(b, name):
    out = np.empty(b.get_var_nbytes(name) // b.get_var_itemsize(name), dtype=b.get_var_type(name))
    assert b.get_value(name, out) is out
    return out


def new_package(b):
    """Mask of the discs of the package placed at the current time."""
    return b.get_value(AGE, np.empty(b.get_grid_size(1))) == 0.0


def test_import_sedem_needs_no_bmipy():
    code = ("import sys; sys.modules['bmipy'] = None\n"
            "import sedem\n"
            "assert 'sedem.bmi' not in sys.modules\n"
            "try:\n    import sedem.bmi\nexcept ImportError as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "needs the bmipy package" in out.stdout


def test_is_a_bmipy_bmi(bmi):
    assert isinstance(bmi, bmipy.Bmi)
    assert bmi.get_component_name() == "sedem"
    assert bmi.get_input_var_names() == (SEA, SUPPLY)
    outs = bmi.get_output_var_names()
    assert isinstance(outs, tuple) and {SEA, SUPPLY, SURFACE, BEDROCK, AGE, DEPTH} <= set(outs)
    assert SHEAR not in outs                     # no cumulative_strain effect in this scene
    assert bmi.get_input_item_count() == 2 and bmi.get_output_item_count() == len(outs)


def test_time_bookkeeping(bmi):
    assert (bmi.get_start_time(), bmi.get_end_time(), bmi.get_time_step()) == (0.0, 40000.0, 10000.0)
    assert bmi.get_time_units() == "yr"
    s = bmi.scene
    # initialize runs to 0 ka: the first package is there
    assert bmi.get_current_time() == 0.0 and s.time_ka == 0.0
    assert s.disc_count > 0 and set(s.deposition_times) == {0.0}
    bmi.update()
    assert bmi.get_current_time() == 10000.0 and s.time_ka == 10.0
    assert set(s.deposition_times) == {0.0, 10.0}
    bmi.update_until(12345.5)                    # exact, between package times
    assert bmi.get_current_time() == 12345.5
    assert s.time_ka == pytest.approx(12.3455, abs=1e-12)
    bmi.update()                                 # to the next package time, not now + dt
    assert bmi.get_current_time() == 20000.0 and s.time_ka == 20.0
    assert set(s.deposition_times) == {0.0, 10.0, 20.0}
    bmi.update_until(20000.0)                    # now: nothing to do
    assert s.time_ka == 20.0
    for bad in (19999.0, 40000.5, math.nan, math.inf):
        with pytest.raises(ValueError):
            bmi.update_until(bad)
    assert bmi.get_current_time() == 20000.0 and s.time_ka == 20.0
    bmi.update_until(40000.0)
    assert bmi.get_current_time() == 40000.0 and s.time_ka == 40.0
    assert set(s.deposition_times) == {0.0, 10.0, 20.0, 30.0}   # none at the end time
    with pytest.raises(RuntimeError, match="end time"):
        bmi.update()


def test_updates_are_the_scene_schedule(bmi):
    bmi.update()
    bmi.update()
    with sedem.Scene.from_text(SCENE, "same") as ref:
        ref.run_until(20.0)
        np.testing.assert_array_equal(bmi.scene.positions, ref.positions)
        np.testing.assert_array_equal(value(bmi, SURFACE), ref.surface_profile(bmi.get_grid_x(0, np.empty(101))))


def test_sea_level_set_through_bmi_is_what_the_run_uses(scene_file):
    heights = {}
    for sl in (-20.0, 20.0):
        b = BmiSedem()
        b.initialize(scene_file)
        b.set_value(SEA, np.array([sl]))
        assert b.scene.sea_level_m == sl and value(b, SEA)[0] == sl
        b.update()
        assert b.scene.sea_level_m == sl             # held: the scene's 0.5 m/ka rate is off
        assert value(b, SEA)[0] == sl
        new = new_package(b)
        depth = value(b, DEPTH)[new]
        assert new.sum() > 0 and np.all(depth > 0)   # placed below the sea level set
        heights[sl] = sl - depth                     # centre heights at deposition
        b.finalize()
    assert heights[20.0].max() > -20.0 > heights[-20.0].max()


def test_supply_set_through_bmi_changes_the_next_package(scene_file):
    areas = {}
    for rate in (1.0, 3.0):                          # m2/yr; the scene has 1000 m2/ka
        b = BmiSedem()
        b.initialize(scene_file)
        b.set_value(SUPPLY, np.array([rate], dtype=np.float32))
        assert b.scene.supply_rate == pytest.approx(rate * 1000.0)
        assert value(b, SUPPLY)[0] == pytest.approx(rate)
        b.update()
        r = value(b, RADIUS)[new_package(b)]
        areas[rate] = float(np.sum(np.pi * r ** 2))
        b.finalize()
    one_disc = math.pi * 30.0 ** 2                   # the largest disc of the scene
    for rate, area in areas.items():
        assert abs(area - rate * 1000.0 * 10.0) < 2 * one_disc, areas


def test_area_balance_outputs_add_up(scene_file):
    """A host that overfills the basin (sea level held at 0: 140,000 m^2 below it) reads where
    its supply went: supplied = placed + unplaced, to within the carry-over of one disc."""
    b = BmiSedem()
    b.initialize(scene_file)
    b.set_value(SEA, np.array([0.0]))
    b.set_value(SUPPLY, np.array([20.0]))            # m2/yr: 200,000 m2 a package
    b.update()
    b.update()
    supplied, placed, unplaced = (value(b, "delta_sediment~" + q + "__area")[0]
                                  for q in ("supplied", "placed", "unplaced"))
    assert b.get_var_units("delta_sediment~unplaced__area") == "m2"
    assert unplaced > 0.0 and placed < 140000.0
    assert abs(supplied - placed - unplaced) < 2 * math.pi * 30.0 ** 2
    assert supplied == pytest.approx(b.scene.area_balance.supplied_m2)
    b.finalize()


def test_profile_is_the_surface_profile_at_the_grid_nodes(bmi):
    assert (bmi.get_grid_type(0), bmi.get_grid_rank(0)) == ("uniform_rectilinear", 1)
    shape = np.empty(1, dtype=np.int32)
    spacing, origin = np.empty(1), np.empty(1)
    assert bmi.get_grid_shape(0, shape) is shape
    assert bmi.get_grid_spacing(0, spacing) is spacing and bmi.get_grid_origin(0, origin) is origin
    # the basement spans x = -500..1500 m; spacing = the smallest radius (20 m)
    assert (shape[0], spacing[0], origin[0]) == (101, 20.0, -500.0)
    assert bmi.get_grid_size(0) == bmi.get_grid_node_count(0) == 101
    x = origin[0] + spacing[0] * np.arange(shape[0])
    np.testing.assert_array_equal(bmi.get_grid_x(0, np.empty(101)), x)
    for _ in range(2):
        s = bmi.scene
        np.testing.assert_array_equal(value(bmi, SURFACE), s.surface_profile(x))
        base = sedem.surface_profile_of(x, segments=s.segments)
        np.testing.assert_array_equal(value(bmi, BEDROCK), base)
        np.testing.assert_array_equal(value(bmi, THICKNESS), s.surface_profile(x) - base)
        bmi.update()
    assert value(bmi, THICKNESS).max() > 20.0 and value(bmi, THICKNESS).min() >= 0.0
    edges = np.empty(2 * bmi.get_grid_edge_count(0), dtype=np.int32)
    np.testing.assert_array_equal(bmi.get_grid_edge_nodes(0, edges)[:4], [0, 1, 1, 2])


def test_disc_grid_follows_the_discs(bmi):
    assert (bmi.get_grid_type(1), bmi.get_grid_rank(1)) == ("unstructured", 2)
    assert bmi.get_grid_edge_count(1) == 0 and bmi.get_grid_face_count(1) == 0
    sizes = []
    for _ in range(3):
        s = bmi.scene
        n = s.disc_count
        sizes.append(n)
        assert bmi.get_grid_size(1) == bmi.get_grid_node_count(1) == n
        xz = s.positions
        np.testing.assert_array_equal(bmi.get_grid_x(1, np.empty(n)), xz[:, 0])
        np.testing.assert_array_equal(bmi.get_grid_y(1, np.empty(n)), xz[:, 1])
        np.testing.assert_array_equal(value(bmi, IDS), s.ids.astype(np.int64))
        np.testing.assert_array_equal(value(bmi, RADIUS), s.radii)
        np.testing.assert_array_equal(value(bmi, AGE), bmi.get_current_time() - 1000.0 * s.deposition_times)
        np.testing.assert_array_equal(value(bmi, DEPTH), s.disc_record("deposition_depth"))
        assert bmi.get_var_nbytes(RADIUS) == 8 * n
        bmi.update()
    assert sizes[0] < sizes[1] < sizes[2]
    assert (bmi.get_grid_type(2), bmi.get_grid_rank(2), bmi.get_grid_size(2)) == ("scalar", 0, 1)


def test_nbytes_itemsize_and_type_agree(bmi):
    bmi.update()
    for name in bmi.get_output_var_names():
        dtype = np.dtype(bmi.get_var_type(name))
        assert bmi.get_var_itemsize(name) == dtype.itemsize
        n = bmi.get_grid_size(bmi.get_var_grid(name))
        assert bmi.get_var_nbytes(name) == n * dtype.itemsize > 0
        assert bmi.get_var_location(name) == "node"
        assert isinstance(bmi.get_var_units(name), str)
        dest = np.full(n, 7, dtype=dtype)
        assert bmi.get_value(name, dest) is dest
        with pytest.raises(ValueError):
            bmi.get_value(name, np.empty(n + 1, dtype=dtype))
    assert bmi.get_var_units(SUPPLY) == "m2 yr-1" and bmi.get_var_units(AGE) == "yr"


def test_values_at_indices(bmi):
    bmi.update()
    r = value(bmi, RADIUS)
    inds = np.array([3, 0, len(r) - 1])
    dest = np.empty(3)
    assert bmi.get_value_at_indices(RADIUS, dest, inds) is dest
    np.testing.assert_array_equal(dest, r[inds])
    with pytest.raises(IndexError):
        bmi.get_value_at_indices(RADIUS, np.empty(1), np.array([len(r)]))
    with pytest.raises(IndexError):
        bmi.get_value_at_indices(RADIUS, np.empty(1), np.array([-1]))
    bmi.set_value_at_indices(SEA, np.array([0]), np.array([-3.5]))
    assert bmi.scene.sea_level_m == -3.5
    got = np.empty(1)
    assert bmi.get_value_at_indices(SEA, got, np.array([0]))[0] == -3.5
    with pytest.raises(IndexError):
        bmi.set_value_at_indices(SEA, np.array([1]), np.array([0.0]))


def test_bad_calls_raise(bmi, scene_file, tmp_path):
    with pytest.raises(KeyError, match="unknown variable"):
        bmi.get_var_units("land_surface__elevation")
    with pytest.raises(ValueError, match="output variable"):
        bmi.set_value(SURFACE, np.zeros(101))
    with pytest.raises(ValueError, match="1 value"):
        bmi.set_value(SEA, np.zeros(2))
    with pytest.raises(TypeError):
        bmi.set_value(SEA, np.array(["x"]))
    with pytest.raises(sedem.InvalidArgumentError):          # the library refuses NaN ...
        bmi.set_value(SEA, np.array([np.nan]))
    with pytest.raises(sedem.InvalidArgumentError):          # ... and a negative supply
        bmi.set_value(SUPPLY, np.array([-1.0]))
    assert bmi.scene.sea_level_m == 0.0 and bmi.scene.supply_rate == 1000.0   # nothing changed
    with pytest.raises(NotImplementedError):
        bmi.get_value_ptr(SURFACE)
    with pytest.raises(NotImplementedError):
        bmi.get_grid_shape(1, np.empty(2, dtype=np.int32))
    with pytest.raises(NotImplementedError):
        bmi.get_grid_z(1, np.empty(bmi.get_grid_size(1)))
    with pytest.raises(ValueError, match="unknown grid"):
        bmi.get_grid_type(3)

    fresh = BmiSedem()
    with pytest.raises(RuntimeError, match="initialize"):
        fresh.get_current_time()
    with pytest.raises(FileNotFoundError, match="scene file not found"):
        fresh.initialize(str(tmp_path / "missing.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text(SCENE.replace("package_interval_ka: 10", "package_interval: 10"))
    with pytest.raises(sedem.InvalidArgumentError, match=r"bad\.yaml:\d+:\d+: supply\.package_interval"):
        fresh.initialize(str(bad))
    fresh.initialize(scene_file)                             # still usable after a failure
    assert fresh.get_current_time() == 0.0
    fresh.finalize()
    fresh.finalize()                                         # idempotent
    with pytest.raises(RuntimeError):
        fresh.update()


def test_cumulative_strain_listed_with_the_effect(tmp_path):
    path = tmp_path / "strain.yaml"
    path.write_text(SCENE.replace("effects: [viscous_damping]", "effects: [viscous_damping, cumulative_strain]"))
    b = BmiSedem()
    b.initialize(str(path))
    assert SHEAR in b.get_output_var_names()
    b.update()
    np.testing.assert_array_equal(value(b, SHEAR), b.scene.disc_record("cumulative_max_shear"))
    assert np.isfinite(value(b, SHEAR)).sum() > 0
    b.finalize()


def test_schedule_is_the_scenes(bmi):
    s = bmi.scene
    assert (s.duration_ka, s.package_interval_ka, s.profile_spacing_m) == (40.0, 10.0, 20.0)
    assert bmi.get_end_time() == 1000.0 * s.duration_ka
    assert bmi.get_time_step() == 1000.0 * s.package_interval_ka
    assert bmi.get_grid_spacing(0, np.empty(1))[0] == s.profile_spacing_m


def test_basement_motion_through_bmi():
    """A scene with a fault lists its slip rate as an input (m/yr); a host that sets it drives the
    hanging wall from then on. A scene without a fault does not list it."""
    import os
    demo = os.path.join(os.environ.get("SEDEM_SOURCE_DIR", "."), "examples", "scenes", "demo.yaml")
    b = BmiSedem()
    b.initialize(demo)
    slip = "bedrock_fault~normal__slip_rate"
    assert slip in b.get_input_var_names() and slip in b.get_output_var_names()
    assert b.get_var_units(slip) == "m yr-1" and b.get_var_grid(slip) == 2
    assert value(b, slip)[0] == pytest.approx(b.scene.slip_rate / 1000.0)
    b.set_value(slip, np.array([0.004]))          # 4 m/ka
    assert b.scene.slip_rate == pytest.approx(4.0)
    b.update()
    assert b.scene.slip_rate == pytest.approx(4.0)  # held past the scene's schedule
    with pytest.raises(sedem.InvalidArgumentError, match="slip rate"):
        b.set_value(slip, np.array([-1.0]))
    assert "bedrock_block~tilting__rotation_rate" not in b.get_input_var_names()
    b.finalize()


def test_no_basement_inputs_without_fault_or_tilt(bmi):
    names = bmi.get_input_var_names()
    assert "bedrock_fault~normal__slip_rate" not in names
    assert "bedrock_block~tilting__rotation_rate" not in names


def test_column_porosity_and_mean_age(bmi):
    """The column outputs split each disc's area between the profile cells by its chord: the
    cells' solid areas add up to the discs' exactly; porosity = 1 - solid / column; the mean age
    is the area-weighted age."""
    bmi.update()
    s = bmi.scene
    solid, age_area, aged = bmi._column_sums()
    assert solid.sum() == pytest.approx(float(np.sum(np.pi * s.radii ** 2)), rel=1e-12)
    phi = value(bmi, "sea_bottom_sediment__porosity")
    thick = value(bmi, "sea_bottom_sediment__thickness")
    deep = thick > 40.0  # about two disc diameters; one 20 m cell is narrower than a disc
    assert deep.sum() > 5
    assert np.all((phi[deep] > 0.0) & (phi[deep] < 0.6))
    assert 0.1 < phi[deep].mean() < 0.3  # a random disc packing, on average
    np.testing.assert_allclose(phi[deep], 1.0 - solid[deep] / (thick[deep] * bmi.get_grid_spacing(0, np.zeros(1))[0]),
                               rtol=1e-12)
    age = value(bmi, "sea_bottom_sediment__mean_of_deposition_age")
    ok = np.isfinite(age)
    assert ok.sum() > 5
    assert np.all((age[ok] >= -1e-9) & (age[ok] <= bmi.get_current_time() * (1 + 1e-12)))
    total = float(np.sum(age[ok] * aged[ok]))
    ages = bmi.get_current_time() - s.deposition_times * 1000.0
    assert total == pytest.approx(float(np.sum(np.pi * s.radii ** 2 * ages)), rel=1e-9)


def test_initialize_from_checkpoint(scene_file, tmp_path):
    """A component saved through its scene starts again from the checkpoint at its time and goes
    on exactly as the saved one; a checkpoint of a plain simulator is refused."""
    a = BmiSedem()
    a.initialize(scene_file)
    a.update_until(15000.0)
    a.scene.save(tmp_path / "state.h5")
    a.update_until(40000.0)
    b = BmiSedem()
    b.initialize(str(tmp_path / "state.h5"))
    assert b.get_current_time() == 15000.0 and b.get_end_time() == a.get_end_time()
    b.update_until(40000.0)
    assert np.array_equal(b.scene.positions, a.scene.positions)
    assert value(b, "delta_sediment~placed__area") == value(a, "delta_sediment~placed__area")
    a.finalize()
    b.finalize()
    sim = sedem.Simulation()
    sim.save(tmp_path / "plain.h5")
    with pytest.raises(sedem.InvalidArgumentError, match="not of a scene"):
        BmiSedem().initialize(str(tmp_path / "plain.h5"))


def test_coupling_interval_does_not_change_the_run(scene_file):
    """A host stepping at its own odd times ends with the run of one stepping at package times,
    bit for bit (the mechanical clock stays on its step grid)."""
    a, b = BmiSedem(), BmiSedem()
    a.initialize(scene_file)
    b.initialize(scene_file)
    while a.get_current_time() < a.get_end_time():
        a.update()
    for t in (1234.5, 9999.0, 10000.0, 17777.7, 25000.1, 33333.3, 40000.0):
        b.update_until(t)
    assert b.get_current_time() == a.get_current_time() == 40000.0
    assert np.array_equal(a.scene.positions, b.scene.positions)
    assert np.array_equal(a.scene.velocities, b.scene.velocities)
    assert a.scene.step_count == b.scene.step_count
    a.finalize()
    b.finalize()


def test_failed_initialize_keeps_the_running_model(scene_file):
    b = BmiSedem()
    b.initialize(scene_file)
    b.update()
    with pytest.raises(FileNotFoundError):
        b.initialize(scene_file + ".missing")
    assert b.get_current_time() == 10000.0
    b.update()
    b.initialize(scene_file)
    assert b.get_current_time() == 0.0
    b.finalize()
