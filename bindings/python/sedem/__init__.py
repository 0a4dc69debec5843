"""sedem: a 2D discrete element library for sediment mechanics and Gilbert-type deltas.

The Pythonic interface to the sedem C API (include/sedem/sedem.h), with the same concepts and
names without the ``sedem_`` prefix:

- :class:`Simulation`: discs, materials, boundary bodies, stepping, per-disc fields as numpy
  arrays (copies), diagnostics, host-placed packages, surface profiles;
- :class:`Scene`: a simulator made from a scene file that runs a whole delta experiment in
  geological time (ka);
- analysis functions on arrays: :func:`surface_profile_of`, :func:`measure_front`,
  :func:`measure_failure_depth`, :func:`strain_between`, :func:`strain_grid`,
  :func:`classify_trajectory`;
- calibration of a material: :func:`calibrate_repose`, :func:`calibrate_biaxial`;
- :class:`SedemError` and one subclass per C status code;
- :mod:`sedem.capi`: the C functions one to one (SWIG), for what the layer above leaves out.

Units are SI (per metre of thickness); see docs/python.md.
"""
from . import capi
from .analysis import (Failure, Front, classify_trajectory, measure_failure_depth, measure_front,
                       strain_between, strain_grid, surface_profile, surface_profile_of)
from .calibration import calibrate_biaxial, calibrate_repose
from .constants import (Accuracy, DiscRecord, Effect, FailureFlag, Field, FrontFlag, InstabilityCause,
                        Placement, StrainComponent, TrajectoryClass)
from .errors import (BufferTooSmallError, CancelledError, EffectOffError, InstabilityError, InternalError,
                     InvalidArgumentError, NullArgumentError, OutOfMemoryError, SedemError,
                     UnknownIdError, UnstableTimeStepError, WrongOrderError)
from .simulation import AreaBalance, BodyPose, Diagnostics, Instability, PackageResult, RunFile, Scene, Simulation, load

__version__ = capi.version_string()
#: ABI version of the loaded libsedem (the SONAME's number).
abi_version = capi.abi_version()

__all__ = [
    "Simulation", "Scene", "load", "RunFile", "Diagnostics", "Instability", "BodyPose", "PackageResult", "AreaBalance", "Front",
    "Failure", "surface_profile", "surface_profile_of", "measure_front", "measure_failure_depth",
    "strain_between", "strain_grid", "classify_trajectory", "calibrate_repose", "calibrate_biaxial", "Accuracy", "DiscRecord", "Effect",
    "FailureFlag", "Field", "FrontFlag", "InstabilityCause", "Placement",
    "StrainComponent", "TrajectoryClass", "SedemError", "NullArgumentError",
    "InvalidArgumentError", "UnknownIdError", "BufferTooSmallError", "WrongOrderError",
    "UnstableTimeStepError", "EffectOffError", "OutOfMemoryError", "InternalError",
    "InstabilityError", "CancelledError", "capi", "abi_version", "__version__",
]
