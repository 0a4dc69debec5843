"""sedem.Simulation against the C API's semantics: exact free fall, ids, array shapes and dtypes,
copies, settling, bodies, time steps, packages, diagnostics."""
import numpy as np
import pytest

import sedem
from sedem import capi
from conftest import G


def test_free_fall_is_exact(free):
    mat = free.add_material()
    ids = free.add_discs([[3.0, 100.0], [-7.0, 50.0]], radius=[1.0, 2.0], material=mat,
                         velocity=[[0.0, 0.0], [2.0, 5.0]])
    assert ids.tolist() == [0, 1]
    t = 2.5
    free.advance(t)
    assert free.time == pytest.approx(t, rel=0, abs=1e-12)
    # Velocity Verlet integrates constant gravity exactly (to rounding).
    want_xy = np.array([[3.0, 100.0 - 0.5 * G * t * t], [-7.0 + 2.0 * t, 50.0 + 5.0 * t - 0.5 * G * t * t]])
    want_v = np.array([[0.0, -G * t], [2.0, 5.0 - G * t]])
    np.testing.assert_allclose(free.positions, want_xy, rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(free.velocities, want_v, rtol=1e-12, atol=1e-10)
    # Forces of the last step: gravity only, m g.
    np.testing.assert_allclose(free.forces[:, 1], -free.masses * G, rtol=1e-12)
    np.testing.assert_allclose(free.masses, 2200.0 * np.pi * np.array([1.0, 4.0]), rtol=1e-14)


def test_same_numbers_as_the_low_level_calls(free):
    """The Pythonic layer adds nothing to the C results: the same run through sedem.capi is
    bitwise identical."""
    opt = capi.options()
    opt.effects = 0
    opt.domain_min = (-1000.0, -1000.0)
    opt.domain_max = (1000.0, 1000.0)
    h = capi.create(opt)
    try:
        mat = capi.add_material(h, capi.material())
        capi.add_discs(h, np.array([[0.0, 10.0], [4.0, 10.5]]), np.array([1.0, 1.5]),
                       np.array([mat, mat], dtype=np.int32), np.zeros((0, 2)))
        capi.advance(h, 0.75)
        low, needed = capi.get_field(h, capi.FIELD_POSITION, 4)
        assert needed == 4
    finally:
        capi.destroy(h)
    mat = free.add_material()
    free.add_discs([[0.0, 10.0], [4.0, 10.5]], [1.0, 1.5], mat)
    free.advance(0.75)
    assert np.array_equal(free.positions.ravel(), low)


def test_ids_ascending_shapes_dtypes_and_copies(free):
    mat = free.add_material()
    assert free.add_discs([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]], 1.0, mat).tolist() == [0, 1, 2]
    ids = free.add_discs(np.array([[30, 0], [40, 0]]), np.array([1, 2]), np.int64(mat))  # ints convert
    assert ids.dtype == np.uint64 and ids.tolist() == [3, 4]
    free.remove_discs([1])
    free.remove_discs(np.uint64(3))
    assert free.ids.tolist() == [0, 2, 4]          # ascending, never reused
    assert free.add_discs([[50.0, 0.0]], 1.0, mat).tolist() == [5]
    pos, r = free.positions, free.radii
    assert pos.shape == (4, 2) and pos.dtype == np.float64 and pos.flags.c_contiguous
    assert r.shape == (4,) and r.dtype == np.float64
    assert free.velocities.shape == (4, 2) and free.forces.shape == (4, 2)
    assert free.creation_times.shape == (4,) and free.masses.shape == (4,)
    assert free.ids.dtype == np.uint64 and free.materials.dtype == np.int32
    assert free.materials.tolist() == [mat] * 4
    np.testing.assert_array_equal(pos[:, 0], [0.0, 20.0, 40.0, 50.0])
    np.testing.assert_array_equal(r, [1.0, 1.0, 2.0, 1.0])
    # Getters return copies: changing one changes nothing else, and it outlives the simulator.
    pos[:] = -1.0
    assert free.positions[0, 0] == 0.0
    kept = free.positions
    free.close()
    assert kept[1, 0] == 20.0
    assert free.closed


def test_get_field_by_name_enum_and_value(free):
    mat = free.add_material()
    free.add_discs([[0.0, 0.0], [5.0, 0.0]], [1.0, 2.0], mat)
    np.testing.assert_array_equal(free.get_field("radius"), [1.0, 2.0])
    np.testing.assert_array_equal(free.get_field(sedem.Field.RADIUS), [1.0, 2.0])
    np.testing.assert_array_equal(free.get_field(int(capi.FIELD_POSITION)), free.positions)
    np.testing.assert_array_equal(free.get_field("CREATION_TIME"), [0.0, 0.0])


def test_empty_simulation_arrays(free):
    assert free.positions.shape == (0, 2)
    assert free.radii.shape == (0,)
    assert free.ids.shape == (0,)
    assert free.segments.shape == (0, 4)
    assert free.disc_count == 0 and free.lost_count == 0


def test_rotation_fields_with_rotation():
    with sedem.Simulation(effects=["rotation"]) as sim:
        assert sim.effects == sedem.Effect.ROTATION
        mat = sim.add_material()
        sim.add_discs([[0.0, 0.0]], 1.0, mat)
        assert sim.get_field("angle").shape == (1,)
        assert sim.get_field("angular_velocity")[0] == 0.0


def test_rolling_resistance_holds_a_disc_on_a_slope():
    """A disc on a slope of tan(theta) = 0.8 mu_r stays put with rolling resistance and rolls
    away without it (docs/physics.md); the effect needs rotation and the coefficients need it."""
    theta = np.arctan(0.8 * 0.2)
    moved = {}
    for mu_r in (0.0, 0.2):
        with sedem.Simulation(effects=["rotation", "rolling_resistance", "normal_dashpot"],
                              domain_min=(-100.0, -100.0), domain_max=(5000.0, 1000.0)) as sim:
            mat = sim.add_material(normal_stiffness=1e9, shear_stiffness=1e9 * 2 / 7, friction=0.8,
                                   normal_damping_ratio=0.7, rolling_friction=mu_r)
            b = sim.add_body(0.8)
            sim.set_body_rolling_friction(b, mu_r)
            sim.add_polyline(b, [[0.0, 0.0], [4000.0 * np.cos(theta), 4000.0 * np.sin(theta)]])
            s0 = 50.0
            sim.add_discs([[s0 * np.cos(theta) - np.sin(theta), s0 * np.sin(theta) + np.cos(theta)]], 1.0, mat)
            sim.advance(5.0)
            moved[mu_r] = float(np.hypot(*(sim.positions[0] - [s0 * np.cos(theta) - np.sin(theta),
                                                                s0 * np.sin(theta) + np.cos(theta)])))
    assert moved[0.2] < 0.01
    assert moved[0.0] > 10.0  # 2/3 g sin(theta) t^2 / 2 = 12.8 m
    with pytest.raises(sedem.InvalidArgumentError, match="needs SEDEM_EFFECT_ROTATION"):
        sedem.Simulation(effects=["rolling_resistance"])
    with sedem.Simulation(effects=["rotation"]) as sim:
        with pytest.raises(sedem.InvalidArgumentError, match="ROLLING_RESISTANCE is off"):
            sim.add_material(rolling_friction=0.1)
        b = sim.add_body(0.5)
        with pytest.raises(sedem.InvalidArgumentError, match="ROLLING_RESISTANCE is off"):
            sim.set_body_rolling_friction(b, 0.1)


def test_bonds_break_in_tension_and_are_recorded():
    """Two discs flying apart at v stretch their bond to sqrt(K_n m_red) v (docs/physics.md); a
    strength of half that breaks in tension, reported by the counts and the break record."""
    kn, v = 1e9, 0.2
    m_red = 0.5 * 2200.0 * np.pi
    strength = 0.5 * np.sqrt(kn * m_red) * v
    with sedem.Simulation(effects=["bonds"], gravity=(0.0, 0.0)) as sim:
        mat = sim.add_material(normal_stiffness=kn, shear_stiffness=kn * 2 / 7)
        ids = sim.add_discs([[-1.0, 0.0], [1.0, 0.0]], 1.0, mat, velocity=[[-0.5 * v, 0.0], [0.5 * v, 0.0]])
        assert sim.bond_touching(ids[:1], tensile_strength=strength, shear_strength=1e30) == 1
        bonds = sim.get_bonds()
        assert bonds["ids"].shape == (1, 2) and bonds["ids"].dtype == np.uint64
        assert list(bonds["ids"][0]) == list(ids)
        with pytest.raises(sedem.InvalidArgumentError, match="already bonded"):
            sim.add_bonds(ids[1:], ids[:1], tensile_strength=1.0, shear_strength=1.0)
        with pytest.raises(ValueError, match="differ in length"):
            sim.add_bonds(ids, ids[:1], tensile_strength=1.0, shear_strength=1.0)
        sim.advance(0.05)
        assert sim.bond_counts == (0, 1, 0)
        br = sim.get_bond_breaks()
        assert br["mode"][0] == capi.BOND_BROKE_IN_TENSION
        # Found at the first step past the strength: at most one step's stretch K_n v dt above it.
        assert strength <= br["force"][0] <= strength + kn * v * sim.time_step
        assert abs(br["xy"][0, 0]) < 1e-9 and br["xy"].shape == (1, 2)
        assert sim.get_bond_breaks(first=1)["time"].shape == (0,)
        assert sim.get_bonds()["tension"].shape == (0,)
    with sedem.Simulation() as sim:
        sim.add_material()
        ids = sim.add_discs([[-1.0, 0.0], [1.0, 0.0]], 1.0, 0)
        with pytest.raises(sedem.EffectOffError, match="SEDEM_EFFECT_BONDS"):
            sim.add_bonds(ids[:1], ids[1:], tensile_strength=1.0, shear_strength=1.0)


def test_a_few_discs_settle_on_the_floor(box):
    xy = [[-20.0 + 8.0 * k, 3.0 + 2.5 * (k % 2)] for k in range(6)]
    box.add_discs(xy, radius=[1.5, 2.0, 1.5, 2.0, 1.5, 2.0], material=0)
    box.advance(30.0)
    pos, r, v = box.positions, box.radii, box.velocities
    assert np.all(np.abs(v) < 1e-2)                          # at rest
    np.testing.assert_allclose(pos[:, 1], r, rtol=0, atol=0.02)  # on the floor, small overlap
    d = box.diagnostics()
    assert isinstance(d, sedem.Diagnostics)
    assert d.boundary_contact_count == 6
    assert d.dissipation_tracked is False and np.isnan(d.dissipated_energy)
    assert d.max_overlap_ratio < 0.02
    assert box.step_count > 0 and box.time == pytest.approx(30.0)


def test_bodies_segments_motion_and_pose():
    with sedem.Simulation(effects=["body_motion"], gravity=(0.0, 0.0)) as sim:
        b0 = sim.add_body(0.3)
        b1 = sim.add_body(0.0)
        assert (b0, b1) == (0, 1) and sim.body_count == 2
        assert sim.add_polyline(b0, [[0, 0], [10, 0], [10, 10]]) == 0
        assert sim.add_polyline(b1, [[20, 0], [30, 0], [30, 10]], closed=True) == 2
        assert sim.segment_count == 5
        np.testing.assert_array_equal(sim.segments[:2], [[0, 0, 10, 0], [10, 0, 10, 10]])
        sim.add_material()
        sim.add_discs([[100.0, 100.0]], 1.0, 0)
        sim.set_body_motion(b1, velocity=(2.0, 0.0))
        sim.advance(1.5)
        pose = sim.body_pose(b1)
        assert pose.angle == 0.0
        np.testing.assert_allclose(pose.offset, [3.0, 0.0], rtol=1e-12)
        np.testing.assert_allclose(sim.segments[2], [23.0, 0.0, 33.0, 0.0], rtol=1e-12)
        assert sim.body_pose(b0).offset.tolist() == [0.0, 0.0]


def test_time_step_explicit_automatic_and_limit(free):
    mat = free.add_material()
    free.add_discs([[0.0, 0.0]], 1.0, mat)
    auto = free.time_step
    limit = free.time_step_limit
    assert 0 < auto < limit
    free.time_step = 0.5 * limit
    assert free.time_step == 0.5 * limit
    with pytest.raises(sedem.UnstableTimeStepError):
        free.time_step = 2.0 * limit
    assert free.time_step == 0.5 * limit               # unchanged
    free.time_step = 0.0
    assert free.time_step == auto
    free.step(10)
    assert free.step_count == 10
    free.step(0)
    assert free.step_count == 10


def test_add_package_fills_below_sea_level():
    with sedem.Simulation(domain_min=(-100.0, -300.0), domain_max=(2100.0, 300.0)) as sim:
        sim.add_material()
        b = sim.add_body(0.5)
        sim.add_polyline(b, [[0, 200], [0, -100], [2000, -100], [2000, 200]])
        res = sim.add_package(20000.0, seed=3)
        assert isinstance(res, sedem.PackageResult) and res.complete
        assert res.placed == sim.disc_count > 50
        assert res.area_placed >= 20000.0
        pos, r = sim.positions, sim.radii
        assert np.all(pos[:, 1] + r <= 1e-9)            # wholly below sea level 0
        res2 = sim.add_package(5000.0, placement="wave_base", wave_base=40.0, x_range=(800, 1600),
                               radius_mean=0.0)
        assert res2.complete
        assert sim.ids[-1] == res.placed + res2.placed - 1


def test_energy_tracking_diagnostics():
    with sedem.Simulation(effects=sedem.Effect.VISCOUS_DAMPING | sedem.Effect.ENERGY_TRACKING,
                          viscous_damping=100.0) as sim:
        sim.add_material()
        sim.add_discs([[0.0, 0.0]], 1.0, 0, velocity=[[1.0, 0.0]])
        sim.advance(1.0)
        d = sim.diagnostics()
        assert d.dissipation_tracked is True
        assert d.dissipated_energy > 0.0
        assert d.kinetic_energy > 0.0


def test_struct_proxies_start_from_the_c_defaults():
    o = capi.options()
    assert o.struct_size > 0
    assert o.effects == capi.EFFECT_VISCOUS_DAMPING
    assert o.gravity == (0.0, -9.81)
    assert o.domain_min == (-1e4, -1e4)
    m = capi.material()
    assert (m.density, m.normal_stiffness, m.friction) == (2200.0, 1e10, 0.5)
    p = capi.package()
    assert (p.radius_min, p.radius_max, p.radius_mean) == (6.25, 15.625, 7.71)
    assert sedem.__version__ == capi.version_string()
    assert sedem.abi_version == capi.ABI_VERSION


def test_repr_and_context_manager():
    with sedem.Simulation() as sim:
        assert "discs=0" in repr(sim)
    assert "closed" in repr(sim)
    sim.close()  # idempotent


def test_accuracy_presets_set_the_time_step_factor():
    def dt(**kw):
        with sedem.Simulation(effects=[], **kw) as sim:
            m = sim.add_material(density=2200.0)
            sim.add_discs([[0.0, 0.0]], radius=1.0, material=m)
            return sim.time_step
    base = dt()  # the default factor 0.1
    assert dt(accuracy="reference") == base
    assert dt(accuracy=sedem.Accuracy.STANDARD) == pytest.approx(3 * base, rel=1e-12)
    assert dt(accuracy="draft") == pytest.approx(5 * base, rel=1e-12)
    assert dt(accuracy="draft", time_step_safety=0.2) == pytest.approx(2 * base, rel=1e-12)
    with pytest.raises(ValueError, match="unknown accuracy preset"):
        sedem.Simulation(accuracy="sloppy")


def test_ctrl_c_stops_a_long_advance_at_a_whole_step():
    """A signal whose handler raises (Ctrl-C's KeyboardInterrupt; here SIGALRM from an interval
    timer, as the call holds the GIL and no Python thread could run) stops a long advance within
    a few tenths of a second, the simulator consistent and usable."""
    import signal
    import time

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    sim = sedem.Simulation(effects=["viscous_damping"], viscous_damping=1.0, domain_min=(-5, -5), domain_max=(5, 5))
    m = sim.add_material(density=2000, normal_stiffness=1e6, shear_stiffness=2e5, friction=0.5)
    sim.add_polyline(sim.add_body(0.5), [(-4, 0), (4, 0)])
    sim.add_discs([(x * 0.25, 0.5) for x in range(-8, 8)], radius=0.1, material=m)
    old = signal.signal(signal.SIGALRM, interrupt)
    try:
        start = time.monotonic()
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        with pytest.raises(KeyboardInterrupt):
            sim.advance(1.0e6)   # hours of stepping without the interrupt
        assert time.monotonic() - start < 5.0
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    t = sim.time
    assert 0.0 < t < 1.0e6
    sim.advance(0.5)
    assert sim.time > t
