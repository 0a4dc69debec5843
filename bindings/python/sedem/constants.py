"""The C API's enumerations as Python enums (values read from the extension module, so they
always match include/sedem/sedem.h).

- :class:`Effect` (IntFlag): ROTATION, NORMAL_DASHPOT, VISCOUS_DAMPING, BODY_MOTION,
  ENERGY_TRACKING, ROLLING_RESISTANCE, BONDS — the physics a simulator runs, chosen at creation.
- :class:`Field` (IntEnum): POSITION, VELOCITY, FORCE, RADIUS, MASS, CREATION_TIME, ANGLE,
  ANGULAR_VELOCITY, TORQUE — per-disc quantities for :meth:`sedem.Simulation.get_field`.
- :class:`Placement` (IntEnum): SHORELINE, WAVE_BASE — package placement rules.
- :class:`StrainComponent` (IntEnum): MAX_SHEAR, DILATION, ROTATION, EXTENSION, SHORTENING,
  NEIGHBOURS — the columns of :func:`sedem.strain_between`.
- :class:`FrontFlag` (IntFlag): SHORELINE, BRINK, TOE, TOE_AT_END, FORESET — what
  :func:`sedem.measure_front` found.
- :class:`FailureFlag` (IntFlag): FRONT, BAND — what :func:`sedem.measure_failure_depth` found.
- :class:`TrajectoryClass` (IntEnum): STATIONARY, PROGRADATION, AGGRADATION, RETROGRADATION,
  FALL — brink-trajectory classes (:func:`sedem.classify_trajectory`).
- :class:`Accuracy` (IntEnum): DRAFT, STANDARD, REFERENCE — presets of the numerical knobs
  (``Simulation(accuracy=...)``, docs/accuracy-cost.md).
- :class:`DiscRecord` (IntEnum): DEPOSITION_TIME, PACKAGE, PACKET, DEPOSITION_DEPTH,
  SHORELINE_DISTANCE, CUMULATIVE_MAX_SHEAR, CUMULATIVE_DILATION, CUMULATIVE_ROTATION — what a
  scene run records per disc (:meth:`sedem.Scene.disc_record`).
- :class:`InstabilityCause` (IntEnum): NONE, NON_FINITE, OVERLAP, SPEED — what the instability
  guard found (:meth:`sedem.Simulation.instability`), when the library has the guard.
"""
import enum

from . import capi

__all__ = ["Effect", "Field", "Placement", "StrainComponent", "FrontFlag", "FailureFlag", "TrajectoryClass",
           "Accuracy", "DiscRecord", "InstabilityCause", "effect_flags", "field_value", "placement_value",
           "disc_record_value", "accuracy_value"]


def _members(prefix, exclude=()):
    return {name[len(prefix):]: getattr(capi, name) for name in dir(capi)
            if name.startswith(prefix) and name[len(prefix):] not in exclude
            and isinstance(getattr(capi, name), int)}


def _sorted(members):
    return dict(sorted(members.items(), key=lambda kv: kv[1]))


Effect = enum.IntFlag("Effect", _sorted(_members("EFFECT_")), module=__name__)
Effect.__doc__ = "Effects (physics) a simulator runs, ``SEDEM_EFFECT_*``; combine with ``|``."
Field = enum.IntEnum("Field", _sorted(_members("FIELD_")), module=__name__)
Field.__doc__ = "Per-disc fields, ``SEDEM_FIELD_*``."
Placement = enum.IntEnum("Placement", _sorted(_members("PLACEMENT_")), module=__name__)
Placement.__doc__ = "Package placement rules, ``SEDEM_PLACEMENT_*``."
StrainComponent = enum.IntEnum("StrainComponent",
                               _sorted(_members("STRAIN_", exclude=("COMPONENT_COUNT",))),
                               module=__name__)
StrainComponent.__doc__ = "Columns of the incremental strain, ``SEDEM_STRAIN_*``."
FrontFlag = enum.IntFlag("FrontFlag", _sorted(_members("FRONT_")), module=__name__)
FrontFlag.__doc__ = "What a front measurement found, ``SEDEM_FRONT_*``."
FailureFlag = enum.IntFlag("FailureFlag", _sorted(_members("FAILURE_")), module=__name__)
FailureFlag.__doc__ = "What a failure-depth measurement found, ``SEDEM_FAILURE_*``."
TrajectoryClass = enum.IntEnum("TrajectoryClass", _sorted(_members("TRAJECTORY_")),
                               module=__name__)
TrajectoryClass.__doc__ = "Brink-trajectory interval classes, ``SEDEM_TRAJECTORY_*``."
Accuracy = enum.IntEnum("Accuracy", _sorted(_members("ACCURACY_")), module=__name__)
Accuracy.__doc__ = "Presets of the numerical knobs, ``SEDEM_ACCURACY_*``."
DiscRecord = enum.IntEnum("DiscRecord", _sorted(_members("RECORD_", exclude=("COUNT",))), module=__name__)
DiscRecord.__doc__ = "Per-disc records of a scene run, ``SEDEM_RECORD_*``."
InstabilityCause = enum.IntEnum("InstabilityCause", _sorted(_members("INSTABILITY_")) or {"NONE": 0},
                                module=__name__)
InstabilityCause.__doc__ = "Causes the instability guard reports, ``SEDEM_INSTABILITY_*``."


def _by_name(enum_type, value, what):
    if isinstance(value, str):
        try:
            return enum_type[value.upper()]
        except KeyError:
            known = ", ".join(m.name.lower() for m in enum_type)
            raise ValueError(f"unknown {what} {value!r}; known: {known}") from None
    try:
        return enum_type(value)
    except (ValueError, TypeError):
        known = ", ".join(m.name.lower() for m in enum_type)
        raise ValueError(f"unknown {what} {value!r}; known: {known}") from None


def effect_flags(effects):
    """Effects as an :class:`Effect`: an Effect or int, a name ("rotation"), or an iterable of
    names/Effects (empty: none)."""
    if isinstance(effects, bool):
        raise TypeError("effects: expected an Effect, a name or names, not a bool")
    if isinstance(effects, int):
        every = 0
        for member in Effect:
            every |= int(member)
        if effects & ~every:
            raise ValueError(f"effects: unknown effect bits in {effects:#x}")
        return Effect(effects)
    if isinstance(effects, str):
        return _by_name(Effect, effects, "effect")
    flags = Effect(0)
    for item in effects:
        flags |= item if isinstance(item, Effect) else _by_name(Effect, item, "effect")
    return flags


def field_value(field):
    """A :class:`Field` from a Field, its int value or its name ("position", "radius", ...)."""
    return _by_name(Field, field, "field")


def placement_value(placement):
    """A :class:`Placement` from a Placement, its value or its name ("shoreline", "wave_base")."""
    return _by_name(Placement, placement, "placement")


def disc_record_value(record):
    """A :class:`DiscRecord` from a DiscRecord, its value or its name ("deposition_depth")."""
    return _by_name(DiscRecord, record, "disc record")


def accuracy_value(accuracy):
    """An :class:`Accuracy` from an Accuracy, its value or its name ("draft")."""
    return _by_name(Accuracy, accuracy, "accuracy preset")
