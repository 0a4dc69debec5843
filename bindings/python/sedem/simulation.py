"""Simulation and Scene: one sedem simulator handle each, with numpy in and out.

Units are SI and per metre of thickness, as in the C API: lengths m, times s (model time) or ka
(geological time, scene calls only), velocities m/s, masses kg/m, forces N/m, energies J/m.
Every getter returns a new numpy array (one bulk copy made by the C call); nothing returned
refers to the simulator's memory, so arrays stay valid after further steps or after close().
Discs come in ascending id order in every per-disc array.
"""
import errno
import os
from dataclasses import dataclass

import numpy as np

from . import capi
from ._convert import (fill_struct, float_array, id_array, per_disc, struct_dict, struct_fields,
                       text)
from .constants import (Effect, Field, InstabilityCause, accuracy_value, disc_record_value, effect_flags,
                        field_value, placement_value)

__all__ = ["Simulation", "Scene", "Diagnostics", "Instability", "BodyPose", "PackageResult", "AreaBalance", "load", "RunFile"]


@dataclass(frozen=True)
class Diagnostics:
    """Diagnostics of the current state (``sedem_diagnostics``).

    kinetic_energy: translational + rotational (J/m).
    elastic_energy: normal 1/2 K_n d^2 + tangential 1/2 F_s^2/K_s over all contacts (J/m).
    gravitational_energy: -sum m g.x relative to the origin (J/m).
    dissipated_energy: viscous + dashpot + slip work since creation (J/m); NaN unless
        dissipation_tracked (the ENERGY_TRACKING effect).
    dissipation_tracked: True with Effect.ENERGY_TRACKING.
    contact_count: disc-disc contacts (overlapping pairs).
    boundary_contact_count: disc-segment contacts.
    max_overlap_ratio: largest overlap / radius of the smaller disc (dimensionless).
    neighbour_rebuilds: Verlet list rebuilds so far.
    memory_bytes: bytes held by particle, contact and boundary storage.
    """
    kinetic_energy: float
    elastic_energy: float
    gravitational_energy: float
    dissipated_energy: float
    dissipation_tracked: bool
    contact_count: int
    boundary_contact_count: int
    max_overlap_ratio: float
    neighbour_rebuilds: int
    memory_bytes: int


@dataclass(frozen=True)
class Instability:
    """The last failure of the instability guard (``sedem_instability``).

    cause: :class:`InstabilityCause` (NONE if no step call failed the guard).
    step, time: step count and model time (s) of the failed check.
    disc_id, other_id: the offending disc and the other disc of an overlap (2**64 - 1: none or
        a boundary).
    value, limit: the overlap ratio or speed (m/s) found, and the limit it broke.
    restored_step: step count of the state the simulator was put back to.
    """
    cause: InstabilityCause
    step: int
    time: float
    disc_id: int
    other_id: int
    value: float
    limit: float
    restored_step: int


@dataclass(frozen=True)
class BodyPose:
    """Pose of a body relative to when it was added: angle turned (rad, counter-clockwise
    positive) and offset (m, numpy array of 2), the displacement of the body point that was
    then at the origin."""
    angle: float
    offset: np.ndarray


@dataclass(frozen=True)
class PackageResult:
    """Result of :meth:`Simulation.add_package`: discs placed, their area (m^2), and complete
    (False: no accommodation was left for the next disc; the discs placed are kept)."""
    placed: int
    area_placed: float
    complete: bool


@dataclass(frozen=True)
class AreaBalance:
    """Where a scene's supplied sediment went (``sedem_area_balance``), over the packages due so
    far: supplied_m2 = placed_m2 + unplaced_m2 + carried_m2.

    packages: packages due so far.
    supplied_m2: supply rate x package interval, summed over the packages (m^2).
    placed_m2: area of the discs placed (m^2).
    unplaced_m2: area no accommodation below sea level took, lost to the run (m^2).
    carried_m2: what the next package owes (negative: the last disc overshot; m^2).
    last_supplied_m2, last_placed_m2, last_unplaced_m2: the most recent package's (m^2).
    """
    packages: int
    supplied_m2: float
    placed_m2: float
    unplaced_m2: float
    carried_m2: float
    last_supplied_m2: float
    last_placed_m2: float
    last_unplaced_m2: float


def _existing(path, what):
    """os.fspath(path), or FileNotFoundError (errno ENOENT) when nothing is there."""
    p = os.fspath(path)
    if not os.path.exists(p):
        raise FileNotFoundError(errno.ENOENT, f"{what} not found", p)
    return p


def _dataclass_from(cls, struct, **override):
    values = struct_dict(struct)
    values.update(override)
    return cls(**{k: values[k] for k in cls.__dataclass_fields__})


class Simulation:
    """A 2D discrete element simulator: discs, materials and rigid boundary bodies.

    Create it with the ``sedem_options`` fields as keyword arguments (SI units); fields not
    given keep the C defaults (``sedem_options_init``):

    - effects: :class:`Effect` flags, an int, a name or a list of names ("rotation",
      "normal_dashpot", "viscous_damping", "body_motion", "energy_tracking",
      "rolling_resistance"); default
      viscous damping only.
    - threads: OpenMP threads (0: OpenMP's default).
    - domain_min, domain_max: corners of the domain box (m); discs leaving it are removed.
      Default [-1e4, 1e4]^2.
    - gravity: acceleration (m/s^2), default (0, -9.81).
    - viscous_damping: nu for the viscous damping effect (kg/s per m), default 0.
    - neighbour_skin: Verlet skin (m), 0 = automatic.
    - time_step_safety: automatic dt = safety * sqrt(m_min / k_max), default 0.1.
    - accuracy: a preset of the numerical knobs (:class:`Accuracy` or its name, "draft",
      "standard", "reference"; docs/accuracy-cost.md), applied first: a time_step_safety given
      as well wins.
    - any later field of ``sedem_options`` in include/sedem/sedem.h (e.g. the instability
      guard's guard_interval_steps, guard_max_overlap_ratio, guard_max_speed).

    Failed calls raise a :class:`sedem.SedemError` subclass and change nothing. Close the
    simulator with :meth:`close` or a ``with`` block (it is also closed when garbage collected).
    A simulator is not thread-safe; the GIL is held during every call.

    Example::

        sim = sedem.Simulation(effects=[], gravity=(0.0, -9.81))
        sand = sim.add_material(density=2200.0)
        ids = sim.add_discs([[0.0, 10.0]], radius=1.0, material=sand)
        sim.advance(1.0)
        sim.positions        # array([[0., 5.095]])
    """

    _h = None

    def __init__(self, **options):
        opt = capi.options()
        if "accuracy" in options:
            options = dict(options)
            capi.options_set_accuracy(opt, int(accuracy_value(options.pop("accuracy"))))
        if "effects" in options:
            options = dict(options, effects=int(effect_flags(options["effects"])))
        fill_struct(opt, options, "Simulation")
        self._h = capi.create(opt)
        capi.enable_interrupts(self._h)

    @classmethod
    def _adopt(cls, handle):
        obj = cls.__new__(cls)
        obj._h = handle
        capi.enable_interrupts(handle)
        return obj

    # ---- lifetime -------------------------------------------------------------------------
    def close(self):
        """Destroy the simulator (idempotent). Arrays already returned stay valid."""
        h, self._h = self._h, None
        if h is not None:
            capi.destroy(h)

    @property
    def closed(self):
        """True after :meth:`close`."""
        return self._h is None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        h, self._h = self._h, None
        destroy = getattr(capi, "destroy", None)   # None late in interpreter shutdown
        if h is not None and destroy is not None:
            destroy(h)

    @property
    def handle(self):
        """The ``sedem_sim *`` for :mod:`sedem.capi` calls (ValueError once closed)."""
        if self._h is None:
            raise ValueError(f"the {type(self).__name__} is closed")
        return self._h

    def __repr__(self):
        if self._h is None:
            return f"<sedem.{type(self).__name__} (closed)>"
        return (f"<sedem.{type(self).__name__} discs={self.disc_count} "
                f"time={self.time:.6g} s steps={self.step_count}>")

    @property
    def last_error(self):
        """``sedem_last_error`` of this simulator: the message of its last failed call ("")."""
        return capi.last_error(self.handle)

    # ---- effects, materials, bodies -------------------------------------------------------
    @property
    def effects(self):
        """The effects this simulator runs (:class:`Effect`)."""
        return Effect(capi.get_effects(self.handle))

    def add_material(self, **properties):
        """Add a material and return its id (0, 1, ... in order of addition).

        Keyword arguments (``sedem_material``; defaults from ``sedem_material_init``):
        density (kg/m^3, 2200), normal_stiffness (K_n, N/m per m, 1e10), shear_stiffness (K_s,
        N/m per m, 2/7 x 1e10), friction (Coulomb mu, 0.5), normal_damping_ratio (zeta in
        [0, 1) for the normal dashpot effect, 0), rolling_friction (mu_r >= 0 for the rolling
        resistance effect, 0), rolling_damping_ratio (eta_r in [0, 1), 0.3). Mixing rule between
        materials: see sedem.h.
        """
        m = fill_struct(capi.material(), properties, "add_material")
        return capi.add_material(self.handle, m)

    @property
    def material_count(self):
        """Number of materials."""
        return capi.get_material_count(self.handle)

    def add_body(self, friction):
        """Add a rigid boundary body with its friction coefficient (>= 0) and return its id. It
        starts at rest; give it segments with :meth:`add_polyline`."""
        return capi.add_body(self.handle, float(friction))

    def set_body_rolling_friction(self, body, rolling_friction):
        """Set a body's rolling friction coefficient mu_r (>= 0; a new body has 0) against discs,
        for the rolling resistance effect (> 0 needs it)."""
        capi.set_body_rolling_friction(self.handle, int(body), float(rolling_friction))

    @property
    def body_count(self):
        """Number of bodies."""
        return capi.get_body_count(self.handle)

    def add_polyline(self, body, xy, closed=False):
        """Add a polyline of n >= 2 vertices ``xy`` (array-like (n, 2), m, in the body's current
        position) to a body as n-1 connected segments (n if closed). Returns the index of its
        first segment."""
        xy = float_array("xy", xy, columns=2)
        return capi.add_polyline(self.handle, int(body), xy, 1 if closed else 0)

    def add_elements(self, body, xy, radius):
        """Add fixed elements to a body: discs centred at ``xy`` (array-like (n, 2), m, in the
        body's current position) of ``radius`` (m, > 0: n values or one for all) that move only
        with the body. They are zero-length segments with a capsule radius (see
        ``segment_radii``). Returns the index of the first."""
        xy = float_array("xy", xy, columns=2)
        radius = per_disc("radius", radius, xy.shape[0], np.float64)
        return capi.add_elements(self.handle, int(body), xy, radius)

    def set_body_motion(self, body, velocity=(0.0, 0.0), omega=0.0, pivot=(0.0, 0.0)):
        """Prescribe a body's rigid motion from now on: translation ``velocity`` (m/s, 2 values),
        rotation rate ``omega`` (rad/s, counter-clockwise positive) about ``pivot`` (m, current
        coordinates; it moves with the translation). Needs Effect.BODY_MOTION."""
        velocity = float_array("velocity", velocity, ndim=1)
        pivot = float_array("pivot", pivot, ndim=1)
        for name, a in (("velocity", velocity), ("pivot", pivot)):
            if a.shape != (2,):
                raise ValueError(f"{name}: expected 2 values, got shape {a.shape}")
        capi.set_body_motion(self.handle, int(body), velocity, float(omega), pivot)

    def body_pose(self, body):
        """The pose of a body now relative to when it was added (:class:`BodyPose`)."""
        angle, offset = capi.get_body_pose(self.handle, int(body))
        return BodyPose(angle, offset)

    @property
    def segment_count(self):
        """Number of boundary segments (all bodies)."""
        return capi.get_segment_count(self.handle)

    @property
    def segments(self):
        """Current endpoints of every segment: array (n, 4) of x0 y0 x1 y1 (m); a copy."""
        n = self.segment_count
        out, _ = capi.get_segments(self.handle, 4 * n)
        return out.reshape(n, 4)

    @property
    def segment_radii(self):
        """Capsule radius of every segment (m): 0 for polyline segments, the element's radius for
        fixed elements; a copy."""
        out, _ = capi.get_segment_radii(self.handle, self.segment_count)
        return out

    # ---- discs ----------------------------------------------------------------------------
    def add_discs(self, xy, radius, material, velocity=None):
        """Add discs and return their ids (uint64 array, ascending).

        xy: centres, array-like (n, 2) (m), inside the domain box.
        radius: radii (m, > 0): n values or one for all.
        material: material ids: n values or one for all.
        velocity: (n, 2) initial velocities (m/s), or None for rest.
        Their creation time is the current model time. Raises InvalidArgumentError (NaN, a
        radius <= 0, outside the domain), UnknownIdError (material), UnstableTimeStepError
        (a disc too light for an explicit time step); nothing is added then.
        """
        xy = float_array("xy", xy, columns=2)
        n = xy.shape[0]
        radii = per_disc("radius", radius, n, np.float64)
        materials = per_disc("material", material, n, np.int32)
        if velocity is None:
            vxy = np.zeros((0, 2))
        else:
            vxy = float_array("velocity", velocity, columns=2)
            if vxy.shape[0] != n:
                raise ValueError(f"velocity: expected {n} rows (one per disc), got {vxy.shape[0]}")
        return capi.add_discs(self.handle, xy, radii, materials, vxy)

    def remove_discs(self, ids):
        """Remove discs by id (an int or array-like of ints). Unknown or repeated ids raise
        UnknownIdError / InvalidArgumentError and nothing is removed."""
        capi.remove_discs(self.handle, id_array("ids", ids))

    @property
    def disc_count(self):
        """Number of discs now."""
        return capi.get_disc_count(self.handle)

    @property
    def lost_count(self):
        """Number of discs removed so far because they left the domain box."""
        return capi.get_lost_count(self.handle)

    # ---- bonds (Effect.BONDS) -----------------------------------------------------------------
    def add_bonds(self, ids_a, ids_b, *, tensile_strength, shear_strength, normal_stiffness=0.0,
                  shear_stiffness=0.0):
        """Bond the pairs of discs (ids_a[k], ids_b[k]) (array-likes of ids of equal length):
        breakable elastic bonds with tensile and shear strength (N per m, > 0) and normal and
        shear stiffness (N/m per m; 0: the pair's contact stiffness). Needs Effect.BONDS
        (EffectOffError otherwise); a bad pair refuses the whole call."""
        p = self._bond_params(tensile_strength, shear_strength, normal_stiffness, shear_stiffness)
        capi.add_bonds(self.handle, id_array("ids_a", ids_a), id_array("ids_b", ids_b), p)

    def bond_touching(self, ids, *, tensile_strength, shear_strength, partner_material=-1, max_gap_m=0.0,
                      normal_stiffness=0.0, shear_stiffness=0.0):
        """Bond every pair within ``max_gap_m`` (m, at most the neighbour skin) of touching now
        of which at least one disc is in ``ids`` and any other is of material
        ``partner_material`` (-1: any), skipping pairs already bonded; each bond is made
        stress-free (equilibrium distance max(r_a + r_b, r)). Returns the number of bonds made.
        Other parameters as :meth:`add_bonds`."""
        p = self._bond_params(tensile_strength, shear_strength, normal_stiffness, shear_stiffness)
        return capi.bond_touching(self.handle, id_array("ids", ids), int(partner_material), float(max_gap_m), p)

    @staticmethod
    def _bond_params(tensile_strength, shear_strength, normal_stiffness, shear_stiffness):
        return fill_struct(capi.bond_params(), {"tensile_strength": tensile_strength,
                                                "shear_strength": shear_strength,
                                                "normal_stiffness": normal_stiffness,
                                                "shear_stiffness": shear_stiffness}, "bonds")

    @property
    def bond_counts(self):
        """(intact, broken, dropped): bonds intact now, broken so far, and dropped with a disc
        that was removed or lost."""
        return tuple(int(v) for v in capi.get_bond_counts(self.handle))

    def get_bonds(self):
        """The intact bonds in ascending (id_a, id_b) order as a dict of arrays: ``ids`` (n, 2)
        uint64, ``tension`` and ``shear_force`` (n,) of the last force evaluation (N per m),
        ``created`` (n,) model time the bond was made (s)."""
        ids, tension, shear, created = capi.get_bonds(self.handle)
        return {"ids": ids, "tension": tension, "shear_force": shear, "created": created}

    def get_bond_breaks(self, first=0):
        """The bonds broken so far, from the ``first``-th on, in order of time, as a dict of
        arrays: ``ids`` (n, 2) uint64, ``time`` (n,) s, ``xy`` (n, 2) midpoint of the two
        centres (m), ``force`` (n,) the tension or shear force it broke at (N per m), ``mode``
        (n,) int32 (1 tension, 2 shear: ``sedem.capi.BOND_BROKE_IN_TENSION`` / ``_SHEAR``)."""
        ids, time, xy, force, mode = capi.get_bond_breaks(self.handle, int(first))
        return {"ids": ids, "time": time, "xy": xy, "force": force, "mode": mode}

    def get_field(self, field):
        """A per-disc field, ascending id order, as a new float64 array: shape (n, 2) for
        position (m), velocity (m/s) and force (N/m); shape (n,) for radius (m), mass (kg/m),
        creation_time (s), angle (rad), angular_velocity (rad/s) and torque (N m/m) — the last
        three need Effect.ROTATION (EffectOffError otherwise).

        field: a :class:`Field`, its value, or its name ("position", "radius", ...); an unknown
        name is a ValueError.
        """
        f = field_value(field)
        components = capi.field_components(int(f))
        n = self.disc_count
        out, _ = capi.get_field(self.handle, int(f), n * components)
        return out.reshape(n, components) if components > 1 else out

    @property
    def positions(self):
        """Disc centres (n, 2), m."""
        return self.get_field(Field.POSITION)

    @property
    def velocities(self):
        """Disc velocities (n, 2), m/s."""
        return self.get_field(Field.VELOCITY)

    @property
    def forces(self):
        """Total force on each disc in the last step (n, 2), N/m."""
        return self.get_field(Field.FORCE)

    @property
    def radii(self):
        """Disc radii (n,), m."""
        return self.get_field(Field.RADIUS)

    @property
    def masses(self):
        """Disc masses (n,), kg/m."""
        return self.get_field(Field.MASS)

    @property
    def creation_times(self):
        """Model time each disc was added (n,), s."""
        return self.get_field(Field.CREATION_TIME)

    @property
    def ids(self):
        """Disc ids (n,), uint64, ascending."""
        out, _ = capi.get_ids(self.handle, self.disc_count)
        return out

    @property
    def materials(self):
        """Material id of each disc (n,), int32, ascending disc id order."""
        out, _ = capi.get_materials(self.handle, self.disc_count)
        return out

    # ---- time -----------------------------------------------------------------------------
    @property
    def time(self):
        """Model time (s)."""
        return capi.get_time(self.handle)

    @property
    def step_count(self):
        """Steps taken."""
        return capi.get_step_count(self.handle)

    @property
    def time_step(self):
        """Time step in use (s). Assign a value to set an explicit step (refused above
        :attr:`time_step_limit`, UnstableTimeStepError), 0 to return to the automatic one.
        Reading it needs at least one disc and one material (WrongOrderError)."""
        return capi.get_time_step(self.handle)

    @time_step.setter
    def time_step(self, dt):
        capi.set_time_step(self.handle, float(dt))

    @property
    def time_step_limit(self):
        """Stability limit 2/omega_max (s) for the discs present."""
        return capi.get_time_step_limit(self.handle)

    def step(self, n=1):
        """Advance n >= 0 steps of the current time step. n = 0 builds the neighbour lists and
        evaluates the forces of the current state without moving anything."""
        n = int(n)
        if n < 0:
            raise ValueError(f"n: expected a step count >= 0, got {n}")
        capi.step(self.handle, n)

    def advance(self, duration):
        """Advance by a model time duration (s, > 0), landing exactly on now + duration."""
        capi.advance(self.handle, float(duration))

    # ---- diagnostics ----------------------------------------------------------------------
    def diagnostics(self):
        """Energies and contact counts of the current state (:class:`Diagnostics`)."""
        d = capi.diagnostics()
        capi.get_diagnostics(self.handle, d)
        return _dataclass_from(Diagnostics, d, dissipation_tracked=bool(d.dissipation_tracked))

    def instability(self):
        """The last failure of the instability guard (:class:`Instability`; cause NONE if none)."""
        if not hasattr(capi, "get_instability"):
            raise NotImplementedError("this sedem library has no instability guard")
        i = capi.instability()
        capi.get_instability(self.handle, i)
        return _dataclass_from(Instability, i, cause=InstabilityCause(i.cause))

    # ---- packages and profiles ------------------------------------------------------------
    def add_package(self, area, **package):
        """Place a sediment package by the paper's rule and return a :class:`PackageResult`.

        area: disc area to place (m^2, > 0). Keyword arguments (``sedem_package``, defaults
        from ``sedem_package_init``): material (id, 0), radius_min (m, 6.25), radius_max (m,
        15.625), radius_mean (m, 7.71; 0 = uniform), placement ("shoreline" or "wave_base" or
        a :class:`Placement`), sea_level (m, 0), direction (+1 / -1, shoreline fill
        direction), wave_base (m below sea level, 20), x_range ((x0, x1) m, wave-base
        placement; default the whole domain), seed (random seed, 1). New discs start at rest
        and their ids follow the existing ones. "No room" is a result (complete False).
        """
        if "placement" in package:
            package = dict(package, placement=int(placement_value(package["placement"])))
        p = fill_struct(capi.package(), dict(package, area=area), "add_package")
        placed, area_placed, complete = capi.add_package(self.handle, p)
        return PackageResult(placed, area_placed, bool(complete))

    # ---- checkpoint and restart -----------------------------------------------------------
    def save(self, path):
        """Write the whole state to an HDF5 checkpoint (str or os.PathLike; sedem_save): a
        simulator loaded from it with :func:`load` continues bitwise as this one does, on any
        thread count. A scene saves its schedule, records and host changes too. Saving does not
        change the simulator; a failed save leaves an earlier file at path as it was."""
        capi.save(self.handle, text("path", os.fspath(path)))

    @staticmethod
    def load(path):
        """The simulator saved in a checkpoint (sedem_load): a :class:`Scene` if a scene was
        saved, else a :class:`Simulation`. A missing file raises FileNotFoundError; a truncated,
        damaged or foreign one InvalidArgumentError naming it."""
        return load(path)

    def surface_profile(self, x):
        """Height z (m) of the upper envelope of the discs and every boundary segment at each
        sample x (array-like, m, any order); NaN where nothing lies under x. A new array."""
        x = float_array("x", x, ndim=1)
        return capi.surface_profile(self.handle, x)


class Scene(Simulation):
    """A simulator made from a scene (a whole delta experiment, docs/scene-format.md).

    Create it with :meth:`from_file` or :meth:`from_text`, then run its schedule in geological
    time with :meth:`run_until` (a host model may drive sea level and supply with
    :meth:`set_sea_level` and :meth:`set_supply_rate`); every :class:`Simulation` call works on it too (e.g. to add
    packages of your own or read the discs). A bad scene raises InvalidArgumentError with
    "file:line:column: key.path: what is wrong".
    """

    def __init__(self, *args, **kwargs):
        raise TypeError("create a Scene with Scene.from_file(path) or Scene.from_text(yaml)")

    @classmethod
    def from_file(cls, path):
        """A scene simulator from a YAML scene file (str or os.PathLike). A missing file raises
        FileNotFoundError, an unreadable or bad one InvalidArgumentError naming the path."""
        return cls._adopt(capi.create_from_scene_file(text("path", _existing(path, "scene file"))))

    @classmethod
    def from_text(cls, yaml, name="<text>"):
        """A scene simulator from scene text; ``name`` stands for the file in error messages."""
        return cls._adopt(capi.create_from_scene_text(text("yaml", yaml), text("name", name)))

    def run_until(self, t_ka):
        """Run the schedule (packages, settling, fault slip or tilt, sea level) up to geological
        time t_ka (ka): not before the current time, not beyond the scene's duration."""
        capi.scene_run_until(self.handle, float(t_ka))

    @property
    def time_ka(self):
        """Geological time now (ka)."""
        return capi.scene_get_time(self.handle)

    @property
    def sea_level_m(self):
        """Sea level now (m)."""
        return capi.scene_get_sea_level(self.handle)

    @property
    def duration_ka(self):
        """The scene's duration (ka)."""
        return capi.scene_get_duration(self.handle)

    @property
    def package_interval_ka(self):
        """Interval between packages (ka): the natural coupling step of a host model."""
        return capi.scene_get_package_interval(self.handle)

    @property
    def profile_spacing_m(self):
        """Spacing (m) of the surface profile the run's snapshots carry."""
        return capi.scene_get_profile_spacing(self.handle)

    def set_sea_level(self, sea_level_m):
        """Hold sea level at sea_level_m (m, finite) from now on, for a host model driving the
        run: the scene's initial value and rate no longer apply, and later packages fill below
        it. May be called again at any time."""
        capi.scene_set_sea_level(self.handle, float(sea_level_m))

    def set_supply_rate(self, area_m2_per_ka):
        """Set the sediment supply rate (m^2 of disc area per ka, finite, >= 0) of every later
        package (rate x package interval; 0: no packages)."""
        capi.scene_set_supply_rate(self.handle, float(area_m2_per_ka))

    @property
    def supply_rate(self):
        """Sediment supply rate now (m^2 of disc area per ka)."""
        return capi.scene_get_supply_rate(self.handle)

    @property
    def area_balance(self):
        """Where the supplied sediment went (:class:`AreaBalance`): supplied = placed + unplaced
        + carried, over the packages due so far."""
        b = capi.area_balance()
        capi.scene_get_area_balance(self.handle, b)
        return _dataclass_from(AreaBalance, b)

    def set_slip_rate(self, slip_rate_m_per_ka):
        """Basement motion from a host: from now on the scene's fault slips at this rate (m/ka
        along dip, finite, >= 0; the scene's later slip-rate changes no longer apply).
        WrongOrderError for a scene without a fault."""
        capi.scene_set_slip_rate(self.handle, float(slip_rate_m_per_ka))

    @property
    def slip_rate(self):
        """The fault's slip rate now (m/ka along dip); WrongOrderError without a fault."""
        return capi.scene_get_slip_rate(self.handle)

    def set_tilt_rate(self, tilt_rate_deg_per_ka):
        """From now on the scene's tilt body rotates at this rate (degrees/ka, finite; + tilts
        the +x side down). WrongOrderError for a scene without a tilt."""
        capi.scene_set_tilt_rate(self.handle, float(tilt_rate_deg_per_ka))

    @property
    def tilt_rate(self):
        """The tilt rate now (degrees/ka); WrongOrderError without a tilt."""
        return capi.scene_get_tilt_rate(self.handle)

    @property
    def deposition_times(self):
        """Deposition time of each disc (n,), ka, ascending id order; NaN for discs added by the
        host with :meth:`add_discs`."""
        out, _ = capi.scene_get_deposition_times(self.handle, self.disc_count)
        return out

    def disc_record(self, record):
        """One record of every disc (n,), float64, ascending id order, as the run took it:
        deposition_time (ka), package and packet (indices; -1 for host discs), deposition_depth
        (m below sea level at deposition), shoreline_distance (m from the shoreline at
        deposition, seaward positive), and with the scene's ``cumulative_strain`` effect
        cumulative_max_shear, cumulative_dilation, cumulative_rotation (rad) — finite strain since
        the disc's package settled, as of the last package or output time (EffectOffError without
        the effect). NaN for discs the run did not record.

        record: a :class:`DiscRecord`, its value or its name.
        """
        r = disc_record_value(record)
        out, _ = capi.scene_get_disc_records(self.handle, int(r), self.disc_count)
        return out


def load(path):
    """The simulator saved in the checkpoint at path by :meth:`Simulation.save` (sedem_load): a
    :class:`Scene` if a scene was saved, else a :class:`Simulation`, with the saved thread count.
    A missing file raises FileNotFoundError; a truncated, damaged or foreign one
    InvalidArgumentError naming it."""
    from .errors import WrongOrderError

    handle = capi.load(text("path", _existing(path, "checkpoint")))
    try:
        capi.scene_get_time(handle)
    except WrongOrderError:
        return Simulation._adopt(handle)
    return Scene._adopt(handle)


class RunFile:
    """A run file (HDF5 + XDMF, docs/output-format.md) written through the C API, as
    ``sedem run`` writes it: ``RunFile(path, sim, vtk_series=False)`` creates (truncates) it with
    the metadata of ``sim`` (a scene's text, seed and schedule, or none for a plain simulator);
    :meth:`write` appends a snapshot of a simulator as it is now. With ``vtk_series`` the writer
    also keeps a VTK series beside it (``<stem>_vtk/*.vtu`` and ``<stem>.pvd``). Close it with
    :meth:`close` or a ``with`` block."""

    def __init__(self, path, sim, vtk_series=False):
        flags = capi.RUN_FILE_VTK_SERIES if vtk_series else 0
        self._sim = sim
        self._f = capi.run_file_create(sim.handle, text("path", os.fspath(path)), flags)

    def write(self, sim=None, time_ka=None, sea_level_m=None):
        """Append a snapshot of ``sim`` (default: the one the file was made with). A scene is
        recorded at its own time and sea level unless given; a plain simulator needs both (ka, m)."""
        sim = self._sim if sim is None else sim
        capi.run_file_write(self._live(), sim.handle, float("nan") if time_ka is None else float(time_ka),
                            float("nan") if sea_level_m is None else float(sea_level_m))

    @property
    def snapshot_count(self):
        """Snapshots written so far."""
        return capi.run_file_get_snapshot_count(self._live())

    def close(self):
        """Close the file (idempotent)."""
        f, self._f = self._f, None
        if f is not None:
            capi.run_file_close(f)

    @property
    def closed(self):
        return self._f is None

    def _live(self):
        if self._f is None:
            raise ValueError("the RunFile is closed")
        return self._f

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass
