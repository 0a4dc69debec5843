"""Errors: C status codes become SedemError subclasses carrying the status name and the library's
message; bad input from Python is a clear ValueError / TypeError naming the argument; and a
failed call changes nothing."""
import numpy as np
import pytest

import sedem
from sedem import capi
from sedem.errors import error_from_status


def snapshot(sim):
    """Everything the tests below might change."""
    return (sim.disc_count, sim.material_count, sim.body_count, sim.segment_count, sim.time,
            sim.ids.tolist(), sim.positions.tolist(), sim.radii.tolist(), sim.materials.tolist())


@pytest.fixture
def sim():
    with sedem.Simulation(effects=[]) as s:
        m = s.add_material()
        s.add_discs([[0.0, 0.0], [5.0, 0.0]], [1.0, 1.5], m)
        yield s


def test_status_becomes_exception_with_name_and_message(sim):
    before = snapshot(sim)
    with pytest.raises(sedem.InvalidArgumentError) as info:
        sim.add_material(density=-3.0)
    e = info.value
    assert isinstance(e, sedem.SedemError) and isinstance(e, ValueError)
    assert e.status == capi.ERR_INVALID_ARGUMENT == 2
    assert e.status_name == "SEDEM_ERR_INVALID_ARGUMENT"
    assert "density" in e.message and e.message
    assert str(e) == f"SEDEM_ERR_INVALID_ARGUMENT: {e.message}"
    assert sim.last_error == e.message            # sedem_last_error(sim)
    assert snapshot(sim) == before


def test_unknown_ids(sim):
    before = snapshot(sim)
    with pytest.raises(sedem.UnknownIdError, match="material") as info:
        sim.add_discs([[20.0, 0.0]], 1.0, 7)
    assert isinstance(info.value, LookupError)
    with pytest.raises(sedem.UnknownIdError):
        sim.remove_discs([0, 99])                  # all or nothing
    with pytest.raises(sedem.SedemError):
        sim.remove_discs([1, 1])                   # repeated id
    with pytest.raises(sedem.UnknownIdError):
        sim.add_polyline(5, [[0, 0], [1, 0]])
    assert snapshot(sim) == before


def test_nan_and_bad_values_refused_and_nothing_changed(sim):
    before = snapshot(sim)
    with pytest.raises(sedem.InvalidArgumentError, match="finite"):
        sim.add_discs([[20.0, 0.0], [30.0, np.nan]], 1.0, 0)
    with pytest.raises(sedem.InvalidArgumentError):
        sim.add_discs([[20.0, 0.0]], -1.0, 0)
    with pytest.raises(sedem.InvalidArgumentError):
        sim.add_discs([[2e4, 0.0]], 1.0, 0)        # outside the domain box
    with pytest.raises(sedem.InvalidArgumentError):
        sim.advance(np.nan)
    with pytest.raises(sedem.InvalidArgumentError):
        sim.surface_profile([0.0, np.inf])
    assert snapshot(sim) == before


def test_wrong_lengths_and_shapes_name_the_argument(sim):
    before = snapshot(sim)
    with pytest.raises(ValueError, match=r"radius: expected a scalar or 2 values"):
        sim.add_discs([[20, 0], [30, 0]], [1.0, 1.0, 1.0], 0)
    with pytest.raises(ValueError, match=r"material: expected a scalar or 2 values"):
        sim.add_discs([[20, 0], [30, 0]], 1.0, [0])
    with pytest.raises(ValueError, match=r"xy: expected an array of shape \(n, 2\), got shape \(2,\)"):
        sim.add_discs([20, 0], 1.0, 0)
    with pytest.raises(ValueError, match=r"xy: .*got shape \(1, 3\)"):
        sim.add_discs([[20, 0, 1]], 1.0, 0)
    with pytest.raises(ValueError, match="velocity"):
        sim.add_discs([[20, 0], [30, 0]], 1.0, 0, velocity=[[0, 0]])
    with pytest.raises(ValueError, match="xy"):
        sim.add_polyline(0, [0, 1, 2, 3])
    with pytest.raises(ValueError, match="pivot"):
        sim.set_body_motion(0, velocity=(1, 0), pivot=(0, 0, 0))
    with pytest.raises(ValueError, match="x: expected a 1-D array"):
        sim.surface_profile([[0.0, 1.0]])
    assert snapshot(sim) == before


def test_wrong_dtypes_are_converted_or_refused(sim):
    before = snapshot(sim)
    with pytest.raises(TypeError, match="xy: expected real numbers"):
        sim.add_discs([["a", "b"]], 1.0, 0)
    with pytest.raises(TypeError, match="material: expected integers"):
        sim.add_discs([[20.0, 0.0]], 1.0, 0.5)
    with pytest.raises(TypeError, match="ids: expected integer ids"):
        sim.remove_discs([0.0])
    with pytest.raises(ValueError, match="non-negative"):
        sim.remove_discs([-1])
    with pytest.raises(TypeError):
        sim.add_discs([[20.0, 0.0]], 1.0 + 2.0j, 0)
    assert snapshot(sim) == before
    # float32, int and big-endian arrays are converted once to float64.
    xy = np.array([[20.0, 0.0]], dtype=">f4")
    ids = sim.add_discs(xy, np.float32(1.25), np.int16(0))
    assert sim.positions[-1].tolist() == [20.0, 0.0]
    assert sim.radii[-1] == 1.25 and ids.tolist() == [2]


def test_unknown_names_and_options(sim):
    with pytest.raises(ValueError, match="unknown field 'colour'; known: position"):
        sim.get_field("colour")
    with pytest.raises(ValueError, match="unknown field"):
        sim.get_field(99)
    with pytest.raises(TypeError, match="unknown option 'densty'; known: density"):
        sim.add_material(densty=2000.0)
    with pytest.raises(TypeError, match="unknown option 'gravty'"):
        sedem.Simulation(gravty=(0, 1))
    with pytest.raises(ValueError, match="unknown effect 'spin'"):
        sedem.Simulation(effects=["spin"])
    with pytest.raises(ValueError, match="gravity"):
        sedem.Simulation(gravity=(0.0, 1.0, 2.0))
    with pytest.raises(TypeError, match="threads"):
        sedem.Simulation(threads=1.5)
    with pytest.raises(ValueError, match="unknown placement"):
        sim.add_package(100.0, placement="beach")
    with pytest.raises(sedem.EffectOffError, match="ROTATION"):
        sim.get_field("angle")
    body = sim.add_body(0.5)
    with pytest.raises(sedem.EffectOffError, match="BODY_MOTION"):
        sim.set_body_motion(body, velocity=(1.0, 0.0))


def test_creation_errors_use_the_thread_message():
    with pytest.raises(sedem.InvalidArgumentError, match="domain"):
        sedem.Simulation(domain_min=(10.0, 10.0), domain_max=(0.0, 0.0))
    assert "domain" in capi.last_error(None)


def test_missing_and_bad_scene_files(tmp_path):
    missing = tmp_path / "no" / "scene.yaml"
    with pytest.raises(FileNotFoundError) as info:
        sedem.Scene.from_file(missing)
    assert info.value.filename == str(missing)
    unreadable = tmp_path / "dir.yaml"
    unreadable.mkdir()
    with pytest.raises(sedem.InvalidArgumentError, match="not a regular file"):
        sedem.Scene.from_file(unreadable)
    bad = "materials:\n  - {name: g, density: -3}\nbodies: []\n"
    with pytest.raises(sedem.InvalidArgumentError) as info:
        sedem.Scene.from_text(bad, name="bad.yaml")
    assert "bad.yaml:2" in info.value.message and "density" in info.value.message
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    with pytest.raises(sedem.InvalidArgumentError, match="bad.yaml:2"):
        sedem.Scene.from_file(str(path))
    with pytest.raises(ValueError, match="NUL"):
        sedem.Scene.from_text("a\0b")
    with pytest.raises(TypeError, match="Scene.from_file"):
        sedem.Scene()


def test_scene_calls_need_a_scene(sim):
    with pytest.raises(sedem.WrongOrderError, match="scene"):
        capi.scene_run_until(sim.handle, 1.0)
    with pytest.raises(sedem.WrongOrderError):
        capi.scene_get_time(sim.handle)


def test_low_level_errors():
    with pytest.raises(sedem.NullArgumentError, match="sedem_add_body"):
        capi.add_body(None, 0.5)
    h = capi.create(capi.options())
    try:
        capi.add_material(h, capi.material())
        capi.add_discs(h, np.zeros((3, 2)) + [[0, 0], [5, 0], [10, 0]], np.ones(3),
                       np.zeros(3, np.int32), np.zeros((0, 2)))
        with pytest.raises(sedem.BufferTooSmallError, match="needed"):
            capi.get_field(h, capi.FIELD_POSITION, 5)
        with pytest.raises(ValueError, match="radii and xy differ"):
            capi.add_discs(h, np.zeros((2, 2)), np.ones(3), np.zeros(2, np.int32), np.zeros((0, 2)))
        with pytest.raises(sedem.WrongOrderError):
            capi.get_time_step(capi.create(capi.options()))  # no discs yet
    finally:
        capi.destroy(h)


def test_closed_simulation_is_refused():
    sim = sedem.Simulation()
    sim.close()
    with pytest.raises(ValueError, match="closed"):
        sim.disc_count
    with pytest.raises(ValueError, match="closed"):
        sim.step()


def test_every_status_has_its_class():
    classes = {1: sedem.NullArgumentError, 2: sedem.InvalidArgumentError, 3: sedem.UnknownIdError,
               4: sedem.BufferTooSmallError, 5: sedem.WrongOrderError, 6: sedem.UnstableTimeStepError,
               7: sedem.EffectOffError, 8: sedem.OutOfMemoryError, 9: sedem.InternalError,
               10: sedem.InstabilityError}
    for status, cls in classes.items():
        e = error_from_status(status, capi.status_name(status), "msg")
        assert type(e) is cls and e.status == status and e.status_name == capi.status_name(status)
    e = error_from_status(99, "SEDEM_STATUS_UNKNOWN", "later status")
    assert type(e) is sedem.SedemError and e.status == 99
