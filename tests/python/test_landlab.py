"""The Landlab component (sedem.landlab.DeltaFront) on the small delta scene of conftest.py
(a 2 km basin from x = -500 to 1500 m, packages every 10 ka, 40 ka): Landlab's component
metadata conventions, the fields it creates and writes, topography equal to Scene.surface_profile
at the nodes' x, sea level and supply from the grid reaching the run, and time bookkeeping."""
import math
import warnings
import subprocess
import sys

import numpy as np
import pytest

import sedem
from conftest import SCENE

landlab = pytest.importorskip("landlab")
from landlab import FieldError, RasterModelGrid  # noqa: E402

from sedem.landlab import DeltaFront  # noqa: E402

SEA = "sea_level__elevation"
SUPPLY = "channel_exit_water_sediment~bedload__volume-per-width_rate"
TOPO = "topographic__elevation"
BEDROCK = "bedrock__elevation"
DEPOSIT = "sediment_deposit__thickness"
DEPTH = "water__depth"

# Landlab's field metadata: exactly these keys per field, these grid locations
INFO_KEYS = {"doc", "dtype", "intent", "optional", "units", "mapping"}
LOCATIONS = {"grid", "node", "link", "patch", "corner", "face", "cell"}


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE)
    return str(path)


def section(rows=3, x0=-800.0, dx=50.0, n=57):
    """A few-row raster along x from x0 (beyond the basin's ends on both sides: -800..2000 m)."""
    return RasterModelGrid((rows, n), xy_spacing=dx, xy_of_lower_left=(x0, 0.0))


@pytest.fixture
def grid():
    return section()


@pytest.fixture
def comp(grid, scene_file):
    c = DeltaFront(grid, scene_file)
    yield c
    c.finalize()


def reference(scene_file):
    """A Scene run the way the component runs it (BmiSedem.initialize: to 0 ka)."""
    s = sedem.Scene.from_file(scene_file)
    s.run_until(0.0)
    return s


# ---- metadata ------------------------------------------------------------------------------
def test_import_sedem_needs_no_landlab():
    code = ("import sys; sys.modules['landlab'] = None\n"
            "import sedem\n"
            "assert 'sedem.landlab' not in sys.modules\n"
            "try:\n    import sedem.landlab\nexcept ImportError as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "needs the landlab package" in out.stdout


def test_metadata_follows_landlab_conventions():
    C = DeltaFront
    assert issubclass(C, landlab.Component)
    assert C.name == C._name == "DeltaFront"
    assert C.unit_agnostic in (True, False)
    assert C._info
    for name, info in C._info.items():
        assert set(info) == INFO_KEYS, name
        assert info["intent"] in ("in", "out", "inout"), name
        assert info["mapping"] in LOCATIONS, name
        assert isinstance(info["optional"], bool), name
        assert isinstance(info["units"], str) and info["units"], name
        assert isinstance(info["doc"], str) and info["doc"].strip(), name
        np.dtype(info["dtype"])                          # a valid numpy dtype
        assert C.var_loc(name) == info["mapping"] and C.var_units(name) == info["units"]
    for names in (C.input_var_names, C.output_var_names, C.optional_var_names):
        assert isinstance(names, tuple)
    assert C.input_var_names == (SEA,)
    assert C.output_var_names == (TOPO,)
    assert set(C.optional_var_names) == {SUPPLY, BEDROCK, DEPOSIT, DEPTH}


def test_shared_field_names_mean_what_landlab_components_say():
    """A field another Landlab component also declares has the same doc, units and place
    (Landlab keeps field documentation consistent across its components)."""
    from landlab.components import COMPONENTS
    shared = 0
    for other in COMPONENTS:
        for name, info in getattr(other, "_info", {}).items():
            if name in DeltaFront._info:
                mine = DeltaFront._info[name]
                assert (mine["doc"], mine["units"], mine["mapping"]) == \
                    (info["doc"], info["units"], info["mapping"]), (name, other.__name__)
                shared += 1
    assert shared > 0                                    # topographic__elevation at least


def test_construction_makes_the_required_outputs(grid, scene_file):
    # as Landlab's own component check: required inputs present, then every required output is
    # on the grid with its dtype after construction
    grid.at_grid[SEA] = 0.0
    with DeltaFront(grid, scene_file) as c:
        for name, info in c._info.items():
            if "out" in info["intent"] and not info["optional"]:
                field = grid[info["mapping"]][name]
                assert field.dtype == np.dtype(info["dtype"])
        for name in (BEDROCK, DEPOSIT, DEPTH):
            assert name not in grid.at_node             # optional outputs only on request
        c.initialize_optional_output_fields()
        for name in (BEDROCK, DEPOSIT, DEPTH):
            assert grid.at_node[name].dtype == np.float64


def test_fields_written_are_the_declared_ones(grid, scene_file):
    before = {loc: set(grid[loc]) for loc in ("grid", "node")}
    with DeltaFront(grid, scene_file) as c:
        c.initialize_optional_output_fields()
        c.run_one_step(c.package_interval)
        for loc in ("grid", "node"):
            for name in set(grid[loc]) - before[loc]:
                assert name in c._info and c.var_loc(name) == loc, name
        assert set(grid.at_node) == {TOPO, BEDROCK, DEPOSIT, DEPTH}
        assert set(grid.at_grid) == {SEA}               # the supply field is the host's to add


def test_construction_errors(grid, scene_file, tmp_path):
    grid.at_grid[SEA] = 0                                # an int sea level: Landlab's dtype check
    with pytest.raises(FieldError):
        DeltaFront(grid, scene_file)
    g = section()
    with pytest.raises(ValueError):
        DeltaFront(np.zeros(3), scene_file)
    with pytest.raises(ValueError, match="outside"):
        DeltaFront(g, scene_file, outside="zero")
    with pytest.raises(ValueError, match="sediment_supply_rate"):
        DeltaFront(g, scene_file, sediment_supply_rate=-1.0)
    with pytest.raises(ValueError, match="sea_level"):
        DeltaFront(g, scene_file, sea_level=math.nan)
    bad = tmp_path / "bad.yaml"
    bad.write_text(SCENE.replace("package_interval_ka: 10", "package_interval_ka: -10"))
    with pytest.raises(sedem.InvalidArgumentError, match="bad.yaml"):
        DeltaFront(g, str(bad))
    with pytest.raises(FileNotFoundError):
        DeltaFront(g, str(tmp_path / "missing.yaml"))
    g.add_zeros(TOPO, at="node", dtype=int)
    with pytest.raises(FieldError, match=TOPO):
        DeltaFront(g, scene_file)


def test_sea_level_field_made_from_the_scene_or_the_parameter(scene_file):
    g = section()
    with DeltaFront(g, scene_file):
        assert g.at_grid[SEA] == 0.0 and g.at_grid[SEA].dtype == np.float64  # initial_m: 0
    g = section()
    g.at_grid[SEA] = 3.0
    with DeltaFront(g, scene_file):
        assert g.at_grid[SEA] == 3.0                     # the host's value is kept
    with DeltaFront(g, scene_file, sea_level=-4.5):
        assert g.at_grid[SEA] == -4.5                    # the parameter overwrites it


# ---- topography ----------------------------------------------------------------------------
def test_topography_is_the_surface_profile_at_node_x(grid, scene_file, comp):
    x = grid.x_of_node
    for k in range(3):
        if k:
            comp.run_one_step(comp.package_interval)
        z = comp.scene.surface_profile(x)
        topo = grid.at_node[TOPO]
        inside = np.isfinite(z)
        assert inside.any() and not inside.all()         # the grid overhangs both basin ends
        np.testing.assert_array_equal(topo[inside], z[inside])
        np.testing.assert_array_equal(comp.covered, inside)
        assert np.all(topo[~inside] == 0.0)              # "keep": the created field's zeros
        rows = topo.reshape(grid.shape)
        assert np.all(rows == rows[0])                   # y is ignored: every row the same
    # the section covers exactly the basement's x range at the start
    xs = x[comp.covered]
    assert xs.min() >= -500.0 and xs.max() <= 1500.0 + 1.0


def test_topography_equals_a_scene_run_alone(scene_file):
    g = section(rows=2)
    with DeltaFront(g, scene_file, sea_level=0.0) as c:
        s = reference(scene_file)
        for t_ka in (10.0, 20.0):
            c.run_one_step(10_000.0)
            s.set_sea_level(0.0)
            s.run_until(t_ka)
            z = s.surface_profile(g.x_of_node)
            keep = np.isfinite(z)
            np.testing.assert_array_equal(g.at_node[TOPO][keep], z[keep])
            np.testing.assert_array_equal(c.scene.positions, s.positions)
        s.close()


def test_outside_nodes(scene_file):
    g = section()
    g.add_full(TOPO, 123.0, at="node")
    with DeltaFront(g, scene_file) as c:                       # "keep": the host's values
        assert np.all(g.at_node[TOPO][~c.covered] == 123.0)
        c.run_one_step(10_000.0)
        assert np.all(g.at_node[TOPO][~c.covered] == 123.0)
    g = section()
    with DeltaFront(g, scene_file, outside="nan") as c:
        assert np.all(np.isnan(g.at_node[TOPO][~c.covered]))
        assert np.all(np.isfinite(g.at_node[TOPO][c.covered]))
    g = section()
    with DeltaFront(g, scene_file, outside=-999.0) as c:
        assert np.all(g.at_node[TOPO][~c.covered] == -999.0)


def test_optional_outputs(grid, scene_file, comp):
    comp.initialize_optional_output_fields()
    at = grid.at_node
    assert np.all(at[DEPOSIT] == 0.0)                    # no step yet
    x = grid.x_of_node
    column = at[TOPO] - at[BEDROCK]
    for _ in range(2):
        comp.run_one_step(10_000.0)
        top = comp.scene.surface_profile(x)
        base = sedem.surface_profile_of(x, segments=comp.scene.segments)
        inside = np.isfinite(base)
        np.testing.assert_array_equal(at[BEDROCK][inside], base[inside])
        new_column = np.where(comp.covered, at[TOPO] - at[BEDROCK], 0.0)
        np.testing.assert_allclose(at[DEPOSIT], new_column - np.where(comp.covered, column, 0.0),
                                   rtol=0, atol=1e-9)
        assert at[DEPOSIT].max() > 1.0                   # a package was laid down
        sea = grid.at_grid[SEA]
        np.testing.assert_array_equal(at[DEPTH], np.maximum(sea - at[TOPO], 0.0))
        assert np.all(at[DEPTH][np.isfinite(top) & (top > sea)] == 0.0)
        column = new_column


# ---- inputs ---------------------------------------------------------------------------------
def test_sea_level_from_the_grid_reaches_the_run(grid, scene_file, comp):
    s = reference(scene_file)
    for t_ka, sea in ((10.0, 7.0), (20.0, -3.0), (30.0, -3.0)):
        grid.at_grid[SEA] = sea
        comp.run_one_step(10_000.0)
        assert comp.scene.sea_level_m == sea == comp.sea_level   # held: the file's rate is off
        s.set_sea_level(sea)
        s.run_until(t_ka)
        # the same run as a Scene driven by set_sea_level: bitwise the same discs and surface
        np.testing.assert_array_equal(comp.scene.positions, s.positions)
        z = s.surface_profile(grid.x_of_node)
        np.testing.assert_array_equal(grid.at_node[TOPO][comp.covered], z[comp.covered])
        assert (comp.scene.deposition_times == t_ka).any()       # a package at each step's end
    s.close()


def test_sea_level_changes_the_delta(scene_file):
    """7 m held from 0 ka against the file's own 0.5 m/ka (5 m at 10 ka): another delta."""
    g = section(rows=2)
    with DeltaFront(g, scene_file) as c:
        g.at_grid[SEA] = 7.0
        c.run_one_step(10_000.0)
        s = reference(scene_file)                        # the file's sea-level schedule
        s.run_until(10.0)
        assert s.sea_level_m == 5.0 and c.scene.sea_level_m == 7.0
        a, b = c.scene.positions, s.positions
        assert a.shape != b.shape or not np.array_equal(a, b)
        s.close()


def test_supply_from_the_grid_field_or_the_parameter(scene_file):
    g = section()
    with DeltaFront(g, scene_file, sediment_supply_rate=0.0) as c:
        n = c.scene.disc_count
        c.run_one_step(10_000.0)                         # 0 m2/yr: no package at 10 ka
        assert c.scene.disc_count == n and c.scene.supply_rate == 0.0
        c.sediment_supply_rate = 2.0                     # m2/yr = 2000 m2/ka
        c.run_one_step(10_000.0)
        assert c.scene.supply_rate == 2000.0 and c.scene.disc_count > n
        g.at_grid[SUPPLY] = 0.5                          # the field wins over the parameter
        c.run_one_step(10_000.0)
        assert c.scene.supply_rate == 500.0
        with pytest.raises(ValueError, match="sediment_supply_rate"):
            c.sediment_supply_rate = math.inf
    g = section()
    with DeltaFront(g, scene_file) as c:            # neither: the scene's own supply
        c.run_one_step(10_000.0)
        assert c.scene.supply_rate == 1000.0
        g.at_grid[SUPPLY] = -1.0
        t, n = c.current_time, c.scene.disc_count
        with pytest.raises(ValueError, match="volume-per-width"):
            c.run_one_step(10_000.0)
        assert (c.current_time, c.scene.disc_count, c.scene.supply_rate) == (t, n, 1000.0)


def test_sediment_without_accommodation_is_reported(scene_file):
    """A host that overfills the basin (held sea level 0: 140,000 m^2 below it; 20 m^2/yr is
    200,000 m^2 a package) is warned at the step that lost sediment, and area_balance adds up."""
    g = section()
    g.at_grid["sea_level__elevation"] = 0.0
    with DeltaFront(g, scene_file, sediment_supply_rate=20.0) as c:
        with pytest.warns(RuntimeWarning, match="found no accommodation"):
            c.run_one_step(20_000.0)
        b = c.area_balance
        assert b.unplaced_m2 > 0.0
        assert b.supplied_m2 == pytest.approx(b.placed_m2 + b.unplaced_m2 + b.carried_m2, rel=1e-12)
    g = section()
    with DeltaFront(g, scene_file) as c:                 # the scene's 1000 m^2/ka fits: no warning
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            c.run_one_step(10_000.0)
        assert c.area_balance.unplaced_m2 == 0.0


# ---- time -----------------------------------------------------------------------------------
def test_time_bookkeeping(grid, scene_file, comp):
    assert (comp.current_time, comp.end_time, comp.package_interval) == (0.0, 40_000.0, 10_000.0)
    n0 = comp.scene.disc_count
    assert n0 > 0 and set(comp.scene.deposition_times) == {0.0}     # the 0 ka package
    for k in range(1, 4):                                # steps of a quarter interval
        comp.run_one_step(2_500.0)
        assert comp.current_time == 2_500.0 * k and comp.scene.time_ka == 2.5 * k
        assert comp.scene.disc_count == n0               # no package between package times
    comp.run_one_step(2_500.0)                           # lands on 10 ka: its package
    assert comp.current_time == 10_000.0 and comp.scene.disc_count > n0
    assert comp.bmi.get_current_time() == comp.current_time
    comp.run_one_step(15_000.0)                          # across 20 ka to 25 ka
    assert comp.scene.time_ka == 25.0 and 20.0 in set(comp.scene.deposition_times)


def test_bad_steps_change_nothing(grid, scene_file, comp):
    comp.run_one_step(10_000.0)
    state = (comp.current_time, comp.scene.disc_count, comp.scene.sea_level_m,
             grid.at_node[TOPO].copy())
    grid.at_grid[SEA] = 5.0
    for dt in (0.0, -1.0, math.nan, math.inf, 30_001.0):
        with pytest.raises(ValueError):
            comp.run_one_step(dt)
    grid.at_grid[SEA] = math.nan
    with pytest.raises(ValueError, match=SEA):
        comp.run_one_step(1_000.0)
    assert (comp.current_time, comp.scene.disc_count, comp.scene.sea_level_m) == state[:3]
    np.testing.assert_array_equal(grid.at_node[TOPO], state[3])
    grid.at_grid.pop(SEA)
    with pytest.raises(FieldError, match=SEA):
        comp.run_one_step(1_000.0)


def test_steps_that_add_up_to_the_end_time(grid, scene_file, comp):
    dt = comp.end_time / 3.0                             # not exact in binary: sums overshoot
    for _ in range(3):
        comp.run_one_step(dt)
    assert comp.current_time == comp.end_time and comp.scene.time_ka == 40.0
    with pytest.raises(ValueError, match="end time"):
        comp.run_one_step(1.0)


def test_finalize(grid, scene_file):
    c = DeltaFront(grid, scene_file)
    c.finalize()
    c.finalize()                                         # idempotent
    with pytest.raises(RuntimeError):
        c.run_one_step(1_000.0)


def test_workflow_beside_a_landlab_diffuser_feeding_the_coast(scene_file):
    """A short Landlab workflow: LinearDiffuser erodes a hillslope landward of the basin
    (x < -500 m) and its flux across the coast is the delta's supply; DeltaFront grows the delta
    and writes the surface back; the diffuser then carries on from exactly that surface."""
    from landlab.components import LinearDiffuser

    # Nodes at -1525, -1475, ...: none on the basin's landward wall at x = -500 m.
    g = RasterModelGrid((3, 61), xy_spacing=50.0, xy_of_lower_left=(-1525.0, 0.0))
    x = g.x_of_node
    z = g.add_zeros(TOPO, at="node")
    z[:] = np.where(x < -500.0, 0.1 * (-500.0 - x) + 2.0, -80.0)  # a 0.1 hillslope down to the coast
    g.set_closed_boundaries_at_grid_edges(True, True, True, True)  # top, bottom rows: a 2D section
    g.at_grid[SUPPLY] = 0.0
    front = DeltaFront(g, scene_file, sea_level=0.0)
    diffuser = LinearDiffuser(g, linear_diffusivity=5.0)  # m2/yr
    row = g.nodes[1]                                      # the middle row
    coast = int(np.searchsorted(x[row], -500.0))          # first node seaward of the wall
    land, sea = row[coast - 1], row[coast]
    link = next(int(k) for k in g.links_at_node[land] if k >= 0 and sea in g.nodes_at_link[k])
    areas = []
    try:
        for step in range(2):
            # 1. the DEM's surface is on the grid; the diffuser erodes from it
            z_dem = z.copy()
            assert front.covered[sea] and not front.covered[land]
            diffuser.run_one_step(500.0)
            flux = g.at_link["hillslope_sediment__unit_volume_flux"][link]  # m2/yr, + towards +x
            assert flux > 0

            def diffused(surface):  # the same diffuser step on a fresh grid holding `surface`
                g2 = RasterModelGrid((3, 61), xy_spacing=50.0, xy_of_lower_left=(-1525.0, 0.0))
                g2.add_field(TOPO, surface.copy(), at="node")
                g2.set_closed_boundaries_at_grid_edges(True, True, True, True)
                LinearDiffuser(g2, linear_diffusivity=5.0).run_one_step(500.0)
                return g2.at_node[TOPO], g2.at_link["hillslope_sediment__unit_volume_flux"][link]

            # the diffuser carried on from exactly the DEM's surface ...
            z2, flux2 = diffused(z_dem)
            np.testing.assert_array_equal(z2, z)
            assert flux2 == flux
            # ... which matters: from the bare basin floor seaward of the coast it would differ
            z3, flux3 = diffused(np.where(front.covered, -80.0, z_dem))
            assert not np.array_equal(z3, z)
            # 2. the flux reaching the shoreline is the delta's supply; one package interval
            g.at_grid[SUPPLY] = float(flux)
            before = front.scene.disc_count
            front.run_one_step(10_000.0)
            r = front.scene.radii[before:]
            areas.append((float(flux) * 10_000.0, float(np.sum(np.pi * r * r)), float(np.max(r))))
            # 3. the surface written back is the DEM's at every covered node
            xs = x[front.covered]
            np.testing.assert_array_equal(z[front.covered], front.scene.surface_profile(xs))
    finally:
        front.finalize()
    for supplied, placed, rmax in areas:  # the package carried the diffuser's flux, to one disc
        assert abs(placed - supplied) <= np.pi * rmax * rmax


def test_component_cites_the_paper_and_uses_the_bmi_year():
    from sedem.landlab import DeltaFront

    assert "10.1111/bre.12309" in DeltaFront._cite_as and "@article" in DeltaFront._cite_as
    assert DeltaFront._time_units == "yr"
