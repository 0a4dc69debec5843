"""A Landlab component that grows a sedem delta under a Landlab grid: ``from sedem.landlab import
DeltaFront``.

:class:`DeltaFront` runs a sedem scene (a whole delta experiment, docs/scene-format.md) as a
Landlab component (https://landlab.readthedocs.io): the host model owns sea level (the grid
scalar ``sea_level__elevation``, as Landlab's marine components take it) and, if it wants, the
sediment supply; each ``run_one_step(dt)`` runs the delta ``dt`` years further and writes its
surface into ``topographic__elevation`` at the grid's nodes.

The component is built on :class:`sedem.bmi.BmiSedem` (docs/bmi.md), so a Landlab host and a BMI
host (pymt, a coupler) see the same time rules: years, any ``dt`` landing exactly on now + dt,
packages at the multiples of the scene's package interval, inputs set at t acting from t on.

This module needs ``landlab`` (which brings ``bmipy``); ``import sedem`` does not import it.
"""
import math
import os
import warnings

import numpy as np

try:
    from landlab import Component
    from landlab.field import FieldError
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError("sedem.landlab needs the landlab package (pip install landlab)") from e

from .analysis import surface_profile_of
from .bmi import BmiSedem

__all__ = ["DeltaFront"]

SEA_LEVEL = "sea_level__elevation"
SUPPLY = "channel_exit_water_sediment~bedload__volume-per-width_rate"
TOPOGRAPHY = "topographic__elevation"
BEDROCK = "bedrock__elevation"
DEPOSIT = "sediment_deposit__thickness"
WATER_DEPTH = "water__depth"

# the BMI names of the two inputs (docs/bmi.md)
_BMI_SEA_LEVEL = "sea_water_surface__elevation"
_BMI_SUPPLY = SUPPLY


class DeltaFront(Component):
    """Grow a Gilbert-type delta with sedem's discrete-element scene under a Landlab grid.

    The grid is read as the delta's dip section: node ``x`` (``grid.x_of_node``, m) is x of the
    scene (the frame of its basement polylines, e.g. the fault trace of
    ``examples/scenes/demo.yaml`` at x = 0, the basin towards +x), and node ``y`` is ignored: a
    scene is a vertical section per metre of thickness, so every row of a raster gets the same
    profile (the section extruded along y). Place the grid with ``xy_of_lower_left``, e.g.
    ``RasterModelGrid((3, 481), xy_spacing=18.75, xy_of_lower_left=(-3000.0, 0.0))`` covers
    the demo's basement. Any Landlab grid with nodes works; a few-row raster along x is the
    usual choice (Landlab's RasterModelGrid needs 2 rows at least: a (1, n) raster fails inside
    Landlab; with 3 rows the middle row holds the core nodes).

    Each node's ``topographic__elevation`` is the scene's surface profile z at the node's x: the
    upper envelope of the discs and the basement segments (:meth:`sedem.Scene.surface_profile`).
    Nodes where nothing lies below (beyond the ends of the basement; the far basement end moves
    with the fault) have no sedem surface; ``outside`` says what they get: ``"keep"`` (default:
    the value the field already had, so the host's own topography there is left alone),
    ``"nan"``, or a number. :attr:`covered` tells which nodes sedem defined in the last write.

    Sea level is the grid scalar ``grid.at_grid["sea_level__elevation"]`` (m, float), read at the
    start of every :meth:`run_one_step` and held in the scene from then on: the host owns sea
    level, so the scene file's ``sea_level.rate_m_per_ka`` stops applying at the first step
    (:meth:`sedem.Scene.set_sea_level`). A grid without the field gets it at construction,
    set to ``sea_level`` if given, else to the scene's sea level at 0 ka (its
    ``sea_level.initial_m``); ``sea_level`` given overwrites an existing field.

    Sediment supply (m**2/y: m^2 of disc area per year per metre of thickness, the scene's
    ``supply.area_m2_per_ka`` / 1000; the BMI's variable of the same name) comes from the
    optional grid scalar
    ``grid.at_grid["channel_exit_water_sediment~bedload__volume-per-width_rate"]`` when the grid
    has it, read at the start of every step; otherwise from
    :attr:`sediment_supply_rate` (the ``sediment_supply_rate`` parameter, settable); when both
    are None, the scene file's supply goes on. 0 means no more packages.

    Time is in years from the scene's 0 ka (:attr:`current_time` starts at 0). Construction runs
    the scene to 0 ka: its first package is placed and settled with the file's sea level and
    supply, and the output fields are written. ``run_one_step(dt)`` takes any ``dt`` > 0 (not
    necessarily a multiple of the package interval) and lands exactly on now + dt
    (:meth:`sedem.bmi.BmiSedem.update_until`): fault slip or tilt run continuously, and a
    package is placed at every multiple of the package interval (:attr:`package_interval`)
    reached on the way, at the end of the step if now + dt is one. Sea level and supply read at
    the start of a step act from then on, so the first package to use them is the first one
    placed in that step. Steps may not go past :attr:`end_time` (the scene's duration);
    ``dt`` <= 0, not finite, or too long is a ``ValueError`` and changes nothing.

    Optional outputs, written at construction and after every step when the grid has them at
    nodes (create them yourself, or call :meth:`initialize_optional_output_fields`):
    ``bedrock__elevation`` (the basement segments' upper envelope now, ``outside`` applied as
    for the topography), ``sediment_deposit__thickness`` (change over the latest step of the
    sediment column, topography minus bedrock, 0 where no column: deposition positive; lateral
    motion of the hanging wall shifts columns past fixed nodes, which shows up here too) and
    ``water__depth`` (sea level minus ``topographic__elevation``, 0 on land, NaN where the
    topography is NaN).

    The component holds a C simulator: :meth:`finalize` (or a ``with`` block) frees it; the
    garbage collector does too. :attr:`bmi` and :attr:`scene` give the
    :class:`sedem.bmi.BmiSedem` and :class:`sedem.Scene` behind it (e.g. for the discs, strain,
    :func:`sedem.measure_front`).

    Parameters
    ----------
    grid : landlab ModelGrid
        The host's grid (RasterModelGrid typically); node x in the scene's metres.
    scene_file : str or os.PathLike
        A sedem scene file (docs/scene-format.md). A bad file raises
        :class:`sedem.InvalidArgumentError` with ``file:line:column: key.path: message``.
    sea_level : float, optional
        Initial value of ``sea_level__elevation`` (m); see above.
    sediment_supply_rate : float, optional
        Supply (m**2/y) used when the grid has no supply field; None: the scene's.
    outside : {"keep", "nan"} or float, optional
        What nodes without a sedem surface get (default "keep").

    Examples
    --------
    >>> from landlab import RasterModelGrid
    >>> from sedem.landlab import DeltaFront
    >>> grid = RasterModelGrid((3, 481), xy_spacing=18.75, xy_of_lower_left=(-3000.0, 0.0))
    >>> delta = DeltaFront(grid, "examples/scenes/demo.yaml")  # doctest: +SKIP
    >>> for k in range(10):                                       # doctest: +SKIP
    ...     grid.at_grid["sea_level__elevation"] = 1.0 * k        # the host's sea level (m)
    ...     delta.run_one_step(5000.0)                            # years
    >>> grid.at_node["topographic__elevation"]                    # doctest: +SKIP
    """

    _name = "DeltaFront"

    _unit_agnostic = False      # sedem works in metres and ka (years here); see the docstring

    _time_units = "yr"          # UDUNITS' year, as the BMI face (docs/bmi.md)

    _cite_as = """
    @article{hardy2018gilbert,
      author = {Hardy, Stuart},
      title = {Novel discrete element modelling of {G}ilbert-type delta formation in an active
               tectonic setting---first results},
      journal = {Basin Research},
      year = {2018},
      doi = {10.1111/bre.12309}
    }
    """

    _info = {
        SEA_LEVEL: {
            "dtype": "float",
            "intent": "in",
            "optional": False,
            "units": "m",
            "mapping": "grid",
            "doc": "Sea level elevation",
        },
        SUPPLY: {
            "dtype": "float",
            "intent": "in",
            "optional": True,
            "units": "m**2/y",
            "mapping": "grid",
            "doc": "Sediment supply to the delta: disc (solid) area per year per metre of "
                   "section thickness (scene supply.area_m2_per_ka / 1000)",
        },
        TOPOGRAPHY: {
            "dtype": "float",
            "intent": "out",
            "optional": False,
            "units": "m",
            "mapping": "node",
            "doc": "Land surface topographic elevation",
        },
        BEDROCK: {
            "dtype": "float",
            "intent": "out",
            "optional": True,
            "units": "m",
            "mapping": "node",
            "doc": "elevation of the bedrock surface",
        },
        DEPOSIT: {
            "dtype": "float",
            "intent": "out",
            "optional": True,
            "units": "m",
            "mapping": "node",
            "doc": "Thickness of deposition or erosion in latest time step",
        },
        WATER_DEPTH: {
            "dtype": "float",
            "intent": "out",
            "optional": True,
            "units": "m",
            "mapping": "node",
            "doc": "depth of water under current sea level",
        },
    }

    def __init__(self, grid, scene_file, sea_level=None, sediment_supply_rate=None,
                 outside="keep"):
        if not all(hasattr(grid, a) for a in ("x_of_node", "at_grid", "at_node")):
            raise ValueError(f"{self._name}: expected a Landlab model grid, "
                             f"got {type(grid).__name__}")
        self._outside = self._check_outside(outside)
        self._supply_rate = self._check_supply(sediment_supply_rate, "sediment_supply_rate")
        if sea_level is not None:
            sea_level = self._check_sea_level(sea_level, "sea_level")
        if scene_file is None:
            raise ValueError(f"{self._name}: expected the path of a scene file, got None")

        self._bmi = BmiSedem()
        self._bmi.initialize(os.fspath(scene_file))
        try:
            if sea_level is not None:
                grid.at_grid[SEA_LEVEL] = sea_level
            elif SEA_LEVEL not in grid.at_grid:
                grid.at_grid[SEA_LEVEL] = float(self._bmi.scene.sea_level_m)
            super().__init__(grid)      # checks the required input (sea level) and its dtype
            topo = grid.at_node[TOPOGRAPHY] if TOPOGRAPHY in grid.at_node else None
            if topo is not None and topo.dtype != np.float64:
                raise FieldError(f"{self._name}: {TOPOGRAPHY!r} at 'node' has dtype {topo.dtype}; "
                                 "the component writes float64")
            self.initialize_output_fields()
        except BaseException:
            self._bmi.finalize()
            raise

        # the profile is sampled once per distinct node x (rows of a raster share their x)
        self._x_unique, self._x_index = np.unique(np.asarray(grid.x_of_node, dtype=np.float64),
                                                  return_inverse=True)
        self._x_index = self._x_index.reshape(-1)
        self._current_time = 0.0
        self._covered = np.zeros(grid.number_of_nodes, dtype=bool)
        self._column = None                              # sediment column at the last write
        self._deposit = np.zeros(grid.number_of_nodes)   # its change over the latest step
        self._write_fields()

    # ---- parameters -----------------------------------------------------------------------
    @staticmethod
    def _check_outside(outside):
        if isinstance(outside, str):
            if outside not in ("keep", "nan"):
                raise ValueError(f"outside: expected 'keep', 'nan' or a number, got {outside!r}")
            return outside
        try:
            return float(outside)
        except (TypeError, ValueError):
            raise ValueError(f"outside: expected 'keep', 'nan' or a number, "
                             f"got {outside!r}") from None

    @staticmethod
    def _check_supply(value, what):
        if value is None:
            return None
        v = float(value)
        if not (math.isfinite(v) and v >= 0.0):
            raise ValueError(f"{what}: expected a finite supply >= 0 (m**2/y), got {v}")
        return v

    @staticmethod
    def _check_sea_level(value, what):
        a = np.asarray(value, dtype=np.float64)
        if a.size != 1:
            raise ValueError(f"{what}: expected one value (m), got {a.size}")
        v = float(a.reshape(-1)[0])
        if not math.isfinite(v):
            raise ValueError(f"{what}: expected a finite sea level (m), got {v}")
        return v

    # ---- properties -----------------------------------------------------------------------
    @property
    def bmi(self):
        """The :class:`sedem.bmi.BmiSedem` behind the component."""
        return self._bmi

    @property
    def scene(self):
        """The :class:`sedem.Scene` behind the component (RuntimeError after finalize)."""
        return self._bmi.scene

    @property
    def end_time(self):
        """The scene's duration (years): no step may go past it."""
        return self._bmi.get_end_time()

    @property
    def package_interval(self):
        """Years between packages (the scene's ``supply.package_interval_ka`` x 1000): the
        natural step of a host that wants one package per step."""
        return self._bmi.get_time_step()

    @property
    def sediment_supply_rate(self):
        """Supply (m**2/y) applied at the next step when the grid has no supply field; None: the
        scene's own. Setting it checks it is finite and >= 0."""
        return self._supply_rate

    @sediment_supply_rate.setter
    def sediment_supply_rate(self, value):
        self._supply_rate = self._check_supply(value, "sediment_supply_rate")

    @property
    def sea_level(self):
        """Sea level (m) in force in the scene now."""
        return float(self.scene.sea_level_m)

    @property
    def covered(self):
        """Boolean per node: True where sedem defined the surface in the last write."""
        return self._covered.copy()

    # ---- running --------------------------------------------------------------------------
    def run_one_step(self, dt):
        """Run the delta ``dt`` years (> 0, finite, not past :attr:`end_time`) with the grid's
        sea level (and supply, if the grid has the field), then write the output fields."""
        bmi = self._bmi
        now, end = bmi.get_current_time(), bmi.get_end_time()
        dt = float(dt)
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError(f"run_one_step: dt must be finite and > 0 (years), got {dt}")
        target = now + dt
        if target > end:
            # steps that add up to the end time may overshoot it by rounding
            if target - end <= 1e-9 * max(end, 1.0):
                target = end
            else:
                raise ValueError(f"run_one_step: now {now:g} yr + dt {dt:g} yr goes past the "
                                 f"end time {end:g} yr")
        if SEA_LEVEL not in self._grid.at_grid:
            raise FieldError(f"{self._name} is missing required input field: {SEA_LEVEL} at grid")
        sea = self._check_sea_level(self._grid.at_grid[SEA_LEVEL], SEA_LEVEL)
        if SUPPLY in self._grid.at_grid:
            value = np.asarray(self._grid.at_grid[SUPPLY], dtype=np.float64).reshape(-1)
            supply = self._check_supply(float(value[0]), SUPPLY)
        else:
            supply = self._supply_rate

        bmi.set_value(_BMI_SEA_LEVEL, np.array([sea]))
        if supply is not None:
            bmi.set_value(_BMI_SUPPLY, np.array([supply]))
        unplaced_before = self.scene.area_balance.unplaced_m2
        try:
            bmi.update_until(target)
        finally:
            self._current_time = bmi.get_current_time()
        lost = self.scene.area_balance.unplaced_m2 - unplaced_before
        if lost > 0.0:
            # Sediment the basin had no room for below sea level: the host must know it went
            # missing (the component's area_balance gives the totals).
            warnings.warn(f"{self._name}: {lost:.6g} m^2 of the supplied sediment found no accommodation below "
                          f"sea level in this step and was not placed (see area_balance)", RuntimeWarning,
                          stacklevel=2)
        self._write_fields()

    @property
    def area_balance(self):
        """Where the supplied sediment went so far (:class:`sedem.AreaBalance`, m^2): supplied =
        placed + unplaced (no accommodation) + carried to the next package."""
        return self.scene.area_balance

    def initialize_optional_output_fields(self):
        """Create the optional output fields (without overwriting existing ones) and fill them
        with the current state."""
        super().initialize_optional_output_fields()
        self._write_fields(after_step=False)

    def finalize(self):
        """Free the scene (idempotent); the component cannot run afterwards."""
        self._bmi.finalize()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.finalize()
        return False

    # ---- fields ---------------------------------------------------------------------------
    def _profile(self, segments_only=False):
        x = self._x_unique
        if segments_only:
            z = surface_profile_of(x, segments=self.scene.segments)
        else:
            z = self.scene.surface_profile(x)
        return z[self._x_index]

    def _apply(self, field, values):
        defined = np.isfinite(values)
        field[defined] = values[defined]
        if self._outside == "nan":
            field[~defined] = np.nan
        elif self._outside != "keep":
            field[~defined] = self._outside
        return defined

    def _write_fields(self, after_step=True):
        """Write every output field the grid has from the scene's state now. after_step: the
        state is new (the sediment column's change since the last write becomes the latest
        step's deposit); False: the same state written again (the deposit stays)."""
        at_node = self._grid.at_node
        top = self._profile()
        self._covered = self._apply(at_node[TOPOGRAPHY], top)
        base = self._profile(segments_only=True)
        if after_step:
            column = np.where(np.isfinite(top) & np.isfinite(base), top - base, 0.0)
            self._deposit = column - (column if self._column is None else self._column)
            self._column = column
        if BEDROCK in at_node:
            self._apply(at_node[BEDROCK], base)
        if DEPOSIT in at_node:
            at_node[DEPOSIT][:] = self._deposit
        if WATER_DEPTH in at_node:
            sea = float(self.scene.sea_level_m)
            at_node[WATER_DEPTH][:] = np.maximum(sea - at_node[TOPOGRAPHY], 0.0)
