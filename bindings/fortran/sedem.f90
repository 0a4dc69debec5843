!> sedem: Fortran 2008 bindings of the sedem C API (include/sedem/sedem.h).
!>
!> Two layers in one module:
!>  1. bind(C) interfaces to every C function under its C name (sedem_create, sedem_step, ...),
!>     the option and result structs as interoperable derived types (type(sedem_options), ...),
!>     and the enumerators as named constants (SEDEM_OK, SEDEM_FIELD_POSITION, ...). Handles are
!>     type(c_ptr), strings are NUL-terminated character(kind=c_char) arrays, buffers are
!>     assumed-size arrays passed with their length. Where C accepts NULL for an optional
!>     pointer, pass a real argument instead (an initialised struct, or an array of zeros).
!>  2. type(sedem_simulation), an object with type-bound procedures that convert Fortran
!>     strings and arrays, return allocatable arrays and return an integer status
!>     (SEDEM_OK = 0); sim%last_error() gives the message of the last failed call. Analysis
!>     procedures on arrays (surface_profile_of, measure_front, measure_failure_depth, strain_between, strain_grid,
!>     classify_trajectory) are module procedures; their messages: sedem_error_message().
!>
!> Units are SI (per metre of thickness). Per-disc arrays are in ascending id order; 2-vectors are
!> stored as columns, xy(1:2, n) = (x, y) of disc n, matching the C layout x0 y0 x1 y1 ...
!> A simulation is not thread-safe, and the wrappers' own messages (size checks) are kept per
!> object or, for the module procedures, in one module variable.
module sedem
  use, intrinsic :: iso_c_binding
  implicit none
  private

  ! ---- versions, status codes ------------------------------------------------------------------
  integer(c_int), parameter, public :: SEDEM_VERSION_MAJOR = 0, SEDEM_VERSION_MINOR = 1, &
                                       SEDEM_VERSION_PATCH = 0
  integer(c_int), parameter, public :: &
    SEDEM_OK = 0, SEDEM_ERR_NULL_ARGUMENT = 1, SEDEM_ERR_INVALID_ARGUMENT = 2, &
    SEDEM_ERR_UNKNOWN_ID = 3, SEDEM_ERR_BUFFER_TOO_SMALL = 4, SEDEM_ERR_WRONG_ORDER = 5, &
    SEDEM_ERR_UNSTABLE_TIME_STEP = 6, SEDEM_ERR_EFFECT_OFF = 7, SEDEM_ERR_OUT_OF_MEMORY = 8, &
    SEDEM_ERR_INTERNAL = 9, SEDEM_ERR_INSTABILITY = 10, SEDEM_ERR_CANCELLED = 11

  ! ---- effects (bits of sedem_options%effects) ----------------------------------------------
  integer(c_int32_t), parameter, public :: &
    SEDEM_EFFECT_ROTATION = 1, SEDEM_EFFECT_NORMAL_DASHPOT = 2, SEDEM_EFFECT_VISCOUS_DAMPING = 4, &
    SEDEM_EFFECT_BODY_MOTION = 8, SEDEM_EFFECT_ENERGY_TRACKING = 16, SEDEM_EFFECT_ROLLING_RESISTANCE = 32, &
    SEDEM_EFFECT_BONDS = 64

  ! ---- flags of sedem_run_file_create -----------------------------------------------------------
  integer(c_int32_t), parameter :: SEDEM_RUN_FILE_VTK_SERIES = 1

  ! ---- instability causes, fields, placements -------------------------------------------------
  integer(c_int32_t), parameter, public :: &
    SEDEM_INSTABILITY_NONE = 0, SEDEM_INSTABILITY_NON_FINITE = 1, SEDEM_INSTABILITY_OVERLAP = 2, &
    SEDEM_INSTABILITY_SPEED = 3
  integer(c_int), parameter, public :: &
    SEDEM_FIELD_POSITION = 0, SEDEM_FIELD_VELOCITY = 1, SEDEM_FIELD_FORCE = 2, &
    SEDEM_FIELD_RADIUS = 3, SEDEM_FIELD_MASS = 4, SEDEM_FIELD_CREATION_TIME = 5, &
    SEDEM_FIELD_ANGLE = 6, SEDEM_FIELD_ANGULAR_VELOCITY = 7, SEDEM_FIELD_TORQUE = 8
  integer(c_int32_t), parameter, public :: SEDEM_BOND_BROKE_IN_TENSION = 1, SEDEM_BOND_BROKE_IN_SHEAR = 2
  integer(c_int), parameter, public :: SEDEM_PLACEMENT_SHORELINE = 0, SEDEM_PLACEMENT_WAVE_BASE = 1
  integer(c_int), parameter, public :: &
    SEDEM_ACCURACY_DRAFT = 0, SEDEM_ACCURACY_STANDARD = 1, SEDEM_ACCURACY_REFERENCE = 2
  integer(c_int), parameter, public :: &
    SEDEM_RECORD_DEPOSITION_TIME = 0, SEDEM_RECORD_PACKAGE = 1, SEDEM_RECORD_PACKET = 2, &
    SEDEM_RECORD_DEPOSITION_DEPTH = 3, SEDEM_RECORD_SHORELINE_DISTANCE = 4, &
    SEDEM_RECORD_CUMULATIVE_MAX_SHEAR = 5, SEDEM_RECORD_CUMULATIVE_DILATION = 6, &
    SEDEM_RECORD_CUMULATIVE_ROTATION = 7, SEDEM_RECORD_COUNT = 8

  ! ---- analysis: strain components, front flags, trajectory classes --------------------------
  integer(c_int), parameter, public :: &
    SEDEM_STRAIN_MAX_SHEAR = 0, SEDEM_STRAIN_DILATION = 1, SEDEM_STRAIN_ROTATION = 2, &
    SEDEM_STRAIN_EXTENSION = 3, SEDEM_STRAIN_SHORTENING = 4, SEDEM_STRAIN_NEIGHBOURS = 5, &
    SEDEM_STRAIN_COMPONENT_COUNT = 6
  integer(c_int32_t), parameter, public :: &
    SEDEM_FRONT_SHORELINE = 1, SEDEM_FRONT_BRINK = 2, SEDEM_FRONT_TOE = 4, &
    SEDEM_FRONT_TOE_AT_END = 8, SEDEM_FRONT_FORESET = 16
  integer(c_int32_t), parameter, public :: &
    SEDEM_TRAJECTORY_STATIONARY = 0, SEDEM_TRAJECTORY_PROGRADATION = 1, &
    SEDEM_TRAJECTORY_AGGRADATION = 2, SEDEM_TRAJECTORY_RETROGRADATION = 3, &
    SEDEM_TRAJECTORY_FALL = 4
  integer(c_int32_t), parameter, public :: SEDEM_FAILURE_FRONT = 1, SEDEM_FAILURE_BAND = 2

  ! ---- interoperable structs (field order and types exactly as in sedem.h) -------------------
  !> sedem_options: creation options; initialise with sedem_options_init or sedem_default_options.
  type, bind(C), public :: sedem_options
    integer(c_size_t) :: struct_size
    integer(c_int32_t) :: effects            ! OR of SEDEM_EFFECT_* (uint32_t)
    integer(c_int) :: threads
    real(c_double) :: domain_min(2), domain_max(2)   ! m
    real(c_double) :: gravity(2)             ! m/s^2
    real(c_double) :: viscous_damping        ! kg/s per m
    real(c_double) :: neighbour_skin         ! m
    real(c_double) :: time_step_safety
    integer(c_int64_t) :: guard_interval_steps   ! uint64_t
    real(c_double) :: guard_max_overlap_ratio
    real(c_double) :: guard_max_speed        ! m/s
  end type

  !> sedem_instability: the last failure of the instability guard.
  type, bind(C), public :: sedem_instability
    integer(c_size_t) :: struct_size
    integer(c_int32_t) :: cause              ! SEDEM_INSTABILITY_*
    integer(c_int64_t) :: step
    real(c_double) :: time                   ! s
    integer(c_int64_t) :: disc_id, other_id  ! uint64_t; -1 (UINT64_MAX) for none
    real(c_double) :: value, limit
    integer(c_int64_t) :: restored_step
  end type

  !> sedem_material
  type, bind(C), public :: sedem_material
    integer(c_size_t) :: struct_size
    real(c_double) :: density                ! kg/m^3
    real(c_double) :: normal_stiffness       ! N/m per m
    real(c_double) :: shear_stiffness        ! N/m per m
    real(c_double) :: friction
    real(c_double) :: normal_damping_ratio
    real(c_double) :: rolling_friction
    real(c_double) :: rolling_damping_ratio
  end type

  !> sedem_bond_params (0 stiffness: the pair's contact stiffness; strengths must be set)
  type, bind(C), public :: sedem_bond_params
    integer(c_size_t) :: struct_size
    real(c_double) :: normal_stiffness       ! N/m per m
    real(c_double) :: shear_stiffness        ! N/m per m
    real(c_double) :: tensile_strength       ! N per m
    real(c_double) :: shear_strength         ! N per m
  end type

  !> sedem_diagnostics
  type, bind(C), public :: sedem_diagnostics
    integer(c_size_t) :: struct_size
    real(c_double) :: kinetic_energy, elastic_energy, gravitational_energy   ! J per m
    real(c_double) :: dissipated_energy      ! J per m, NaN unless dissipation_tracked == 1
    integer(c_int) :: dissipation_tracked
    integer(c_int64_t) :: contact_count, boundary_contact_count
    real(c_double) :: max_overlap_ratio
    integer(c_int64_t) :: neighbour_rebuilds
    integer(c_size_t) :: memory_bytes
  end type

  !> sedem_area_balance: where a scene's supplied sediment went (m^2);
  !> supplied_m2 = placed_m2 + unplaced_m2 + carried_m2.
  type, bind(C), public :: sedem_area_balance
    integer(c_size_t) :: struct_size
    integer(c_int64_t) :: packages
    real(c_double) :: supplied_m2, placed_m2, unplaced_m2, carried_m2
    real(c_double) :: last_supplied_m2, last_placed_m2, last_unplaced_m2
  end type

  !> sedem_package: a host-placed sediment package.
  type, bind(C), public :: sedem_package
    integer(c_size_t) :: struct_size
    real(c_double) :: area                   ! m^2
    integer(c_int32_t) :: material
    real(c_double) :: radius_min, radius_max, radius_mean   ! m
    integer(c_int) :: placement              ! SEDEM_PLACEMENT_*
    real(c_double) :: sea_level              ! m
    integer(c_int) :: direction              ! +1 / -1
    real(c_double) :: wave_base              ! m
    real(c_double) :: x_range(2)             ! m
    integer(c_int64_t) :: seed               ! uint64_t
  end type

  !> sedem_strain_options
  type, bind(C), public :: sedem_strain_options
    integer(c_size_t) :: struct_size
    real(c_double) :: neighbour_radius_m     ! m, must be set (> 0)
    integer(c_int32_t) :: min_neighbours
  end type

  !> sedem_grid: nx x nz cells of dx x dz (m), cell (0, 0) with lower-left corner (x0, z0).
  type, bind(C), public :: sedem_grid
    integer(c_size_t) :: struct_size
    real(c_double) :: x0, z0, dx, dz
    integer(c_size_t) :: nx, nz
  end type

  !> sedem_front_options
  type, bind(C), public :: sedem_front_options
    integer(c_size_t) :: struct_size
    real(c_double) :: sea_level_m
    integer(c_int32_t) :: direction
    real(c_double) :: window_m, brink_slope_deg, toe_slope_deg
    real(c_double) :: foreset_low_fraction, foreset_high_fraction
    real(c_double) :: min_front_height_m, gap_fill_m
  end type

  !> sedem_front: front metrics; quantities not found are NaN.
  type, bind(C), public :: sedem_front
    integer(c_size_t) :: struct_size
    integer(c_int32_t) :: flags              ! OR of SEDEM_FRONT_* (uint32_t)
    real(c_double) :: shoreline_x_m
    real(c_double) :: brink_x_m, brink_z_m
    real(c_double) :: toe_x_m, toe_z_m
    real(c_double) :: foreset_dip_deg, foreset_fit_rms_m, front_height_m
    integer(c_size_t) :: foreset_samples
    real(c_double) :: window_used_m
  end type

  !> sedem_failure_options
  type, bind(C), public :: sedem_failure_options
    integer(c_size_t) :: struct_size
    integer(c_int32_t) :: direction
    real(c_double) :: band_strain, link_factor, min_band_extent_m, landward_margin_fraction
  end type

  !> sedem_failure: failure depth at a front; quantities not found are NaN.
  type, bind(C), public :: sedem_failure
    integer(c_size_t) :: struct_size
    integer(c_int32_t) :: flags              ! OR of SEDEM_FAILURE_* (uint32_t)
    real(c_double) :: depth_m, depth_fraction
    real(c_double) :: deepest_x_m, deepest_z_m
    integer(c_size_t) :: band_discs
    real(c_double) :: band_x_min_m, band_x_max_m
    integer(c_size_t) :: bands, localised_discs
    real(c_double) :: min_band_extent_used_m
  end type

  !> sedem_repose_options: angle-of-repose test (sedem_calibrate_repose)
  type, bind(C), public :: sedem_repose_options
    integer(c_size_t) :: struct_size
    real(c_double) :: radius_min, radius_max, radius_mean   ! m
    integer(c_int32_t) :: rotation
    real(c_double) :: viscous_damping, gravity, time_step_safety
    integer(c_size_t) :: discs, discs_per_pour
    integer(c_int64_t) :: seed                 ! uint64_t
    integer(c_int32_t) :: threads
  end type

  !> sedem_repose_result
  type, bind(C), public :: sedem_repose_result
    integer(c_size_t) :: struct_size
    real(c_double) :: angle_deg, bulk_angle_deg, fit_residual_m
    real(c_double) :: runout_m, height_m
    integer(c_int32_t) :: settled
    integer(c_int64_t) :: lost                 ! uint64_t
    real(c_double) :: max_overlap_ratio, model_time_s
    integer(c_int64_t) :: steps                ! uint64_t
  end type

  !> sedem_biaxial_options: biaxial compression test (sedem_calibrate_biaxial)
  type, bind(C), public :: sedem_biaxial_options
    integer(c_size_t) :: struct_size
    real(c_double) :: radius_min, radius_max, radius_mean   ! m
    integer(c_int32_t) :: rotation
    real(c_double) :: viscous_damping, time_step_safety
    integer(c_size_t) :: discs
    integer(c_int64_t) :: seed                 ! uint64_t
    integer(c_int32_t) :: threads
    real(c_double) :: compaction_friction, max_axial_strain, critical_from
  end type

  !> sedem_biaxial_test: one confining pressure
  type, bind(C), public :: sedem_biaxial_test
    real(c_double) :: confining_pa, porosity, peak_angle_deg, peak_axial_strain, critical_angle_deg
    integer(c_int32_t) :: compacted
  end type

  !> sedem_biaxial_result: Mohr-Coulomb envelopes of the peaks and critical states
  type, bind(C), public :: sedem_biaxial_result
    integer(c_size_t) :: struct_size
    real(c_double) :: peak_friction_angle_deg, peak_friction_angle_se_deg
    real(c_double) :: peak_cohesion_pa, peak_cohesion_se_pa
    real(c_double) :: bulk_friction
    real(c_double) :: critical_friction_angle_deg, critical_friction_angle_se_deg
    real(c_double) :: critical_cohesion_pa, critical_cohesion_se_pa
    integer(c_int32_t) :: compacted
  end type

  ! ---- the C functions ------------------------------------------------------------------------
  public :: sedem_last_error, sedem_status_name, sedem_version_string, sedem_abi_version
  public :: sedem_options_init, sedem_instability_init, sedem_get_instability, sedem_options_set_accuracy
  public :: sedem_create, sedem_destroy, sedem_get_effects
  public :: sedem_material_init, sedem_add_material, sedem_get_material_count
  public :: sedem_set_body_rolling_friction
  public :: sedem_add_body, sedem_add_polyline, sedem_set_body_motion, sedem_get_body_count
  public :: sedem_get_segment_count, sedem_get_segments, sedem_get_body_pose
  public :: sedem_add_elements, sedem_get_segment_radii
  public :: sedem_add_discs, sedem_remove_discs, sedem_get_disc_count, sedem_get_lost_count
  public :: sedem_bond_params_init, sedem_add_bonds, sedem_bond_touching, sedem_get_bond_counts
  public :: sedem_get_bonds, sedem_get_bond_breaks
  public :: sedem_field_components, sedem_get_field, sedem_get_ids, sedem_get_materials
  public :: sedem_set_time_step, sedem_get_time_step, sedem_get_time_step_limit
  public :: sedem_step, sedem_advance, sedem_get_time, sedem_get_step_count
  public :: sedem_diagnostics_init, sedem_get_diagnostics, sedem_package_init, sedem_add_package
  public :: sedem_create_from_scene_file, sedem_create_from_scene_text, sedem_scene_run_until
  public :: sedem_save, sedem_load, sedem_set_cancel_callback
  public :: sedem_run_file_create, sedem_run_file_write, sedem_run_file_close, sedem_run_file_get_snapshot_count
  public :: sedem_run_file_last_error, SEDEM_RUN_FILE_VTK_SERIES
  public :: sedem_scene_get_time, sedem_scene_get_sea_level, sedem_scene_get_deposition_times
  public :: sedem_scene_get_disc_records, sedem_scene_get_duration, sedem_scene_get_package_interval
  public :: sedem_scene_get_profile_spacing
  public :: sedem_scene_set_sea_level, sedem_scene_set_supply_rate, sedem_scene_get_supply_rate
  public :: sedem_area_balance_init, sedem_scene_get_area_balance
  public :: sedem_scene_set_slip_rate, sedem_scene_get_slip_rate, sedem_scene_set_tilt_rate, sedem_scene_get_tilt_rate
  public :: sedem_strain_options_init, sedem_strain_between, sedem_grid_init, sedem_strain_grid
  public :: sedem_surface_profile, sedem_surface_profile_of
  public :: sedem_front_options_init, sedem_front_init, sedem_measure_front
  public :: sedem_failure_options_init, sedem_failure_init, sedem_measure_failure_depth
  public :: sedem_repose_options_init, sedem_repose_result_init, sedem_calibrate_repose
  public :: sedem_biaxial_options_init, sedem_biaxial_result_init, sedem_calibrate_biaxial
  public :: sedem_classify_trajectory

  interface
    function sedem_last_error(sim) bind(C, name="sedem_last_error") result(message)
      import :: c_ptr
      type(c_ptr), value :: sim
      type(c_ptr) :: message
    end function
    function sedem_status_name(status) bind(C, name="sedem_status_name") result(name)
      import :: c_ptr, c_int
      integer(c_int), value :: status
      type(c_ptr) :: name
    end function
    function sedem_version_string() bind(C, name="sedem_version_string") result(version)
      import :: c_ptr
      type(c_ptr) :: version
    end function
    function sedem_abi_version() bind(C, name="sedem_abi_version") result(version)
      import :: c_int
      integer(c_int) :: version
    end function

    subroutine sedem_options_init(options) bind(C, name="sedem_options_init")
      import :: sedem_options
      type(sedem_options), intent(inout) :: options
    end subroutine
    function sedem_options_set_accuracy(options, accuracy) bind(C, name="sedem_options_set_accuracy") &
        result(status)
      import :: sedem_options, c_int
      type(sedem_options), intent(inout) :: options
      integer(c_int), value :: accuracy
      integer(c_int) :: status
    end function
    subroutine sedem_instability_init(instability) bind(C, name="sedem_instability_init")
      import :: sedem_instability
      type(sedem_instability), intent(inout) :: instability
    end subroutine
    function sedem_get_instability(sim, instability) bind(C, name="sedem_get_instability") result(status)
      import :: c_ptr, c_int, sedem_instability
      type(c_ptr), value :: sim
      type(sedem_instability), intent(inout) :: instability
      integer(c_int) :: status
    end function
    function sedem_create(options, sim) bind(C, name="sedem_create") result(status)
      import :: c_ptr, c_int, sedem_options
      type(sedem_options), intent(in) :: options
      type(c_ptr), intent(out) :: sim
      integer(c_int) :: status
    end function
    subroutine sedem_destroy(sim) bind(C, name="sedem_destroy")
      import :: c_ptr
      type(c_ptr), value :: sim
    end subroutine
    function sedem_get_effects(sim, effects) bind(C, name="sedem_get_effects") result(status)
      import :: c_ptr, c_int, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: effects
      integer(c_int) :: status
    end function

    subroutine sedem_material_init(material) bind(C, name="sedem_material_init")
      import :: sedem_material
      type(sedem_material), intent(inout) :: material
    end subroutine
    function sedem_add_material(sim, material, material_id) bind(C, name="sedem_add_material") result(status)
      import :: c_ptr, c_int, c_int32_t, sedem_material
      type(c_ptr), value :: sim
      type(sedem_material), intent(in) :: material
      integer(c_int32_t), intent(out) :: material_id
      integer(c_int) :: status
    end function
    function sedem_get_material_count(sim, count) bind(C, name="sedem_get_material_count") result(status)
      import :: c_ptr, c_int, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: count
      integer(c_int) :: status
    end function

    function sedem_add_body(sim, friction, body_id) bind(C, name="sedem_add_body") result(status)
      import :: c_ptr, c_int, c_int32_t, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: friction
      integer(c_int32_t), intent(out) :: body_id
      integer(c_int) :: status
    end function
    function sedem_set_body_rolling_friction(sim, body_id, rolling_friction) &
        bind(C, name="sedem_set_body_rolling_friction") result(status)
      import :: c_ptr, c_int, c_int32_t, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: body_id
      real(c_double), value :: rolling_friction
      integer(c_int) :: status
    end function
    function sedem_add_polyline(sim, body_id, xy, n_points, closed, first_segment) &
        bind(C, name="sedem_add_polyline") result(status)
      import :: c_ptr, c_int, c_int32_t, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: body_id
      real(c_double), intent(in) :: xy(*)
      integer(c_size_t), value :: n_points
      integer(c_int), value :: closed
      integer(c_int32_t), intent(out) :: first_segment
      integer(c_int) :: status
    end function
    function sedem_add_elements(sim, body_id, xy, radii, n, first_segment) &
        bind(C, name="sedem_add_elements") result(status)
      import :: c_ptr, c_int, c_int32_t, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: body_id
      real(c_double), intent(in) :: xy(*), radii(*)
      integer(c_size_t), value :: n
      integer(c_int32_t), intent(out) :: first_segment
      integer(c_int) :: status
    end function
    function sedem_get_segment_radii(sim, radii, length, needed) bind(C, name="sedem_get_segment_radii") result(status)
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: radii(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_set_body_motion(sim, body_id, velocity, omega, pivot) &
        bind(C, name="sedem_set_body_motion") result(status)
      import :: c_ptr, c_int, c_int32_t, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: body_id
      real(c_double), intent(in) :: velocity(2)
      real(c_double), value :: omega
      real(c_double), intent(in) :: pivot(2)
      integer(c_int) :: status
    end function
    function sedem_get_body_count(sim, count) bind(C, name="sedem_get_body_count") result(status)
      import :: c_ptr, c_int, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: count
      integer(c_int) :: status
    end function
    function sedem_get_segment_count(sim, count) bind(C, name="sedem_get_segment_count") result(status)
      import :: c_ptr, c_int, c_size_t
      type(c_ptr), value :: sim
      integer(c_size_t), intent(out) :: count
      integer(c_int) :: status
    end function
    function sedem_get_segments(sim, xyxy, length, needed) bind(C, name="sedem_get_segments") result(status)
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: xyxy(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_get_body_pose(sim, body_id, angle, offset) bind(C, name="sedem_get_body_pose") result(status)
      import :: c_ptr, c_int, c_int32_t, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: body_id
      real(c_double), intent(out) :: angle
      real(c_double), intent(out) :: offset(2)
      integer(c_int) :: status
    end function

    function sedem_add_discs(sim, n, xy, radii, materials, vxy, ids) bind(C, name="sedem_add_discs") result(status)
      import :: c_ptr, c_int, c_int32_t, c_int64_t, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: xy(*), radii(*)
      integer(c_int32_t), intent(in) :: materials(*)
      real(c_double), intent(in) :: vxy(*)
      integer(c_int64_t), intent(out) :: ids(*)
      integer(c_int) :: status
    end function
    function sedem_remove_discs(sim, n, ids) bind(C, name="sedem_remove_discs") result(status)
      import :: c_ptr, c_int, c_int64_t, c_size_t
      type(c_ptr), value :: sim
      integer(c_size_t), value :: n
      integer(c_int64_t), intent(in) :: ids(*)
      integer(c_int) :: status
    end function
    function sedem_get_disc_count(sim, count) bind(C, name="sedem_get_disc_count") result(status)
      import :: c_ptr, c_int, c_size_t
      type(c_ptr), value :: sim
      integer(c_size_t), intent(out) :: count
      integer(c_int) :: status
    end function
    function sedem_get_lost_count(sim, count) bind(C, name="sedem_get_lost_count") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: count
      integer(c_int) :: status
    end function
    subroutine sedem_bond_params_init(params) bind(C, name="sedem_bond_params_init")
      import :: sedem_bond_params
      type(sedem_bond_params), intent(inout) :: params
    end subroutine
    function sedem_add_bonds(sim, n, ids_a, ids_b, params) bind(C, name="sedem_add_bonds") result(status)
      import :: c_ptr, c_int, c_int64_t, c_size_t, sedem_bond_params
      type(c_ptr), value :: sim
      integer(c_size_t), value :: n
      integer(c_int64_t), intent(in) :: ids_a(*), ids_b(*)
      type(sedem_bond_params), intent(in) :: params
      integer(c_int) :: status
    end function
    function sedem_bond_touching(sim, n, ids, partner_material, max_gap_m, params, made) &
        bind(C, name="sedem_bond_touching") result(status)
      import :: c_ptr, c_int, c_int32_t, c_int64_t, c_size_t, c_double, sedem_bond_params
      type(c_ptr), value :: sim
      integer(c_size_t), value :: n
      integer(c_int64_t), intent(in) :: ids(*)
      integer(c_int32_t), value :: partner_material
      real(c_double), value :: max_gap_m
      type(sedem_bond_params), intent(in) :: params
      integer(c_int64_t), intent(out) :: made
      integer(c_int) :: status
    end function
    function sedem_get_bond_counts(sim, intact, broken, dropped) bind(C, name="sedem_get_bond_counts") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: intact, broken, dropped
      integer(c_int) :: status
    end function
    function sedem_get_bonds(sim, ids, tension, shear_force, created, length, needed) &
        bind(C, name="sedem_get_bonds") result(status)
      import :: c_ptr, c_int, c_int64_t, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: ids(*)
      real(c_double), intent(out) :: tension(*), shear_force(*), created(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_get_bond_breaks(sim, first, ids, time, xy, force, mode, length, needed) &
        bind(C, name="sedem_get_bond_breaks") result(status)
      import :: c_ptr, c_int, c_int32_t, c_int64_t, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_size_t), value :: first
      integer(c_int64_t), intent(out) :: ids(*)
      real(c_double), intent(out) :: time(*), xy(*), force(*)
      integer(c_int32_t), intent(out) :: mode(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_field_components(field) bind(C, name="sedem_field_components") result(components)
      import :: c_int
      integer(c_int), value :: field
      integer(c_int) :: components
    end function
    function sedem_get_field(sim, field, out, length, needed) bind(C, name="sedem_get_field") result(status)
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_int), value :: field
      real(c_double), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_get_ids(sim, out, length, needed) bind(C, name="sedem_get_ids") result(status)
      import :: c_ptr, c_int, c_int64_t, c_size_t
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_get_materials(sim, out, length, needed) bind(C, name="sedem_get_materials") result(status)
      import :: c_ptr, c_int, c_int32_t, c_size_t
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function

    function sedem_set_time_step(sim, dt) bind(C, name="sedem_set_time_step") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: dt
      integer(c_int) :: status
    end function
    function sedem_get_time_step(sim, dt) bind(C, name="sedem_get_time_step") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: dt
      integer(c_int) :: status
    end function
    function sedem_get_time_step_limit(sim, dt_limit) bind(C, name="sedem_get_time_step_limit") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: dt_limit
      integer(c_int) :: status
    end function
    function sedem_step(sim, n) bind(C, name="sedem_step") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: n
      integer(c_int) :: status
    end function
    function sedem_advance(sim, duration) bind(C, name="sedem_advance") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: duration
      integer(c_int) :: status
    end function
    function sedem_get_time(sim, time) bind(C, name="sedem_get_time") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: time
      integer(c_int) :: status
    end function
    function sedem_get_step_count(sim, steps) bind(C, name="sedem_get_step_count") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: steps
      integer(c_int) :: status
    end function

    subroutine sedem_diagnostics_init(diagnostics) bind(C, name="sedem_diagnostics_init")
      import :: sedem_diagnostics
      type(sedem_diagnostics), intent(inout) :: diagnostics
    end subroutine
    function sedem_get_diagnostics(sim, diagnostics) bind(C, name="sedem_get_diagnostics") result(status)
      import :: c_ptr, c_int, sedem_diagnostics
      type(c_ptr), value :: sim
      type(sedem_diagnostics), intent(inout) :: diagnostics
      integer(c_int) :: status
    end function

    subroutine sedem_package_init(package) bind(C, name="sedem_package_init")
      import :: sedem_package
      type(sedem_package), intent(inout) :: package
    end subroutine
    function sedem_add_package(sim, package, placed, area_placed, complete) &
        bind(C, name="sedem_add_package") result(status)
      import :: c_ptr, c_int, c_size_t, c_double, sedem_package
      type(c_ptr), value :: sim
      type(sedem_package), intent(in) :: package
      integer(c_size_t), intent(out) :: placed
      real(c_double), intent(out) :: area_placed
      integer(c_int), intent(out) :: complete
      integer(c_int) :: status
    end function

    function sedem_create_from_scene_file(path, sim) bind(C, name="sedem_create_from_scene_file") result(status)
      import :: c_ptr, c_int, c_char
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: sim
      integer(c_int) :: status
    end function
    function sedem_create_from_scene_text(yaml, name, sim) bind(C, name="sedem_create_from_scene_text") result(status)
      import :: c_ptr, c_int, c_char
      character(kind=c_char), intent(in) :: yaml(*), name(*)
      type(c_ptr), intent(out) :: sim
      integer(c_int) :: status
    end function
    function sedem_scene_run_until(sim, t_ka) bind(C, name="sedem_scene_run_until") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: t_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_time(sim, t_ka) bind(C, name="sedem_scene_get_time") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: t_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_sea_level(sim, sea_level_m) bind(C, name="sedem_scene_get_sea_level") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: sea_level_m
      integer(c_int) :: status
    end function
    function sedem_scene_set_sea_level(sim, sea_level_m) bind(C, name="sedem_scene_set_sea_level") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: sea_level_m
      integer(c_int) :: status
    end function
    function sedem_scene_set_supply_rate(sim, area_m2_per_ka) bind(C, name="sedem_scene_set_supply_rate") &
        result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: area_m2_per_ka
      integer(c_int) :: status
    end function
    subroutine sedem_area_balance_init(balance) bind(C, name="sedem_area_balance_init")
      import :: sedem_area_balance
      type(sedem_area_balance), intent(inout) :: balance
    end subroutine
    function sedem_scene_get_area_balance(sim, balance) bind(C, name="sedem_scene_get_area_balance") result(status)
      import :: c_ptr, c_int, sedem_area_balance
      type(c_ptr), value :: sim
      type(sedem_area_balance), intent(inout) :: balance
      integer(c_int) :: status
    end function
    function sedem_scene_get_supply_rate(sim, area_m2_per_ka) bind(C, name="sedem_scene_get_supply_rate") &
        result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: area_m2_per_ka
      integer(c_int) :: status
    end function
    function sedem_scene_set_slip_rate(sim, rate_m_per_ka) bind(C, name="sedem_scene_set_slip_rate") &
        result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: rate_m_per_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_slip_rate(sim, rate_m_per_ka) bind(C, name="sedem_scene_get_slip_rate") &
        result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: rate_m_per_ka
      integer(c_int) :: status
    end function
    function sedem_scene_set_tilt_rate(sim, rate_deg_per_ka) bind(C, name="sedem_scene_set_tilt_rate") &
        result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: rate_deg_per_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_tilt_rate(sim, rate_deg_per_ka) bind(C, name="sedem_scene_get_tilt_rate") &
        result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: rate_deg_per_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_deposition_times(sim, out, length, needed) &
        bind(C, name="sedem_scene_get_deposition_times") result(status)
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_scene_get_duration(sim, duration_ka) bind(C, name="sedem_scene_get_duration") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: duration_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_package_interval(sim, interval_ka) &
        bind(C, name="sedem_scene_get_package_interval") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: interval_ka
      integer(c_int) :: status
    end function
    function sedem_scene_get_profile_spacing(sim, spacing_m) &
        bind(C, name="sedem_scene_get_profile_spacing") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: spacing_m
      integer(c_int) :: status
    end function
    function sedem_scene_get_disc_records(sim, record, out, length, needed) &
        bind(C, name="sedem_scene_get_disc_records") result(status)
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_int), value :: record
      real(c_double), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function

    subroutine sedem_strain_options_init(options) bind(C, name="sedem_strain_options_init")
      import :: sedem_strain_options
      type(sedem_strain_options), intent(inout) :: options
    end subroutine
    function sedem_strain_between(n_ref, ref_ids, ref_xy, n_cur, cur_ids, cur_xy, options, out, length, &
                                  needed) bind(C, name="sedem_strain_between") result(status)
      import :: c_int, c_int64_t, c_double, c_size_t, sedem_strain_options
      integer(c_size_t), value :: n_ref
      integer(c_int64_t), intent(in) :: ref_ids(*)
      real(c_double), intent(in) :: ref_xy(*)
      integer(c_size_t), value :: n_cur
      integer(c_int64_t), intent(in) :: cur_ids(*)
      real(c_double), intent(in) :: cur_xy(*)
      type(sedem_strain_options), intent(in) :: options
      real(c_double), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    subroutine sedem_grid_init(grid) bind(C, name="sedem_grid_init")
      import :: sedem_grid
      type(sedem_grid), intent(inout) :: grid
    end subroutine
    function sedem_strain_grid(n_ref, ref_ids, ref_xy, n_cur, cur_ids, cur_xy, options, component, grid, &
                               out, length, needed) bind(C, name="sedem_strain_grid") result(status)
      import :: c_int, c_int64_t, c_double, c_size_t, sedem_strain_options, sedem_grid
      integer(c_size_t), value :: n_ref
      integer(c_int64_t), intent(in) :: ref_ids(*)
      real(c_double), intent(in) :: ref_xy(*)
      integer(c_size_t), value :: n_cur
      integer(c_int64_t), intent(in) :: cur_ids(*)
      real(c_double), intent(in) :: cur_xy(*)
      type(sedem_strain_options), intent(in) :: options
      integer(c_int), value :: component
      type(sedem_grid), intent(in) :: grid
      real(c_double), intent(out) :: out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function
    function sedem_surface_profile(sim, n, x, z) bind(C, name="sedem_surface_profile") result(status)
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: sim
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: z(*)
      integer(c_int) :: status
    end function
    function sedem_surface_profile_of(n_discs, disc_xz, radii, n_segments, segments, n, x, z) &
        bind(C, name="sedem_surface_profile_of") result(status)
      import :: c_int, c_double, c_size_t
      integer(c_size_t), value :: n_discs
      real(c_double), intent(in) :: disc_xz(*), radii(*)
      integer(c_size_t), value :: n_segments
      real(c_double), intent(in) :: segments(*)
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: z(*)
      integer(c_int) :: status
    end function
    subroutine sedem_front_options_init(options) bind(C, name="sedem_front_options_init")
      import :: sedem_front_options
      type(sedem_front_options), intent(inout) :: options
    end subroutine
    subroutine sedem_front_init(front) bind(C, name="sedem_front_init")
      import :: sedem_front
      type(sedem_front), intent(inout) :: front
    end subroutine
    function sedem_measure_front(n, x, z, options, front) bind(C, name="sedem_measure_front") result(status)
      import :: c_int, c_double, c_size_t, sedem_front_options, sedem_front
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*), z(*)
      type(sedem_front_options), intent(in) :: options
      type(sedem_front), intent(inout) :: front
      integer(c_int) :: status
    end function
    subroutine sedem_failure_options_init(options) bind(C, name="sedem_failure_options_init")
      import :: sedem_failure_options
      type(sedem_failure_options), intent(inout) :: options
    end subroutine
    subroutine sedem_failure_init(failure) bind(C, name="sedem_failure_init")
      import :: sedem_failure
      type(sedem_failure), intent(inout) :: failure
    end subroutine
    function sedem_measure_failure_depth(n_discs, disc_xz, radii, shear_strain, n_profile, profile_x, profile_z, &
        front, options, failure) bind(C, name="sedem_measure_failure_depth") result(status)
      import :: c_int, c_double, c_size_t, sedem_front, sedem_failure_options, sedem_failure
      integer(c_size_t), value :: n_discs
      real(c_double), intent(in) :: disc_xz(*), radii(*), shear_strain(*)
      integer(c_size_t), value :: n_profile
      real(c_double), intent(in) :: profile_x(*), profile_z(*)
      type(sedem_front), intent(in) :: front
      type(sedem_failure_options), intent(in) :: options
      type(sedem_failure), intent(inout) :: failure
      integer(c_int) :: status
    end function
    subroutine sedem_repose_options_init(options) bind(C, name="sedem_repose_options_init")
      import :: sedem_repose_options
      type(sedem_repose_options), intent(inout) :: options
    end subroutine
    subroutine sedem_repose_result_init(result) bind(C, name="sedem_repose_result_init")
      import :: sedem_repose_result
      type(sedem_repose_result), intent(inout) :: result
    end subroutine
    function sedem_calibrate_repose(material, options, result) bind(C, name="sedem_calibrate_repose") result(status)
      import :: c_int, sedem_material, sedem_repose_options, sedem_repose_result
      type(sedem_material), intent(in) :: material
      type(sedem_repose_options), intent(in) :: options
      type(sedem_repose_result), intent(inout) :: result
      integer(c_int) :: status
    end function
    subroutine sedem_biaxial_options_init(options) bind(C, name="sedem_biaxial_options_init")
      import :: sedem_biaxial_options
      type(sedem_biaxial_options), intent(inout) :: options
    end subroutine
    subroutine sedem_biaxial_result_init(result) bind(C, name="sedem_biaxial_result_init")
      import :: sedem_biaxial_result
      type(sedem_biaxial_result), intent(inout) :: result
    end subroutine
    function sedem_calibrate_biaxial(material, options, n_pressures, confining_pa, tests, length, needed, result) &
        bind(C, name="sedem_calibrate_biaxial") result(status)
      import :: c_int, c_double, c_size_t, sedem_material, sedem_biaxial_options, sedem_biaxial_test, &
                sedem_biaxial_result
      type(sedem_material), intent(in) :: material
      type(sedem_biaxial_options), intent(in) :: options
      integer(c_size_t), value :: n_pressures
      real(c_double), intent(in) :: confining_pa(*)
      type(sedem_biaxial_test), intent(inout) :: tests(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      type(sedem_biaxial_result), intent(inout) :: result
      integer(c_int) :: status
    end function
    function sedem_classify_trajectory(n, brink_xz, direction, tol_m, classes_out, length, needed) &
        bind(C, name="sedem_classify_trajectory") result(status)
      import :: c_int, c_int32_t, c_double, c_size_t
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: brink_xz(*)
      integer(c_int32_t), value :: direction
      real(c_double), value :: tol_m
      integer(c_int32_t), intent(out) :: classes_out(*)
      integer(c_size_t), value :: length
      integer(c_size_t), intent(out) :: needed
      integer(c_int) :: status
    end function

    pure function c_strlen(s) bind(C, name="strlen") result(n)
      import :: c_ptr, c_size_t
      type(c_ptr), value, intent(in) :: s
      integer(c_size_t) :: n
    end function
    ! Run files: the HDF5 + XDMF output of `sedem run`, from any host (sedem.h). The file handle
    ! is a type(c_ptr); its messages come from sedem_run_file_last_error.
    function sedem_run_file_create(sim, path, flags, file) bind(C, name="sedem_run_file_create") result(status)
      import :: c_ptr, c_int, c_char, c_int32_t
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int32_t), value :: flags
      type(c_ptr), intent(out) :: file
      integer(c_int) :: status
    end function
    function sedem_run_file_write(file, sim, time_ka, sea_level_m) bind(C, name="sedem_run_file_write") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: file, sim
      real(c_double), value :: time_ka, sea_level_m
      integer(c_int) :: status
    end function
    function sedem_run_file_close(file) bind(C, name="sedem_run_file_close") result(status)
      import :: c_ptr, c_int
      type(c_ptr), value :: file
      integer(c_int) :: status
    end function
    function sedem_run_file_last_error_c(file) bind(C, name="sedem_run_file_last_error") result(message)
      import :: c_ptr
      type(c_ptr), value :: file
      type(c_ptr) :: message
    end function
    function sedem_run_file_get_snapshot_count(file, count) bind(C, name="sedem_run_file_get_snapshot_count") &
        result(status)
      import :: c_ptr, c_int, c_size_t
      type(c_ptr), value :: file
      integer(c_size_t), intent(out) :: count
      integer(c_int) :: status
    end function
    ! A host's cancel test: fn is a bind(C) function of (type(c_ptr), value :: user) returning
    ! integer(c_int), nonzero to stop (sedem.h).
    function sedem_set_cancel_callback(sim, fn, user) bind(C, name="sedem_set_cancel_callback") result(status)
      import :: c_ptr, c_funptr, c_int
      type(c_ptr), value :: sim
      type(c_funptr), value :: fn
      type(c_ptr), value :: user
      integer(c_int) :: status
    end function
    ! Checkpoint and restart: the whole state to an HDF5 file and back (sedem.h).
    function sedem_save(sim, path) bind(C, name="sedem_save") result(status)
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int) :: status
    end function
    function sedem_load(path, sim) bind(C, name="sedem_load") result(status)
      import :: c_ptr, c_int, c_char
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: sim
      integer(c_int) :: status
    end function
  end interface

  ! ---- Fortran layer ---------------------------------------------------------------------------
  public :: sedem_simulation
  public :: sedem_default_options, sedem_default_material, sedem_default_package
  public :: sedem_default_strain_options, sedem_default_grid, sedem_default_front_options
  public :: sedem_default_failure_options, measure_failure_depth
  public :: sedem_version, sedem_status_string, sedem_error_message
  public :: surface_profile_of, measure_front, strain_between, strain_grid, classify_trajectory

  !> One simulator. Create it with create, from_scene_file or from_scene_text; destroy it with
  !> destroy (also done by the finaliser). Every procedure returning integer(c_int) returns a
  !> status (SEDEM_OK = 0); on failure nothing changed and last_error() says why. Copying an
  !> object would share its handle and is refused (error stop): pass it by reference.
  type :: sedem_simulation
    type(c_ptr) :: handle = c_null_ptr           !< the sedem_sim * for the C interfaces
    character(len=:), allocatable, private :: message
  contains
    procedure :: create => sim_create
    procedure :: from_scene_file => sim_from_scene_file
    procedure :: from_scene_text => sim_from_scene_text
    procedure :: load => sim_load
    procedure :: save => sim_save
    procedure :: destroy => sim_destroy
    procedure :: is_created => sim_is_created
    procedure :: last_error => sim_last_error
    procedure :: effects => sim_effects
    procedure :: add_material => sim_add_material
    procedure :: material_count => sim_material_count
    procedure :: add_body => sim_add_body
    procedure :: set_body_rolling_friction => sim_set_body_rolling_friction
    procedure :: add_polyline => sim_add_polyline
    procedure :: add_elements => sim_add_elements
    procedure :: get_segment_radii => sim_get_segment_radii
    procedure :: set_body_motion => sim_set_body_motion
    procedure :: body_count => sim_body_count
    procedure :: body_pose => sim_body_pose
    procedure :: segment_count => sim_segment_count
    procedure :: get_segments => sim_get_segments
    procedure :: add_discs => sim_add_discs
    procedure :: remove_discs => sim_remove_discs
    procedure :: disc_count => sim_disc_count
    procedure :: lost_count => sim_lost_count
    procedure :: add_bonds => sim_add_bonds
    procedure :: bond_touching => sim_bond_touching
    procedure :: bond_counts => sim_bond_counts
    procedure :: get_bonds => sim_get_bonds
    procedure :: get_bond_breaks => sim_get_bond_breaks
    procedure :: get_field => sim_get_field
    procedure :: get_positions => sim_get_positions
    procedure :: get_velocities => sim_get_velocities
    procedure :: get_forces => sim_get_forces
    procedure :: get_radii => sim_get_radii
    procedure :: get_masses => sim_get_masses
    procedure :: get_creation_times => sim_get_creation_times
    procedure :: get_ids => sim_get_ids
    procedure :: get_materials => sim_get_materials
    procedure :: set_time_step => sim_set_time_step
    procedure :: time_step => sim_time_step
    procedure :: time_step_limit => sim_time_step_limit
    procedure, private :: sim_step_i4, sim_step_i8
    generic :: step => sim_step_i4, sim_step_i8
    procedure :: advance => sim_advance
    procedure :: time => sim_time
    procedure :: step_count => sim_step_count
    procedure :: diagnostics => sim_diagnostics
    procedure :: instability => sim_instability
    procedure :: add_package => sim_add_package
    procedure :: scene_run_until => sim_scene_run_until
    procedure :: scene_time => sim_scene_time
    procedure :: scene_sea_level => sim_scene_sea_level
    procedure :: scene_set_sea_level => sim_scene_set_sea_level
    procedure :: scene_set_supply_rate => sim_scene_set_supply_rate
    procedure :: scene_set_slip_rate => sim_scene_set_slip_rate
    procedure :: scene_slip_rate => sim_scene_slip_rate
    procedure :: scene_set_tilt_rate => sim_scene_set_tilt_rate
    procedure :: scene_tilt_rate => sim_scene_tilt_rate
    procedure :: scene_supply_rate => sim_scene_supply_rate
    procedure :: scene_area_balance => sim_scene_area_balance
    procedure :: scene_deposition_times => sim_scene_deposition_times
    procedure :: scene_disc_records => sim_scene_disc_records
    procedure :: scene_duration => sim_scene_duration
    procedure :: scene_package_interval => sim_scene_package_interval
    procedure :: scene_profile_spacing => sim_scene_profile_spacing
    procedure :: surface_profile => sim_surface_profile
    procedure, private :: sim_assign
    generic :: assignment(=) => sim_assign
    final :: sim_finalize
  end type

  !> Message of the module procedures' own checks (see sedem_error_message).
  character(len=:), allocatable :: module_message

contains

  ! ---- strings ---------------------------------------------------------------------------------

  !> A NUL-terminated C string as a Fortran string ('' for NULL).
  function f_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: n, i
    if (.not. c_associated(p)) then
      s = ''
      return
    end if
    n = c_strlen(p)
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function

  !> A Fortran string as a NUL-terminated C string (trailing blanks trimmed).
  pure function c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=:), allocatable :: c
    c = trim(s) // c_null_char
  end function

  !> Library version "MAJOR.MINOR.PATCH".
  function sedem_version() result(s)
    character(len=:), allocatable :: s
    s = f_string(sedem_version_string())
  end function

  !> Name of a status code, e.g. "SEDEM_ERR_UNKNOWN_ID".
  function sedem_status_string(status) result(s)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: s
    s = f_string(sedem_status_name(status))
  end function

  !> Message of the last failed call on a run file (sedem_run_file_last_error).
  function sedem_run_file_last_error(file) result(s)
    type(c_ptr), intent(in) :: file
    character(len=:), allocatable :: s
    s = f_string(sedem_run_file_last_error_c(file))
  end function

  !> Message of the last failed call without a handle (creation, the analysis procedures).
  function sedem_error_message() result(s)
    character(len=:), allocatable :: s
    if (allocated(module_message)) then
      if (len(module_message) > 0) then
        s = module_message
        return
      end if
    end if
    s = f_string(sedem_last_error(c_null_ptr))
  end function

  function module_fail(message) result(status)
    character(len=*), intent(in) :: message
    integer(c_int) :: status
    module_message = message
    status = SEDEM_ERR_INVALID_ARGUMENT
  end function

  ! ---- option structs with the C defaults ------------------------------------------------------
  function sedem_default_options() result(o)
    type(sedem_options) :: o
    call sedem_options_init(o)
  end function
  function sedem_default_material() result(m)
    type(sedem_material) :: m
    call sedem_material_init(m)
  end function
  function sedem_default_package() result(p)
    type(sedem_package) :: p
    call sedem_package_init(p)
  end function
  function sedem_default_strain_options() result(o)
    type(sedem_strain_options) :: o
    call sedem_strain_options_init(o)
  end function
  function sedem_default_grid() result(g)
    type(sedem_grid) :: g
    call sedem_grid_init(g)
  end function
  function sedem_default_front_options() result(o)
    type(sedem_front_options) :: o
    call sedem_front_options_init(o)
  end function
  function sedem_default_failure_options() result(o)
    type(sedem_failure_options) :: o
    call sedem_failure_options_init(o)
  end function

  ! ---- sedem_simulation: lifetime ----------------------------------------------------------------
  subroutine sim_reset(this)
    class(sedem_simulation), intent(inout) :: this
    this%message = ''
  end subroutine

  function sim_fail(this, status, message) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: message
    integer(c_int) :: st
    this%message = message
    st = status
  end function

  function sim_refuse_second(this, what) result(st)
    class(sedem_simulation), intent(inout) :: this
    character(len=*), intent(in) :: what
    integer(c_int) :: st
    st = sim_fail(this, SEDEM_ERR_WRONG_ORDER, what // ': this sedem_simulation already holds a simulator; destroy it first')
  end function

  !> Create a simulator with options (default: sedem_default_options()).
  function sim_create(this, options) result(st)
    class(sedem_simulation), intent(inout) :: this
    type(sedem_options), intent(in), optional :: options
    integer(c_int) :: st
    type(sedem_options) :: o
    call sim_reset(this)
    if (c_associated(this%handle)) then
      st = sim_refuse_second(this, 'create')
      return
    end if
    if (present(options)) then
      o = options
    else
      call sedem_options_init(o)
    end if
    st = sedem_create(o, this%handle)
  end function

  !> Create a scene simulator from a YAML scene file.
  function sim_from_scene_file(this, path) result(st)
    class(sedem_simulation), intent(inout) :: this
    character(len=*), intent(in) :: path
    integer(c_int) :: st
    call sim_reset(this)
    if (c_associated(this%handle)) then
      st = sim_refuse_second(this, 'from_scene_file')
      return
    end if
    st = sedem_create_from_scene_file(c_string(path), this%handle)
  end function

  !> Load a simulator (or a scene simulator) from a checkpoint written by save (sedem_load).
  function sim_load(this, path) result(st)
    class(sedem_simulation), intent(inout) :: this
    character(len=*), intent(in) :: path
    integer(c_int) :: st
    call sim_reset(this)
    if (c_associated(this%handle)) then
      st = sim_refuse_second(this, 'load')
      return
    end if
    st = sedem_load(c_string(path), this%handle)
  end function

  !> Write the whole state to an HDF5 checkpoint (sedem_save); load continues it bitwise.
  function sim_save(this, path) result(st)
    class(sedem_simulation), intent(inout) :: this
    character(len=*), intent(in) :: path
    integer(c_int) :: st
    st = sedem_save(this%handle, c_string(path))
  end function

  !> Create a scene simulator from scene text; name (default "<text>") stands for the file in
  !> error messages. Lines are separated by new_line('a').
  function sim_from_scene_text(this, yaml, name) result(st)
    class(sedem_simulation), intent(inout) :: this
    character(len=*), intent(in) :: yaml
    character(len=*), intent(in), optional :: name
    integer(c_int) :: st
    call sim_reset(this)
    if (c_associated(this%handle)) then
      st = sim_refuse_second(this, 'from_scene_text')
      return
    end if
    if (present(name)) then
      st = sedem_create_from_scene_text(c_string(yaml), c_string(name), this%handle)
    else
      st = sedem_create_from_scene_text(c_string(yaml), c_string('<text>'), this%handle)
    end if
  end function

  !> Destroy the simulator (does nothing if there is none).
  subroutine sim_destroy(this)
    class(sedem_simulation), intent(inout) :: this
    if (c_associated(this%handle)) call sedem_destroy(this%handle)
    this%handle = c_null_ptr
  end subroutine

  subroutine sim_finalize(this)
    type(sedem_simulation), intent(inout) :: this
    call sim_destroy(this)
  end subroutine

  subroutine sim_assign(lhs, rhs)
    class(sedem_simulation), intent(inout) :: lhs
    class(sedem_simulation), intent(in) :: rhs
    if (c_associated(lhs%handle) .or. c_associated(rhs%handle)) &
      error stop 'sedem_simulation: copying would share the simulator handle; pass it by reference'
  end subroutine

  !> True once create / from_scene_* succeeded (and until destroy).
  logical function sim_is_created(this)
    class(sedem_simulation), intent(in) :: this
    sim_is_created = c_associated(this%handle)
  end function

  !> Message of the last failed call on this object ('' if none).
  function sim_last_error(this) result(s)
    class(sedem_simulation), intent(in) :: this
    character(len=:), allocatable :: s
    if (allocated(this%message)) then
      if (len(this%message) > 0) then
        s = this%message
        return
      end if
    end if
    s = f_string(sedem_last_error(this%handle))
  end function

  ! ---- effects, materials, bodies -----------------------------------------------------------------
  function sim_effects(this, effects) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(out) :: effects
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_effects(this%handle, effects)
  end function

  !> Add a material (default: sedem_default_material()); id 0, 1, ... in order of addition.
  function sim_add_material(this, id, material) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(out) :: id
    type(sedem_material), intent(in), optional :: material
    integer(c_int) :: st
    type(sedem_material) :: m
    call sim_reset(this)
    if (present(material)) then
      m = material
    else
      call sedem_material_init(m)
    end if
    st = sedem_add_material(this%handle, m, id)
  end function

  function sim_material_count(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(out) :: n
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_material_count(this%handle, n)
  end function

  !> Add a rigid body with its friction coefficient (>= 0).
  function sim_add_body(this, friction, id) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: friction
    integer(c_int32_t), intent(out) :: id
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_add_body(this%handle, friction, id)
  end function

  !> Rolling friction (>= 0) of a body against discs, for SEDEM_EFFECT_ROLLING_RESISTANCE.
  function sim_set_body_rolling_friction(this, id, rolling_friction) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(in) :: id
    real(c_double), intent(in) :: rolling_friction
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_set_body_rolling_friction(this%handle, id, rolling_friction)
  end function

  !> Add a polyline of vertices xy(1:2, n) (m) to a body; closed (default .false.) joins the last
  !> vertex to the first. first_segment: index of its first segment.
  function sim_add_polyline(this, body, xy, first_segment, closed) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(in) :: body
    real(c_double), intent(in) :: xy(:, :)
    integer(c_int32_t), intent(out), optional :: first_segment
    logical, intent(in), optional :: closed
    integer(c_int) :: st, c
    integer(c_int32_t) :: first
    call sim_reset(this)
    if (size(xy, 1) /= 2) then
      st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'add_polyline: xy must have shape (2, n)')
      return
    end if
    c = 0
    if (present(closed)) then
      if (closed) c = 1
    end if
    st = sedem_add_polyline(this%handle, body, xy, int(size(xy, 2), c_size_t), c, first)
    if (present(first_segment)) first_segment = first
  end function

  !> Fixed elements on a body: discs centred at xy(1:2, n) (m, the body's current position) of
  !> radii(n) (m, > 0) that move only with the body. first_segment (optional): the first's index.
  function sim_add_elements(this, body, xy, radii, first_segment) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(in) :: body
    real(c_double), intent(in) :: xy(:, :), radii(:)
    integer(c_int32_t), intent(out), optional :: first_segment
    integer(c_int) :: st
    integer(c_int32_t) :: first
    call sim_reset(this)
    if (size(xy, 1) /= 2 .or. size(radii) /= size(xy, 2)) then
      st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'add_elements: xy must have shape (2, n) and radii n values')
      return
    end if
    st = sedem_add_elements(this%handle, body, xy, radii, int(size(radii), c_size_t), first)
    if (present(first_segment)) first_segment = first
  end function

  !> Every segment's capsule radius (m): 0 for polyline segments, the radius of a fixed element.
  function sim_get_segment_radii(this, radii) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: radii(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_segment_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(radii(n))
    st = sedem_get_segment_radii(this%handle, radii, n, needed)
  end function

  !> Prescribed motion of a body: velocity (m/s), rotation rate omega (rad/s, counter-clockwise)
  !> about pivot (m). Needs SEDEM_EFFECT_BODY_MOTION.
  function sim_set_body_motion(this, body, velocity, omega, pivot) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(in) :: body
    real(c_double), intent(in) :: velocity(2), omega, pivot(2)
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_set_body_motion(this%handle, body, velocity, omega, pivot)
  end function

  function sim_body_count(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(out) :: n
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_body_count(this%handle, n)
  end function

  !> Pose of a body relative to when it was added: angle (rad) and offset (m).
  function sim_body_pose(this, body, angle, offset) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(in) :: body
    real(c_double), intent(out) :: angle, offset(2)
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_body_pose(this%handle, body, angle, offset)
  end function

  function sim_segment_count(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_size_t), intent(out) :: n
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_segment_count(this%handle, n)
  end function

  !> Every segment's current endpoints, xyxy(1:4, k) = x0 y0 x1 y1 (m).
  function sim_get_segments(this, xyxy) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: xyxy(:, :)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_segment_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(xyxy(4, n))
    st = sedem_get_segments(this%handle, xyxy, 4 * n, needed)
  end function

  ! ---- discs ---------------------------------------------------------------------------------------

  !> Add n discs: centres xy(1:2, n) (m), radii(n) (m), material ids materials(n); optional
  !> initial velocities(1:2, n) (m/s, default rest). ids (optional) receives their ids.
  function sim_add_discs(this, xy, radii, materials, ids, velocities) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: xy(:, :), radii(:)
    integer(c_int32_t), intent(in) :: materials(:)
    integer(c_int64_t), allocatable, intent(out), optional :: ids(:)
    real(c_double), intent(in), optional :: velocities(:, :)
    integer(c_int) :: st
    integer(c_int64_t), allocatable :: new_ids(:)
    real(c_double), allocatable :: v(:, :)
    integer :: n
    call sim_reset(this)
    n = size(radii)
    if (size(xy, 1) /= 2 .or. size(xy, 2) /= n) then
      st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'add_discs: xy must have shape (2, size(radii))')
      return
    end if
    if (size(materials) /= n) then
      st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'add_discs: materials must have size(radii) values')
      return
    end if
    if (present(velocities)) then
      if (size(velocities, 1) /= 2 .or. size(velocities, 2) /= n) then
        st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'add_discs: velocities must have shape (2, size(radii))')
        return
      end if
      v = velocities
    else
      allocate(v(2, n), source=0.0_c_double)
    end if
    allocate(new_ids(max(n, 1)))
    st = sedem_add_discs(this%handle, int(n, c_size_t), xy, radii, materials, v, new_ids)
    if (present(ids) .and. st == SEDEM_OK) ids = new_ids(1:n)
  end function

  !> Remove discs by id (all or none).
  function sim_remove_discs(this, ids) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(in) :: ids(:)
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_remove_discs(this%handle, int(size(ids), c_size_t), ids)
  end function

  function sim_disc_count(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_size_t), intent(out) :: n
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
  end function

  !> Bond the pairs (ids_a(k), ids_b(k)) with tensile and shear strength (N per m); stiffnesses
  !> (N/m per m) default to the pair's contact stiffnesses.
  function sim_add_bonds(this, ids_a, ids_b, tensile_strength, shear_strength, normal_stiffness, shear_stiffness) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(in) :: ids_a(:), ids_b(:)
    real(c_double), intent(in) :: tensile_strength, shear_strength
    real(c_double), intent(in), optional :: normal_stiffness, shear_stiffness
    integer(c_int) :: st
    type(sedem_bond_params) :: p
    call sim_reset(this)
    if (size(ids_a) /= size(ids_b)) then
      st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'add_bonds: ids_a and ids_b differ in length')
      return
    end if
    call sedem_bond_params_init(p)
    p%tensile_strength = tensile_strength
    p%shear_strength = shear_strength
    if (present(normal_stiffness)) p%normal_stiffness = normal_stiffness
    if (present(shear_stiffness)) p%shear_stiffness = shear_stiffness
    st = sedem_add_bonds(this%handle, int(size(ids_a), c_size_t), ids_a, ids_b, p)
  end function

  !> Bond every pair within max_gap_m (m) of touching with a disc among ids (partner_material: -1
  !> any), stress-free; made: bonds made.
  function sim_bond_touching(this, ids, partner_material, max_gap_m, params, made) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(in) :: ids(:)
    integer(c_int32_t), intent(in) :: partner_material
    real(c_double), intent(in) :: max_gap_m
    type(sedem_bond_params), intent(in) :: params
    integer(c_int64_t), intent(out) :: made
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_bond_touching(this%handle, int(size(ids), c_size_t), ids, partner_material, max_gap_m, params, made)
  end function

  function sim_bond_counts(this, intact, broken, dropped) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(out) :: intact, broken, dropped
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_bond_counts(this%handle, intact, broken, dropped)
  end function

  !> Intact bonds: ids(2, n) (id_a < id_b), tension and shear force (N per m), creation time (s).
  function sim_get_bonds(this, ids, tension, shear_force, created) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), allocatable, intent(out) :: ids(:, :)
    real(c_double), allocatable, intent(out) :: tension(:), shear_force(:), created(:)
    integer(c_int) :: st
    integer(c_int64_t) :: intact, broken, dropped
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_bond_counts(this%handle, intact, broken, dropped)
    if (st /= SEDEM_OK) return
    n = int(intact, c_size_t)
    allocate(ids(2, n), tension(n), shear_force(n), created(n))
    if (n == 0) return
    st = sedem_get_bonds(this%handle, ids, tension, shear_force, created, n, needed)
  end function

  !> Breaks from the first-th (0-based) on: ids(2, n), time (s), xy(2, n) (m), force (N per m), mode.
  function sim_get_bond_breaks(this, first, ids, time, xy, force, mode) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_size_t), intent(in) :: first
    integer(c_int64_t), allocatable, intent(out) :: ids(:, :)
    real(c_double), allocatable, intent(out) :: time(:), xy(:, :), force(:)
    integer(c_int32_t), allocatable, intent(out) :: mode(:)
    integer(c_int) :: st
    integer(c_int64_t) :: intact, broken, dropped
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_bond_counts(this%handle, intact, broken, dropped)
    if (st /= SEDEM_OK) return
    n = 0
    if (int(broken, c_size_t) > first) n = int(broken, c_size_t) - first
    allocate(ids(2, n), time(n), xy(2, n), force(n), mode(n))
    if (n == 0) return
    st = sedem_get_bond_breaks(this%handle, first, ids, time, xy, force, mode, n, needed)
  end function

  function sim_lost_count(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(out) :: n
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_lost_count(this%handle, n)
  end function

  !> A field (SEDEM_FIELD_*) of every disc, flat: components x count values, ascending ids.
  function sim_get_field(this, field, values) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int), intent(in) :: field
    real(c_double), allocatable, intent(out) :: values(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(values(n * max(sedem_field_components(field), 1)))
    st = sedem_get_field(this%handle, field, values, int(size(values), c_size_t), needed)
  end function

  function get_vector_field(this, field, xy) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int), intent(in) :: field
    real(c_double), allocatable, intent(out) :: xy(:, :)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(xy(2, n))
    st = sedem_get_field(this%handle, field, xy, 2 * n, needed)
  end function

  function get_scalar_field(this, field, values) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int), intent(in) :: field
    real(c_double), allocatable, intent(out) :: values(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(values(n))
    st = sedem_get_field(this%handle, field, values, n, needed)
  end function

  !> Disc centres xy(1:2, n) (m).
  function sim_get_positions(this, xy) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: xy(:, :)
    integer(c_int) :: st
    st = get_vector_field(this, SEDEM_FIELD_POSITION, xy)
  end function
  !> Disc velocities v(1:2, n) (m/s).
  function sim_get_velocities(this, v) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: v(:, :)
    integer(c_int) :: st
    st = get_vector_field(this, SEDEM_FIELD_VELOCITY, v)
  end function
  !> Total force of the last step on each disc f(1:2, n) (N per m).
  function sim_get_forces(this, f) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: f(:, :)
    integer(c_int) :: st
    st = get_vector_field(this, SEDEM_FIELD_FORCE, f)
  end function
  !> Disc radii (m).
  function sim_get_radii(this, r) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: r(:)
    integer(c_int) :: st
    st = get_scalar_field(this, SEDEM_FIELD_RADIUS, r)
  end function
  !> Disc masses (kg per m).
  function sim_get_masses(this, m) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: m(:)
    integer(c_int) :: st
    st = get_scalar_field(this, SEDEM_FIELD_MASS, m)
  end function
  !> Model time each disc was added (s).
  function sim_get_creation_times(this, t) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: t(:)
    integer(c_int) :: st
    st = get_scalar_field(this, SEDEM_FIELD_CREATION_TIME, t)
  end function

  !> Disc ids, ascending (uint64 stored in integer(c_int64_t)).
  function sim_get_ids(this, ids) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), allocatable, intent(out) :: ids(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(ids(n))
    st = sedem_get_ids(this%handle, ids, n, needed)
  end function

  !> Material id of every disc, ascending disc ids.
  function sim_get_materials(this, materials) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), allocatable, intent(out) :: materials(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(materials(n))
    st = sedem_get_materials(this%handle, materials, n, needed)
  end function

  ! ---- time ------------------------------------------------------------------------------------------

  !> Explicit time step dt (s); 0 returns to the automatic one.
  function sim_set_time_step(this, dt) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: dt
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_set_time_step(this%handle, dt)
  end function

  function sim_time_step(this, dt) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: dt
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_time_step(this%handle, dt)
  end function

  function sim_time_step_limit(this, dt_limit) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: dt_limit
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_time_step_limit(this%handle, dt_limit)
  end function

  !> Advance n >= 0 steps (n = 0 evaluates the forces of the current state).
  function sim_step_i8(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(in) :: n
    integer(c_int) :: st
    call sim_reset(this)
    if (n < 0) then
      st = sim_fail(this, SEDEM_ERR_INVALID_ARGUMENT, 'step: n must be >= 0')
      return
    end if
    st = sedem_step(this%handle, n)
  end function

  function sim_step_i4(this, n) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int32_t), intent(in) :: n
    integer(c_int) :: st
    st = sim_step_i8(this, int(n, c_int64_t))
  end function

  !> Advance by a model time duration (s, > 0), landing exactly on now + duration.
  function sim_advance(this, duration) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: duration
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_advance(this%handle, duration)
  end function

  !> Model time (s).
  function sim_time(this, t) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: t
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_time(this%handle, t)
  end function

  function sim_step_count(this, steps) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int64_t), intent(out) :: steps
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_get_step_count(this%handle, steps)
  end function

  ! ---- diagnostics, packages -----------------------------------------------------------------------
  function sim_diagnostics(this, d) result(st)
    class(sedem_simulation), intent(inout) :: this
    type(sedem_diagnostics), intent(out) :: d
    integer(c_int) :: st
    call sim_reset(this)
    call sedem_diagnostics_init(d)
    st = sedem_get_diagnostics(this%handle, d)
  end function

  function sim_instability(this, i) result(st)
    class(sedem_simulation), intent(inout) :: this
    type(sedem_instability), intent(out) :: i
    integer(c_int) :: st
    call sim_reset(this)
    call sedem_instability_init(i)
    st = sedem_get_instability(this%handle, i)
  end function

  !> Place a package (start from sedem_default_package() and set area). placed: discs added;
  !> area_placed (m^2); complete = .false. when no accommodation was left.
  function sim_add_package(this, package, placed, area_placed, complete) result(st)
    class(sedem_simulation), intent(inout) :: this
    type(sedem_package), intent(in) :: package
    integer, intent(out), optional :: placed
    real(c_double), intent(out), optional :: area_placed
    logical, intent(out), optional :: complete
    integer(c_int) :: st, c
    integer(c_size_t) :: n
    real(c_double) :: a
    call sim_reset(this)
    st = sedem_add_package(this%handle, package, n, a, c)
    if (present(placed)) placed = int(n)
    if (present(area_placed)) area_placed = a
    if (present(complete)) complete = c /= 0
  end function

  ! ---- scenes --------------------------------------------------------------------------------------

  !> Run the scene's schedule up to geological time t_ka (ka).
  function sim_scene_run_until(this, t_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: t_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_run_until(this%handle, t_ka)
  end function

  !> Geological time now (ka).
  function sim_scene_time(this, t_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: t_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_time(this%handle, t_ka)
  end function

  !> Sea level now (m).
  function sim_scene_sea_level(this, sea_level_m) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: sea_level_m
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_sea_level(this%handle, sea_level_m)
  end function

  !> Hold sea level at sea_level_m (m) from now on (a host model driving the run).
  function sim_scene_set_sea_level(this, sea_level_m) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: sea_level_m
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_set_sea_level(this%handle, sea_level_m)
  end function

  !> Supply rate of every later package (m^2 of disc area per ka, >= 0; 0: no packages).
  function sim_scene_set_supply_rate(this, area_m2_per_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: area_m2_per_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_set_supply_rate(this%handle, area_m2_per_ka)
  end function

  !> Supply rate now (m^2 of disc area per ka).
  !> Where the supplied sediment went (m^2): supplied = placed + unplaced + carried.
  function sim_scene_area_balance(this, balance) result(st)
    class(sedem_simulation), intent(inout) :: this
    type(sedem_area_balance), intent(out) :: balance
    integer(c_int) :: st
    call sim_reset(this)
    call sedem_area_balance_init(balance)
    st = sedem_scene_get_area_balance(this%handle, balance)
  end function

  function sim_scene_supply_rate(this, area_m2_per_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: area_m2_per_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_supply_rate(this%handle, area_m2_per_ka)
  end function

  !> Host basement motion: the fault slip rate (m/ka along dip, >= 0) from now on.
  function sim_scene_set_slip_rate(this, rate_m_per_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: rate_m_per_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_set_slip_rate(this%handle, rate_m_per_ka)
  end function

  !> The fault slip rate (m/ka along dip, >= 0) now.
  function sim_scene_slip_rate(this, rate_m_per_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: rate_m_per_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_slip_rate(this%handle, rate_m_per_ka)
  end function

  !> Host basement motion: the tilt rate (degrees/ka) from now on.
  function sim_scene_set_tilt_rate(this, rate_deg_per_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: rate_deg_per_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_set_tilt_rate(this%handle, rate_deg_per_ka)
  end function

  !> The tilt rate (degrees/ka) now.
  function sim_scene_tilt_rate(this, rate_deg_per_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: rate_deg_per_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_tilt_rate(this%handle, rate_deg_per_ka)
  end function

  !> Deposition time (ka) of every disc, ascending ids (NaN for discs the host added).
  function sim_scene_deposition_times(this, t_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), allocatable, intent(out) :: t_ka(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(t_ka(n))
    st = sedem_scene_get_deposition_times(this%handle, t_ka, n, needed)
  end function

  !> The scene's duration (ka).
  function sim_scene_duration(this, duration_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: duration_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_duration(this%handle, duration_ka)
  end function

  !> The interval between packages (ka).
  function sim_scene_package_interval(this, interval_ka) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: interval_ka
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_package_interval(this%handle, interval_ka)
  end function

  !> The spacing (m) of the surface profile the run's snapshots carry.
  function sim_scene_profile_spacing(this, spacing_m) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(out) :: spacing_m
    integer(c_int) :: st
    call sim_reset(this)
    st = sedem_scene_get_profile_spacing(this%handle, spacing_m)
  end function

  !> One record (SEDEM_RECORD_*) of every disc, ascending ids: deposition time (ka), package and
  !> packet (-1 for host discs), deposition depth and shoreline distance (m), and with the scene's
  !> cumulative_strain effect the cumulative max shear, dilation and rotation (rad).
  function sim_scene_disc_records(this, record, values) result(st)
    class(sedem_simulation), intent(inout) :: this
    integer(c_int), intent(in) :: record
    real(c_double), allocatable, intent(out) :: values(:)
    integer(c_int) :: st
    integer(c_size_t) :: n, needed
    call sim_reset(this)
    st = sedem_get_disc_count(this%handle, n)
    if (st /= SEDEM_OK) return
    allocate(values(n))
    st = sedem_scene_get_disc_records(this%handle, record, values, n, needed)
  end function

  !> Surface height z(k) (m) of the discs and all segments at x(k) (m); NaN where nothing is below.
  function sim_surface_profile(this, x, z) result(st)
    class(sedem_simulation), intent(inout) :: this
    real(c_double), intent(in) :: x(:)
    real(c_double), allocatable, intent(out) :: z(:)
    integer(c_int) :: st
    call sim_reset(this)
    allocate(z(size(x)))
    st = sedem_surface_profile(this%handle, int(size(x), c_size_t), x, z)
  end function

  ! ---- analysis on arrays (module procedures) ----------------------------------------------------

  !> Surface profile z(k) (m) at x(k) (m) of discs disc_xz(1:2, n) with radii(n) and segments
  !> segments(1:4, m) (x0 z0 x1 z1); each set optional.
  function surface_profile_of(x, z, disc_xz, radii, segments) result(st)
    real(c_double), intent(in) :: x(:)
    real(c_double), allocatable, intent(out) :: z(:)
    real(c_double), intent(in), optional :: disc_xz(:, :), radii(:), segments(:, :)
    integer(c_int) :: st
    real(c_double), allocatable :: d(:, :), r(:), s(:, :)
    module_message = ''
    if (present(disc_xz) .neqv. present(radii)) then
      st = module_fail('surface_profile_of: give disc_xz and radii together')
      return
    end if
    if (present(disc_xz)) then
      if (size(disc_xz, 1) /= 2 .or. size(disc_xz, 2) /= size(radii)) then
        st = module_fail('surface_profile_of: disc_xz must have shape (2, size(radii))')
        return
      end if
      d = disc_xz
      r = radii
    else
      allocate(d(2, 1), r(1))
      d = 0
      r = 1
    end if
    if (present(segments)) then
      if (size(segments, 1) /= 4) then
        st = module_fail('surface_profile_of: segments must have shape (4, m)')
        return
      end if
      s = segments
    else
      allocate(s(4, 1))
      s = 0
    end if
    allocate(z(size(x)))
    st = sedem_surface_profile_of(merge(int(size(d, 2), c_size_t), 0_c_size_t, present(disc_xz)), d, r, &
                                  merge(int(size(s, 2), c_size_t), 0_c_size_t, present(segments)), s, &
                                  int(size(x), c_size_t), x, z)
  end function

  !> Front metrics of a profile x(n) (m, strictly ascending), z(n) (m); options default to
  !> sedem_default_front_options().
  function measure_front(x, z, front, options) result(st)
    real(c_double), intent(in) :: x(:), z(:)
    type(sedem_front), intent(out) :: front
    type(sedem_front_options), intent(in), optional :: options
    integer(c_int) :: st
    type(sedem_front_options) :: o
    module_message = ''
    call sedem_front_init(front)
    if (size(z) /= size(x)) then
      st = module_fail('measure_front: x and z must have the same size')
      return
    end if
    if (present(options)) then
      o = options
    else
      call sedem_front_options_init(o)
    end if
    st = sedem_measure_front(int(size(x), c_size_t), x, z, o, front)
  end function

  !> Failure depth of discs disc_xz(2, n) (m), radii(n) (m), shear_strain(n) on the profile
  !> profile_x(k), profile_z(k) (m) whose front is front (from measure_front); options default to
  !> sedem_default_failure_options().
  function measure_failure_depth(disc_xz, radii, shear_strain, profile_x, profile_z, front, failure, options) &
      result(st)
    real(c_double), intent(in) :: disc_xz(:, :), radii(:), shear_strain(:), profile_x(:), profile_z(:)
    type(sedem_front), intent(in) :: front
    type(sedem_failure), intent(out) :: failure
    type(sedem_failure_options), intent(in), optional :: options
    integer(c_int) :: st
    type(sedem_failure_options) :: o
    module_message = ''
    call sedem_failure_init(failure)
    if (size(disc_xz, 1) /= 2 .or. size(disc_xz, 2) /= size(radii) .or. size(shear_strain) /= size(radii)) then
      st = module_fail('measure_failure_depth: disc_xz must have shape (2, n) with n = size(radii) = size(shear_strain)')
      return
    end if
    if (size(profile_z) /= size(profile_x)) then
      st = module_fail('measure_failure_depth: profile_x and profile_z must have the same size')
      return
    end if
    if (present(options)) then
      o = options
    else
      call sedem_failure_options_init(o)
    end if
    st = sedem_measure_failure_depth(int(size(radii), c_size_t), disc_xz, radii, shear_strain, &
                                     int(size(profile_x), c_size_t), profile_x, profile_z, front, o, failure)
  end function

  subroutine check_states(fn, ref_ids, ref_xy, cur_ids, cur_xy, st)
    character(len=*), intent(in) :: fn
    integer(c_int64_t), intent(in) :: ref_ids(:), cur_ids(:)
    real(c_double), intent(in) :: ref_xy(:, :), cur_xy(:, :)
    integer(c_int), intent(out) :: st
    st = SEDEM_OK
    if (size(ref_xy, 1) /= 2 .or. size(ref_xy, 2) /= size(ref_ids)) &
      st = module_fail(fn // ': ref_xy must have shape (2, size(ref_ids))')
    if (size(cur_xy, 1) /= 2 .or. size(cur_xy, 2) /= size(cur_ids)) &
      st = module_fail(fn // ': cur_xy must have shape (2, size(cur_ids))')
  end subroutine

  !> Incremental strain between a reference state (ref_ids, ref_xy(1:2, n)) and a current state
  !> (cur_ids, cur_xy(1:2, m)): strain(1 + SEDEM_STRAIN_*, k) for disc k of the current state.
  function strain_between(ref_ids, ref_xy, cur_ids, cur_xy, options, strain) result(st)
    integer(c_int64_t), intent(in) :: ref_ids(:), cur_ids(:)
    real(c_double), intent(in) :: ref_xy(:, :), cur_xy(:, :)
    type(sedem_strain_options), intent(in) :: options
    real(c_double), allocatable, intent(out) :: strain(:, :)
    integer(c_int) :: st
    integer(c_size_t) :: needed
    module_message = ''
    call check_states('strain_between', ref_ids, ref_xy, cur_ids, cur_xy, st)
    if (st /= SEDEM_OK) return
    allocate(strain(SEDEM_STRAIN_COMPONENT_COUNT, size(cur_ids)))
    st = sedem_strain_between(int(size(ref_ids), c_size_t), ref_ids, ref_xy, int(size(cur_ids), c_size_t), &
                              cur_ids, cur_xy, options, strain, int(size(strain), c_size_t), needed)
  end function

  !> Rasterised strain component (SEDEM_STRAIN_*) on grid: values(i, k) for cell (i-1, k-1),
  !> shape (nx, nz).
  function strain_grid(ref_ids, ref_xy, cur_ids, cur_xy, options, component, grid, values) result(st)
    integer(c_int64_t), intent(in) :: ref_ids(:), cur_ids(:)
    real(c_double), intent(in) :: ref_xy(:, :), cur_xy(:, :)
    type(sedem_strain_options), intent(in) :: options
    integer(c_int), intent(in) :: component
    type(sedem_grid), intent(in) :: grid
    real(c_double), allocatable, intent(out) :: values(:, :)
    integer(c_int) :: st
    integer(c_size_t) :: needed
    real(c_double) :: none(1)
    module_message = ''
    call check_states('strain_grid', ref_ids, ref_xy, cur_ids, cur_xy, st)
    if (st /= SEDEM_OK) return
    if (grid%nx < 1 .or. grid%nz < 1) then
      ! Let the C call describe the bad grid.
      st = sedem_strain_grid(int(size(ref_ids), c_size_t), ref_ids, ref_xy, int(size(cur_ids), c_size_t), &
                             cur_ids, cur_xy, options, component, grid, none, 0_c_size_t, needed)
      return
    end if
    allocate(values(grid%nx, grid%nz))
    st = sedem_strain_grid(int(size(ref_ids), c_size_t), ref_ids, ref_xy, int(size(cur_ids), c_size_t), &
                           cur_ids, cur_xy, options, component, grid, values, int(size(values), c_size_t), needed)
  end function

  !> Classes (SEDEM_TRAJECTORY_*) of the n-1 intervals between brink positions brink_xz(1:2, n).
  function classify_trajectory(brink_xz, direction, tol_m, classes) result(st)
    real(c_double), intent(in) :: brink_xz(:, :)
    integer(c_int32_t), intent(in) :: direction
    real(c_double), intent(in) :: tol_m
    integer(c_int32_t), allocatable, intent(out) :: classes(:)
    integer(c_int) :: st
    integer(c_size_t) :: needed
    integer :: n
    module_message = ''
    if (size(brink_xz, 1) /= 2) then
      st = module_fail('classify_trajectory: brink_xz must have shape (2, n)')
      return
    end if
    n = size(brink_xz, 2)
    allocate(classes(max(n - 1, 0)))
    st = sedem_classify_trajectory(int(n, c_size_t), brink_xz, direction, tol_m, classes, &
                                   int(size(classes), c_size_t), needed)
  end function

end module sedem
