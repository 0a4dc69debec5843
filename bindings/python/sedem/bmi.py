"""The CSDMS Basic Model Interface (BMI 2.0) of a sedem scene: ``from sedem.bmi import BmiSedem``.

:class:`BmiSedem` runs a scene file (docs/scene-format.md) as a BMI component, so that a host
model or framework (pymt, a coupler, a notebook) drives the delta one package at a time, sets
sea level and sediment supply, and reads the surface profile and the discs. See docs/bmi.md.

- Time is in years (``"yr"``, UDUNITS' year), from 0 to the scene's duration;
  ``update()`` advances to the next package time (the scene's ``supply.package_interval_ka``).
- Grid 0, ``uniform_rectilinear`` rank 1: the surface profile, nodes every profile spacing along
  the basement's x-range at the start.
- Grid 1, ``unstructured`` rank 2 with nodes only (no edges, no faces): the disc centres (x, z),
  ascending disc id; its size changes as packages add discs.
- Grid 2, ``scalar``: sea level and supply.

This module needs ``bmipy``; ``import sedem`` does not import it.
"""
import math
import os
from dataclasses import dataclass

import numpy as np

try:
    from bmipy import Bmi
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError("sedem.bmi needs the bmipy package (pip install bmipy)") from e

from .analysis import surface_profile_of
from .errors import EffectOffError, InvalidArgumentError, WrongOrderError
from .simulation import Scene, load

__all__ = ["BmiSedem"]

YEARS_PER_KA = 1000.0

GRID_PROFILE = 0
GRID_DISCS = 1
GRID_SCALAR = 2

_GRID_TYPE = {GRID_PROFILE: "uniform_rectilinear", GRID_DISCS: "unstructured", GRID_SCALAR: "scalar"}
_GRID_RANK = {GRID_PROFILE: 1, GRID_DISCS: 2, GRID_SCALAR: 0}


@dataclass(frozen=True)
class _Var:
    name: str
    grid: int
    units: str
    dtype: str
    role: str          # "in", "out" or "inout"
    meaning: str
    getter: str        # method name of BmiSedem returning a new 1-D array
    setter: str = ""   # method name taking one float, for inputs


_SCALAR_VARS = (
    _Var("sea_water_surface__elevation", GRID_SCALAR, "m", "float64", "inout",
         "sea level; set: held there from now on (the scene's sea-level rate no longer applies)",
         "_get_sea_level", "_set_sea_level"),
    _Var("channel_exit_water_sediment~bedload__volume-per-width_rate", GRID_SCALAR, "m2 yr-1",
         "float64", "inout",
         "sediment supply: disc (solid) area per year per metre of thickness; every later "
         "package has supply x package interval of disc area",
         "_get_supply", "_set_supply"),
)
# Where the supplied sediment went since the run began (sedem_area_balance): supplied = placed +
# unplaced + the next package's carry-over.
_BALANCE_VARS = (
    _Var("delta_sediment~supplied__area", GRID_SCALAR, "m2", "float64", "out",
         "disc (solid) area supplied since the run began, per metre of thickness", "_get_supplied"),
    _Var("delta_sediment~placed__area", GRID_SCALAR, "m2", "float64", "out",
         "disc area placed in the delta since the run began", "_get_placed"),
    _Var("delta_sediment~unplaced__area", GRID_SCALAR, "m2", "float64", "out",
         "disc area the packages could not place for want of accommodation below sea level (lost "
         "to the run)", "_get_unplaced"),
)
# Basement motion from the host, listed only when the scene has a fault / a tilt.
_FAULT_VARS = (
    _Var("bedrock_fault~normal__slip_rate", GRID_SCALAR, "m yr-1", "float64", "inout",
         "slip rate of the scene's fault along dip; set: the fault slips at it from now on (the "
         "scene's later slip-rate changes no longer apply; the hanging wall sinks by rate x sin(dip))",
         "_get_slip", "_set_slip"),
)
_TILT_VARS = (
    _Var("bedrock_block~tilting__rotation_rate", GRID_SCALAR, "degree yr-1", "float64", "inout",
         "tilt rate of the scene's tilting block (+ tilts the +x side down); set: from now on",
         "_get_tilt", "_set_tilt"),
)
_PROFILE_VARS = (
    _Var("sea_bottom_surface__elevation", GRID_PROFILE, "m", "float64", "out",
         "surface profile z(x): upper envelope of discs and basement (NaN where nothing is below)",
         "_get_surface"),
    _Var("bedrock_surface__elevation", GRID_PROFILE, "m", "float64", "out",
         "upper envelope of the basement segments alone (they move with the fault or tilt)",
         "_get_bedrock"),
    _Var("sea_bottom_sediment__thickness", GRID_PROFILE, "m", "float64", "out",
         "surface minus basement elevation (0 where no disc lies above the basement)",
         "_get_thickness"),
    _Var("sea_bottom_sediment__porosity", GRID_PROFILE, "1", "float64", "out",
         "1 - disc area / column area in the node's cell (width dx) between basement and surface; "
         "NaN where the column is empty", "_get_porosity"),
    _Var("sea_bottom_sediment__mean_of_deposition_age", GRID_PROFILE, "yr", "float64", "out",
         "disc-area-weighted mean age of the sediment in the node's cell column (NaN: no sediment)",
         "_get_mean_age"),
)
_DISC_VARS = (
    _Var("sediment_particle__identification_number", GRID_DISCS, "1", "int64", "out",
         "disc id (ascending; follows a disc from one update to the next)", "_get_ids"),
    _Var("sediment_particle__radius", GRID_DISCS, "m", "float64", "out", "disc radius",
         "_get_radii"),
    _Var("sediment_particle_deposition__age", GRID_DISCS, "yr", "float64", "out",
         "time since the disc's package was deposited (current time minus deposition time)",
         "_get_age"),
    _Var("sediment_particle_deposition__depth", GRID_DISCS, "m", "float64", "out",
         "depth of the disc centre below sea level when it was deposited",
         "_get_deposition_depth"),
    _Var("sediment_particle_deposition__shoreline_distance", GRID_DISCS, "m", "float64", "out",
         "distance from the shoreline when the disc was deposited (seaward positive)",
         "_get_shoreline_distance"),
)
# Listed only when the scene has the cumulative_strain effect.
_STRAIN_VARS = (
    _Var("sediment_particle__cumulative_max_shear_strain", GRID_DISCS, "1", "float64", "out",
         "finite maximum shear strain since the disc's package settled, as of the last package "
         "time (NaN: not yet composed)", "_get_cumulative_shear"),
    _Var("sediment_particle__cumulative_dilatation", GRID_DISCS, "1", "float64", "out",
         "det F - 1 since the disc's package settled", "_get_cumulative_dilation"),
    _Var("sediment_particle__cumulative_rotation_angle", GRID_DISCS, "rad", "float64", "out",
         "rotation since the disc's package settled (counter-clockwise positive)",
         "_get_cumulative_rotation"),
)


_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def _open(path):
    """A Scene from a scene file or from a checkpoint (an HDF5 file) of a scene."""
    try:
        with open(path, "rb") as f:
            checkpoint = f.read(8) == _HDF5_SIGNATURE
    except OSError:
        checkpoint = False   # Scene.from_file reports the missing or unreadable file
    if not checkpoint:
        return Scene.from_file(path)
    sim = load(path)
    if not isinstance(sim, Scene):
        sim.close()
        raise InvalidArgumentError(f"{path}: a checkpoint of a simulator, not of a scene: the BMI component runs scenes")
    return sim


class BmiSedem(Bmi):
    """BMI 2.0 of a sedem scene (a whole delta experiment from a scene file).

    ``initialize(path)`` reads the scene file and runs the scene to 0 ka (its first package is
    placed and settled with the file's sea level and supply). ``update()`` runs to the next
    package time (time step = ``supply.package_interval_ka``, in years); ``update_until(t)``
    lands exactly on t (years, not before now, not after the end). Inputs set at time t hold
    from t on: the package placed at the end of the next update uses them.

    Variables and grids: :meth:`get_input_var_names`, :meth:`get_output_var_names`,
    docs/bmi.md. ``get_value_ptr`` raises NotImplementedError: the library hands out copies,
    never references to its state.
    """

    def __init__(self):
        self._scene = None
        self._now_y = 0.0
        self._vars = {}

    # ---- control ------------------------------------------------------------------------
    def initialize(self, config_file):
        """Create the scene from the YAML scene file ``config_file`` (path) and run it to 0 ka,
        or continue a run from a checkpoint file written by ``self.scene.save(path)`` (an HDF5
        file; the current time is then the checkpoint's). A bad file raises
        :class:`sedem.InvalidArgumentError` with the library's message (``file:line:column:
        key.path: what is wrong``)."""
        if config_file is None:
            raise ValueError("initialize: expected the path of a scene file, got None")
        path = os.fspath(config_file)
        scene = _open(path)
        try:
            # sedem_scene_get_duration, _get_package_interval, _get_profile_spacing
            duration_ka, interval_ka = scene.duration_ka, scene.package_interval_ka
            spacing_m = scene.profile_spacing_m
            if not (interval_ka > 0 and duration_ka >= interval_ka and spacing_m > 0):
                raise ValueError(f"{path}: unexpected schedule: duration {duration_ka} ka, "
                                 f"package interval {interval_ka} ka, profile spacing {spacing_m} m")
            now_ka = scene.time_ka   # 0 for a scene file; a checkpoint's own time
            scene.run_until(now_ka)
            segments = scene.segments
            xs = segments[:, [0, 2]]
            x0, x1 = float(xs.min()), float(xs.max())
            has_strain = True
            try:
                scene.disc_record("cumulative_max_shear")
            except EffectOffError:
                has_strain = False
            has_fault = has_tilt = True
            try:
                scene.slip_rate
            except WrongOrderError:
                has_fault = False
            try:
                scene.tilt_rate
            except WrongOrderError:
                has_tilt = False
        except BaseException:
            scene.close()
            raise
        if self._scene is not None:   # replaced only once the new one stands: a failed
            self.finalize()           # initialize leaves a running model as it was
        self._scene = scene
        self._duration_ka = duration_ka
        self._interval_ka = interval_ka
        self._end_y = duration_ka * YEARS_PER_KA
        self._dt_y = interval_ka * YEARS_PER_KA
        self._now_y = now_ka * YEARS_PER_KA
        self._dx = spacing_m
        n = int(math.floor((x1 - x0) / spacing_m * (1.0 + 1e-12))) + 1
        self._x = x0 + spacing_m * np.arange(n, dtype=np.float64)
        self._has_strain = has_strain
        variables = (_SCALAR_VARS + (_FAULT_VARS if has_fault else ()) + (_TILT_VARS if has_tilt else ())
                     + _BALANCE_VARS + _PROFILE_VARS + _DISC_VARS + (_STRAIN_VARS if has_strain else ()))
        self._vars = {v.name: v for v in variables}

    def update(self):
        """Advance to the next package time (a multiple of the package interval), or to the end
        time if that comes first. RuntimeError at the end time."""
        self._live()
        if self._now_y >= self._end_y:
            raise RuntimeError(f"update: already at the end time ({self._end_y:g} yr)")
        # the package times are k x interval; a time within 1e-9 of one counts as on it
        k = math.floor(self._now_y / self._dt_y + 1e-9) + 1
        t_ka, t_y = k * self._interval_ka, k * self._dt_y
        if t_y >= self._end_y:
            t_ka, t_y = self._duration_ka, self._end_y
        self._advance(t_y, t_ka)

    def update_until(self, time):
        """Advance to exactly ``time`` (years): finite, not before the current time, not after
        the end time (ValueError otherwise). Every package time on the way is run."""
        s = self._live()
        t = float(time)
        if not math.isfinite(t):
            raise ValueError(f"update_until: time must be finite, got {t}")
        if t < self._now_y:
            raise ValueError(f"update_until: {t:g} yr is before the current time {self._now_y:g} yr")
        if t > self._end_y:
            raise ValueError(f"update_until: {t:g} yr is after the end time {self._end_y:g} yr")
        if t == self._now_y:
            return
        # the library treats times within 1e-9 ka as the same event, so t / 1000 lands on t
        t_ka = min(max(t / YEARS_PER_KA, s.time_ka), self._duration_ka)
        self._advance(t, t_ka)

    def _advance(self, t_y, t_ka):
        try:
            self._scene.run_until(t_ka)
        except BaseException:
            self._now_y = self._scene.time_ka * YEARS_PER_KA   # whatever the library reached
            raise
        self._now_y = t_y

    def finalize(self):
        """Destroy the scene (idempotent); initialize may be called again afterwards."""
        s, self._scene = self._scene, None
        self._vars = {}
        if s is not None:
            s.close()

    def _live(self):
        if self._scene is None:
            raise RuntimeError("BmiSedem: not initialized (call initialize(scene_file) first)")
        return self._scene

    @property
    def scene(self):
        """The underlying :class:`sedem.Scene` (for what BMI does not cover)."""
        return self._live()

    # ---- model information --------------------------------------------------------------
    def get_component_name(self):
        return "sedem"

    def get_input_item_count(self):
        return len(self.get_input_var_names())

    def get_output_item_count(self):
        return len(self.get_output_var_names())

    # BMI 1.x names of the two counts, still called by bmi-tester (its name-list tests depend on them)
    get_input_var_name_count = get_input_item_count
    get_output_var_name_count = get_output_item_count

    def get_input_var_names(self):
        self._live()
        return tuple(v.name for v in self._vars.values() if v.role in ("in", "inout"))

    def get_output_var_names(self):
        self._live()
        return tuple(v.name for v in self._vars.values() if v.role in ("out", "inout"))

    # ---- variable information -----------------------------------------------------------
    def _var(self, name):
        self._live()
        try:
            return self._vars[name]
        except KeyError:
            raise KeyError(f"unknown variable {name!r}; known: {', '.join(self._vars)}") from None

    def get_var_grid(self, name):
        return self._var(name).grid

    def get_var_type(self, name):
        return self._var(name).dtype

    def get_var_units(self, name):
        return self._var(name).units

    def get_var_itemsize(self, name):
        return np.dtype(self._var(name).dtype).itemsize

    def get_var_nbytes(self, name):
        v = self._var(name)
        return np.dtype(v.dtype).itemsize * self.get_grid_size(v.grid)

    def get_var_location(self, name):
        self._var(name)
        return "node"

    # ---- time ---------------------------------------------------------------------------
    def get_current_time(self):
        self._live()
        return float(self._now_y)

    def get_start_time(self):
        self._live()
        return 0.0

    def get_end_time(self):
        self._live()
        return float(self._end_y)

    def get_time_units(self):
        return "yr"

    def get_time_step(self):
        self._live()
        return float(self._dt_y)

    # ---- values -------------------------------------------------------------------------
    def _values(self, name):
        v = self._var(name)
        return getattr(self, v.getter)()

    def get_value(self, name, dest):
        """Copy the variable's values into ``dest`` (a numpy array of get_var_nbytes bytes,
        any shape with that many items) and return ``dest``."""
        values = self._values(name)
        if dest.size != values.size:
            raise ValueError(f"get_value: {name}: dest has {dest.size} items, the variable "
                             f"has {values.size}")
        dest[...] = values.reshape(dest.shape)
        return dest

    def get_value_ptr(self, name):
        self._var(name)
        raise NotImplementedError("get_value_ptr: sedem keeps no buffer a reference could point "
                                  "into (every value is a copy made by the library); use get_value")

    def get_value_at_indices(self, name, dest, inds):
        """Copy the values at the flat indices ``inds`` into ``dest`` and return ``dest``."""
        values = self._values(name)
        inds = self._indices(inds, values.size, "get_value_at_indices", name)
        if dest.size != inds.size:
            raise ValueError(f"get_value_at_indices: {name}: dest has {dest.size} items, "
                             f"{inds.size} indices were given")
        dest[...] = values[inds].reshape(dest.shape)
        return dest

    def set_value(self, name, src):
        """Set an input variable from the array ``src`` (as many items as the variable)."""
        v = self._input(name)
        src = np.asarray(src)
        if src.dtype.kind not in "biuf":
            raise TypeError(f"set_value: {name}: expected real numbers, got dtype {src.dtype}")
        src = src.astype(np.float64).reshape(-1)
        n = self.get_grid_size(v.grid)
        if src.size != n:
            raise ValueError(f"set_value: {name}: expected {n} value(s), got {src.size}")
        getattr(self, v.setter)(float(src[0]))

    def set_value_at_indices(self, name, inds, src):
        """Set an input variable at the flat indices ``inds`` from ``src``."""
        v = self._input(name)
        n = self.get_grid_size(v.grid)
        inds = self._indices(inds, n, "set_value_at_indices", name)
        src = np.asarray(src)
        if src.dtype.kind not in "biuf":
            raise TypeError(f"set_value_at_indices: {name}: expected real numbers, got dtype {src.dtype}")
        src = src.astype(np.float64).reshape(-1)
        if src.size != inds.size:
            raise ValueError(f"set_value_at_indices: {name}: {inds.size} indices but {src.size} values")
        if inds.size:
            getattr(self, v.setter)(float(src[-1]))   # scalar grid: every index is 0

    def _input(self, name):
        v = self._var(name)
        if v.role not in ("in", "inout"):
            raise ValueError(f"{name} is an output variable; it cannot be set")
        return v

    @staticmethod
    def _indices(inds, n, what, name):
        inds = np.asarray(inds)
        if inds.size and inds.dtype.kind not in "iu":
            raise TypeError(f"{what}: {name}: indices must be integers, got dtype {inds.dtype}")
        inds = inds.astype(np.intp).reshape(-1)
        if inds.size and (inds.min() < 0 or inds.max() >= n):
            raise IndexError(f"{what}: {name}: indices must be in [0, {n}), got "
                             f"{inds.min()}..{inds.max()}")
        return inds

    # getters and setters (new 1-D arrays)
    def _get_sea_level(self):
        return np.array([self._scene.sea_level_m])

    def _set_sea_level(self, value):
        self._scene.set_sea_level(value)

    def _get_supply(self):
        return np.array([self._scene.supply_rate / YEARS_PER_KA])

    def _set_supply(self, value):
        self._scene.set_supply_rate(value * YEARS_PER_KA)

    def _get_supplied(self):
        return np.array([self._scene.area_balance.supplied_m2])

    def _get_placed(self):
        return np.array([self._scene.area_balance.placed_m2])

    def _get_unplaced(self):
        return np.array([self._scene.area_balance.unplaced_m2])

    def _get_slip(self):
        return np.array([self._scene.slip_rate / YEARS_PER_KA])

    def _set_slip(self, value):
        self._scene.set_slip_rate(value * YEARS_PER_KA)

    def _get_tilt(self):
        return np.array([self._scene.tilt_rate / YEARS_PER_KA])

    def _set_tilt(self, value):
        self._scene.set_tilt_rate(value * YEARS_PER_KA)

    def _get_surface(self):
        return self._scene.surface_profile(self._x)

    def _get_bedrock(self):
        return surface_profile_of(self._x, segments=self._scene.segments)

    def _get_thickness(self):
        top, base = self._get_surface(), self._get_bedrock()
        return top - base

    def _column_sums(self):
        """Per node cell [x - dx/2, x + dx/2): the disc area in its column and the area-weighted
        sum of the discs' ages, each disc's area split between cells by its chord (exact)."""
        sc = self._scene
        xy, r = sc.positions, sc.radii
        age = self._now_y - sc.deposition_times * YEARS_PER_KA
        lo = self._x[0] - 0.5 * self._dx
        n = self._x.size
        solid, age_area, aged = np.zeros(n), np.zeros(n), np.zeros(n)

        def primitive(u, rr):  # integral of the chord 2 sqrt(r^2 - u^2) from 0 to u
            u = np.clip(u, -rr, rr)
            return u * np.sqrt(np.maximum(rr * rr - u * u, 0.0)) + rr * rr * np.arcsin(u / rr)

        k0 = np.maximum(0, np.floor((xy[:, 0] - r - lo) / self._dx).astype(np.int64))
        k1 = np.minimum(n - 1, np.floor((xy[:, 0] + r - lo) / self._dx).astype(np.int64))
        for span in range(int(np.max(k1 - k0, initial=-1)) + 1):
            k = k0 + span
            use = k <= k1
            kk, xc, rr = k[use], xy[use, 0], r[use]
            a = primitive(lo + (kk + 1) * self._dx - xc, rr) - primitive(lo + kk * self._dx - xc, rr)
            np.add.at(solid, kk, a)
            ages = age[use]
            known = np.isfinite(ages)                       # a host's discs have no deposition time
            np.add.at(age_area, kk, np.where(known, a * ages, 0.0))
            np.add.at(aged, kk, np.where(known, a, 0.0))
        return solid, age_area, aged

    def _get_porosity(self):
        solid, _, _ = self._column_sums()
        column = (self._get_surface() - self._get_bedrock()) * self._dx
        out = np.full(solid.shape, np.nan)
        ok = (solid > 0) & (column > 0)
        out[ok] = 1.0 - solid[ok] / column[ok]   # not clamped: < 0 only where discs overlap the basement
        return out

    def _get_mean_age(self):
        _, age_area, aged = self._column_sums()
        out = np.full(aged.shape, np.nan)
        out[aged > 0] = age_area[aged > 0] / aged[aged > 0]
        return out

    def _get_ids(self):
        return self._scene.ids.astype(np.int64)

    def _get_radii(self):
        return self._scene.radii

    def _get_age(self):
        return self._now_y - self._scene.deposition_times * YEARS_PER_KA

    def _get_deposition_depth(self):
        return self._scene.disc_record("deposition_depth")

    def _get_shoreline_distance(self):
        return self._scene.disc_record("shoreline_distance")

    def _get_cumulative_shear(self):
        return self._scene.disc_record("cumulative_max_shear")

    def _get_cumulative_dilation(self):
        return self._scene.disc_record("cumulative_dilation")

    def _get_cumulative_rotation(self):
        return self._scene.disc_record("cumulative_rotation")

    # ---- grids --------------------------------------------------------------------------
    def _grid(self, grid):
        self._live()
        try:
            g = int(grid)
        except (TypeError, ValueError):
            raise ValueError(f"unknown grid {grid!r}; grids: 0 (profile), 1 (discs), 2 (scalar)") from None
        if g not in _GRID_TYPE:
            raise ValueError(f"unknown grid {grid!r}; grids: 0 (profile), 1 (discs), 2 (scalar)")
        return g

    def get_grid_rank(self, grid):
        return _GRID_RANK[self._grid(grid)]

    def get_grid_size(self, grid):
        g = self._grid(grid)
        if g == GRID_PROFILE:
            return int(self._x.size)
        if g == GRID_DISCS:
            return int(self._scene.disc_count)
        return 1

    def get_grid_type(self, grid):
        return _GRID_TYPE[self._grid(grid)]

    def _structured(self, grid, what):
        if self._grid(grid) != GRID_PROFILE:
            raise NotImplementedError(f"{what}: grid {grid} is {self.get_grid_type(grid)}, "
                                      "not uniform_rectilinear")

    def get_grid_shape(self, grid, shape):
        self._structured(grid, "get_grid_shape")
        shape[:] = self._x.size
        return shape

    def get_grid_spacing(self, grid, spacing):
        self._structured(grid, "get_grid_spacing")
        spacing[:] = self._dx
        return spacing

    def get_grid_origin(self, grid, origin):
        self._structured(grid, "get_grid_origin")
        origin[:] = self._x[0]
        return origin

    def get_grid_x(self, grid, x):
        g = self._grid(grid)
        if g == GRID_PROFILE:
            values = self._x
        elif g == GRID_DISCS:
            values = self._scene.positions[:, 0]
        else:
            raise NotImplementedError("get_grid_x: grid 2 is scalar (rank 0)")
        x[...] = values.reshape(x.shape)
        return x

    def get_grid_y(self, grid, y):
        if self._grid(grid) != GRID_DISCS:
            raise NotImplementedError(f"get_grid_y: grid {grid} has rank {self.get_grid_rank(grid)}")
        values = self._scene.positions[:, 1]      # the disc centres' z (the section is vertical)
        y[...] = values.reshape(y.shape)
        return y

    def get_grid_z(self, grid, z):
        self._grid(grid)
        raise NotImplementedError(f"get_grid_z: grid {grid} has rank {self.get_grid_rank(grid)} (< 3)")

    def get_grid_node_count(self, grid):
        return self.get_grid_size(grid)

    def get_grid_edge_count(self, grid):
        if self._grid(grid) == GRID_PROFILE:
            return int(self._x.size) - 1
        return 0

    def get_grid_face_count(self, grid):
        self._grid(grid)
        return 0

    def get_grid_edge_nodes(self, grid, edge_nodes):
        if self._grid(grid) == GRID_PROFILE:
            i = np.arange(self._x.size - 1)
            edge_nodes[...] = np.column_stack((i, i + 1)).reshape(edge_nodes.shape)
        return edge_nodes

    def get_grid_face_edges(self, grid, face_edges):
        self._grid(grid)
        return face_edges           # no faces

    def get_grid_face_nodes(self, grid, face_nodes):
        self._grid(grid)
        return face_nodes           # no faces

    def get_grid_nodes_per_face(self, grid, nodes_per_face):
        self._grid(grid)
        return nodes_per_face       # no faces
