"""Calibration of a disc material (docs/calibration.md): the angle of repose of a poured heap and
biaxial compression, as Hardy (2018) calibrated his elements. Each call runs its own simulations
(seconds to minutes) and returns a plain dict of the C result's members.
"""
from __future__ import annotations

import numpy as np

from . import capi
from ._convert import fill_struct, float_array, struct_dict

__all__ = ["calibrate_repose", "calibrate_biaxial"]


def calibrate_repose(material: dict | None = None, **options) -> dict:
    """Pour a half-heap of discs of ``material`` (``sedem_material`` members: density, kg/m^3;
    normal_stiffness, shear_stiffness, N/m per metre; friction; normal_damping_ratio) and return
    its angle of repose: ``angle_deg``, ``bulk_angle_deg``, ``fit_residual_m``, ``runout_m``,
    ``height_m``, ``settled``, ``lost``, ``max_overlap_ratio``, ``model_time_s``, ``steps``.

    Keyword options (``sedem_repose_options``, defaults from ``sedem_repose_options_init``):
    radius_min, radius_max, radius_mean (m; the half-resolution experiments' 12.5, 31.25, 15.42;
    mean 0 = uniform), rotation (0), viscous_damping (1e5 kg/s/m), gravity (9.81 m/s^2),
    time_step_safety (0.3), discs (1600), discs_per_pour (10), seed (1), threads (1).
    """
    m = fill_struct(capi.material(), material or {}, "calibrate_repose: material")
    o = fill_struct(capi.repose_options(), options, "calibrate_repose")
    r = capi.repose_result()
    capi.calibrate_repose(m, o, r)
    return struct_dict(r)


def calibrate_biaxial(confining_pa, material: dict | None = None, **options) -> dict:
    """Biaxial compression of a sample of ``material`` at each confining pressure in
    ``confining_pa`` (Pa, > 0). Returns the Mohr-Coulomb envelopes of the peaks and the critical
    states (``peak_friction_angle_deg``, ``peak_cohesion_pa``, ``bulk_friction`` = tan of the peak
    angle, ``critical_friction_angle_deg``, ``critical_cohesion_pa``, their standard errors,
    ``compacted``).

    Keyword options (``sedem_biaxial_options``): radius_min, radius_max, radius_mean (m),
    rotation (0), viscous_damping (1e5), time_step_safety (0.3), discs (1000), seed (1),
    threads (1), compaction_friction (0.1), max_axial_strain (0.15), critical_from (0.10).
    """
    p = float_array("confining_pa", np.atleast_1d(confining_pa), ndim=1)
    m = fill_struct(capi.material(), material or {}, "calibrate_biaxial: material")
    o = fill_struct(capi.biaxial_options(), options, "calibrate_biaxial")
    r = capi.biaxial_result()
    capi.calibrate_biaxial(m, o, p, None, 0, r)
    return struct_dict(r)
