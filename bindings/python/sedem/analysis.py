"""Analysis of states and profiles (docs/analysis.md): pure functions on arrays.

Coordinates are (x, z) pairs in metres, z up. Every function returns new arrays or a frozen
dataclass and changes no simulator. Errors of the C calls raise
:class:`sedem.InvalidArgumentError` with a message naming the argument.
"""
from dataclasses import dataclass

import numpy as np

from . import capi
from ._convert import fill_struct, float_array, id_array, struct_dict
from .constants import FailureFlag, FrontFlag, StrainComponent

__all__ = ["Front", "Failure", "surface_profile", "surface_profile_of", "measure_front",
           "measure_failure_depth", "strain_between", "strain_grid", "classify_trajectory"]


@dataclass(frozen=True)
class Front:
    """Delta-front metrics of a profile (``sedem_front``); quantities not found are NaN.

    flags: :class:`FrontFlag` of what was found (SHORELINE, BRINK, TOE, TOE_AT_END, FORESET).
    shoreline_x_m: first downward crossing of sea level going seaward (m).
    brink_x_m, brink_z_m: topset breakpoint (m).
    toe_x_m, toe_z_m: foot of the front (m).
    foreset_dip_deg: dip of the foreset line fit (degrees, positive descending seaward).
    foreset_fit_rms_m: RMS vertical residual of that fit (m).
    front_height_m: brink z - toe z (m).
    foreset_samples: samples in the foreset fit.
    window_used_m: the slope window used (m).
    """
    flags: FrontFlag
    shoreline_x_m: float
    brink_x_m: float
    brink_z_m: float
    toe_x_m: float
    toe_z_m: float
    foreset_dip_deg: float
    foreset_fit_rms_m: float
    front_height_m: float
    foreset_samples: int
    window_used_m: float


def surface_profile(sim, x):
    """Surface profile of a :class:`sedem.Simulation` at samples x (m): the same as
    ``sim.surface_profile(x)``."""
    return sim.surface_profile(x)


def surface_profile_of(x, discs_xz=None, radii=None, segments=None):
    """Height z (m) at each sample x (array-like, m) of the upper envelope of the given discs
    (centres ``discs_xz`` (n, 2), m; ``radii`` (n,), m) and segments (``segments`` (m, 4) as
    x0 z0 x1 z1, m); NaN where nothing lies under x. Either set may be omitted."""
    x = float_array("x", x, ndim=1)
    if (discs_xz is None) != (radii is None):
        raise ValueError("discs_xz and radii: give both or neither")
    discs = float_array("discs_xz", np.zeros((0, 2)) if discs_xz is None else discs_xz, columns=2)
    r = float_array("radii", np.zeros(0) if radii is None else radii, ndim=1)
    if r.shape[0] != discs.shape[0]:
        raise ValueError(f"radii: expected {discs.shape[0]} values (one per disc), got {r.shape[0]}")
    segs = float_array("segments", np.zeros((0, 4)) if segments is None else segments, columns=4)
    return capi.surface_profile_of(discs, r, segs, x)


def measure_front(x, z, **options):
    """Measure the delta front of a sampled profile (n >= 2 samples; x finite and strictly
    ascending, m; z in m, NaN samples are left out) and return a :class:`Front`.

    Keyword options (``sedem_front_options``, defaults from ``sedem_front_options_init``):
    sea_level_m (m, 0), direction (+1: progradation towards +x, -1 towards -x), window_m (slope
    window, m; 0 = twice the mean sample spacing), brink_slope_deg (10), toe_slope_deg (5),
    foreset_low_fraction (0.2), foreset_high_fraction (0.8), min_front_height_m (m; 0 = window x
    tan(brink slope)), gap_fill_m (running-maximum width, m, e.g. one disc diameter; 0 = none).
    The rules are in docs/analysis.md. A profile where nothing is found is a result (flags 0).
    """
    x = float_array("x", x, ndim=1)
    z = float_array("z", z, ndim=1)
    if z.shape != x.shape:
        raise ValueError(f"z: expected {x.shape[0]} values (one per x), got {z.shape[0]}")
    opts = fill_struct(capi.front_options(), options, "measure_front")
    front = capi.front()
    capi.measure_front(x, z, opts, front)
    values = struct_dict(front)
    values["flags"] = FrontFlag(values["flags"])
    return Front(**{k: values[k] for k in Front.__dataclass_fields__})


@dataclass(frozen=True)
class Failure:
    """Failure depth at a delta front (``sedem_failure``); quantities not found are NaN.

    flags: :class:`FailureFlag` of what was found (FRONT: the front had a brink and a toe;
    BAND: a band of localised shear reached into the front zone).
    depth_m: depth below the profile of the deepest such band (m).
    depth_fraction: depth_m / the front height.
    deepest_x_m, deepest_z_m: centre of that band's deepest disc in the zone (m).
    band_discs: discs in that band; band_x_min_m, band_x_max_m: their x-range (m).
    bands: bands reaching into the zone; localised_discs: discs at or above the threshold.
    min_band_extent_used_m: the minimum band extent used (m).
    """
    flags: FailureFlag
    depth_m: float
    depth_fraction: float
    deepest_x_m: float
    deepest_z_m: float
    band_discs: int
    band_x_min_m: float
    band_x_max_m: float
    bands: int
    localised_discs: int
    min_band_extent_used_m: float


def measure_failure_depth(discs_xz, radii, shear_strain, profile_x, profile_z, front, **options):
    """Depth below the surface profile of the deepest connected band of localised shear at the
    delta front (docs/analysis.md, "Failure depth"); returns a :class:`Failure`.

    discs_xz (n, 2) disc centres (m), radii (n,) (m), shear_strain (n,) per disc (e.g. the
    ``MAX_SHEAR`` column of :func:`strain_between`; NaN = not measured), the profile
    profile_x / profile_z (m, x strictly ascending) and its :class:`Front` (from
    :func:`measure_front`). Keyword options (``sedem_failure_options``): direction (+1 / -1),
    band_strain (0.01), link_factor (1.5), min_band_extent_m (m; 0 = 10 mean radii),
    landward_margin_fraction (0.5). No front or no band is a result (flags), not an error.
    """
    discs = float_array("discs_xz", discs_xz, columns=2)
    r = float_array("radii", radii, ndim=1)
    g = float_array("shear_strain", shear_strain, ndim=1)
    for name, a in (("radii", r), ("shear_strain", g)):
        if a.shape[0] != discs.shape[0]:
            raise ValueError(f"{name}: expected {discs.shape[0]} values (one per disc), got {a.shape[0]}")
    px = float_array("profile_x", profile_x, ndim=1)
    pz = float_array("profile_z", profile_z, ndim=1)
    if pz.shape != px.shape:
        raise ValueError(f"profile_z: expected {px.shape[0]} values (one per profile_x), got {pz.shape[0]}")
    if not isinstance(front, Front):
        raise TypeError(f"front: expected a sedem.Front (from measure_front), got {type(front).__name__}")
    c_front = capi.front()
    for k in Front.__dataclass_fields__:
        setattr(c_front, k, int(getattr(front, k)) if k in ("flags", "foreset_samples") else getattr(front, k))
    opts = fill_struct(capi.failure_options(), options, "measure_failure_depth")
    out = capi.failure()
    capi.measure_failure_depth(discs, r, g, px, pz, c_front, opts, out)
    values = struct_dict(out)
    values["flags"] = FailureFlag(values["flags"])
    return Failure(**{k: values[k] for k in Failure.__dataclass_fields__})


def _strain_inputs(ref_ids, ref_xy, cur_ids, cur_xy):
    ref_ids = id_array("ref_ids", ref_ids)
    cur_ids = id_array("cur_ids", cur_ids)
    ref_xy = float_array("ref_xy", ref_xy, columns=2)
    cur_xy = float_array("cur_xy", cur_xy, columns=2)
    if ref_xy.shape[0] != ref_ids.shape[0]:
        raise ValueError(f"ref_xy: expected {ref_ids.shape[0]} rows (one per ref id), got {ref_xy.shape[0]}")
    if cur_xy.shape[0] != cur_ids.shape[0]:
        raise ValueError(f"cur_xy: expected {cur_ids.shape[0]} rows (one per cur id), got {cur_xy.shape[0]}")
    return ref_ids, ref_xy, cur_ids, cur_xy


def _strain_options(neighbour_radius_m, min_neighbours):
    values = {"neighbour_radius_m": neighbour_radius_m}
    if min_neighbours is not None:
        values["min_neighbours"] = min_neighbours
    return fill_struct(capi.strain_options(), values, "strain")


def strain_between(ref_ids, ref_xy, cur_ids, cur_xy, neighbour_radius_m, min_neighbours=None):
    """Incremental strain of each disc of a current state relative to a reference state.

    ref_ids (n,) and ref_xy (n, 2) (m): the reference state A; cur_ids (m,) and cur_xy (m, 2):
    the current state B (e.g. ``sim.ids`` and ``sim.positions`` at two times). Neighbours are
    the discs present in both states within neighbour_radius_m (m, > 0, e.g. 1.5 to 2 mean
    diameters) of a disc's reference centre; min_neighbours (>= 2, default 3).

    Returns a float64 array (m, 6), rows in the order of cur_ids, columns
    :class:`StrainComponent`: MAX_SHEAR (gamma_max), DILATION (det F - 1), ROTATION (rad),
    EXTENSION (S1 - 1), SHORTENING (S2 - 1), NEIGHBOURS (count). Flagged discs (new, too few or
    collinear neighbours, inverted) have NaN in the first five columns.
    """
    a_ids, a_xy, b_ids, b_xy = _strain_inputs(ref_ids, ref_xy, cur_ids, cur_xy)
    return capi.strain_between(a_ids, a_xy, b_ids, b_xy, _strain_options(neighbour_radius_m, min_neighbours))


def strain_grid(ref_ids, ref_xy, cur_ids, cur_xy, component, neighbour_radius_m, *, nx, nz,
                dx=1.0, dz=1.0, x0=0.0, z0=0.0, min_neighbours=None):
    """Rasterised incremental strain: :func:`strain_between`, then for each cell of a regular
    grid the mean of one component (a :class:`StrainComponent` or its name) over the discs of
    the current state whose centre lies in the cell (flagged discs left out; NaN for an empty
    cell). Grid: nx x nz cells of dx x dz (m) with the lower-left corner of cell (0, 0) at
    (x0, z0) (m). Returns a float64 array of shape (nz, nx) (row k is z0 + k dz)."""
    a_ids, a_xy, b_ids, b_xy = _strain_inputs(ref_ids, ref_xy, cur_ids, cur_xy)
    if isinstance(component, str):
        try:
            component = StrainComponent[component.upper()]
        except KeyError:
            raise ValueError(f"unknown strain component {component!r}; known: "
                             + ", ".join(c.name.lower() for c in StrainComponent)) from None
    grid = fill_struct(capi.grid(), dict(x0=x0, z0=z0, dx=dx, dz=dz, nx=nx, nz=nz), "strain_grid")
    return capi.strain_grid(a_ids, a_xy, b_ids, b_xy, _strain_options(neighbour_radius_m, min_neighbours),
                            int(component), grid)


def classify_trajectory(brink_xz, direction=1, tol_m=0.0):
    """Classify the n - 1 intervals between n successive brink positions (array (n, 2) of x z,
    m, in time order): returns an int32 array of :class:`TrajectoryClass` values (empty for
    n < 2). direction: +1 (seaward is +x) or -1; tol_m: tolerance (m, >= 0)."""
    brink = float_array("brink_xz", brink_xz, columns=2)
    return capi.classify_trajectory(brink, int(direction), float(tol_m))

