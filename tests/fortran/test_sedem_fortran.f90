! Tests of the Fortran bindings through type(sedem_simulation) and the module procedures: struct
! layouts, free fall against the exact solution, ids, a small scene run to a time with its surface
! profile and front, the analysis procedures, and error paths (status and last_error).
program test_sedem_fortran
  use, intrinsic :: iso_c_binding
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan, ieee_value, ieee_quiet_nan
  use sedem
  implicit none

  integer :: failures = 0
  real(c_double), parameter :: g = 9.81_c_double

  call test_versions_and_layouts()
  call test_free_fall()
  call test_bonds()
  call test_ids_and_errors()
  call test_scene()
  call test_analysis()

  if (failures > 0) then
    print '(a, i0, a)', 'FORTRAN TESTS FAILED: ', failures, ' check(s)'
    error stop 1
  end if
  print '(a)', 'FORTRAN TESTS PASSED'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      print '(2a)', 'FAILED: ', what
    end if
  end subroutine

  subroutine check_status(st, want, what)
    integer(c_int), intent(in) :: st, want
    character(len=*), intent(in) :: what
    if (st /= want) then
      failures = failures + 1
      print '(5a)', 'FAILED: ', what, ': got ', sedem_status_string(st), ' want ' // sedem_status_string(want)
    end if
  end subroutine

  logical function near(a, b, rel)
    real(c_double), intent(in) :: a, b, rel
    near = abs(a - b) <= rel * max(abs(a), abs(b), 1.0_c_double)
  end function

  ! The Fortran types have exactly the size of the C structs (which *_init writes into struct_size).
  subroutine test_versions_and_layouts()
    type(sedem_options) :: o
    type(sedem_material) :: m
    type(sedem_diagnostics) :: d
    type(sedem_instability) :: ins
    type(sedem_package) :: p
    type(sedem_strain_options) :: so
    type(sedem_grid) :: gr
    type(sedem_front_options) :: fo
    type(sedem_front) :: f
    call check(sedem_version() == '0.1.0', 'version string')
    call check(sedem_abi_version() == 1, 'ABI version')
    call check(sedem_status_string(SEDEM_ERR_UNKNOWN_ID) == 'SEDEM_ERR_UNKNOWN_ID', 'status name')
    o = sedem_default_options()
    call check(o%struct_size == c_sizeof(o), 'sedem_options layout')
    call check(o%effects == SEDEM_EFFECT_VISCOUS_DAMPING .and. o%gravity(2) == -9.81_c_double, 'option defaults')
    call check(sedem_options_set_accuracy(o, SEDEM_ACCURACY_DRAFT) == SEDEM_OK .and. o%time_step_safety == 0.5_c_double, &
               'draft accuracy preset')
    call check(sedem_options_set_accuracy(o, 7_c_int) == SEDEM_ERR_INVALID_ARGUMENT .and. &
               o%time_step_safety == 0.5_c_double, 'unknown preset refused, options unchanged')
    o = sedem_default_options()
    m = sedem_default_material()
    call check(m%struct_size == c_sizeof(m) .and. m%density == 2200.0_c_double, 'sedem_material layout')
    call sedem_diagnostics_init(d)
    call check(d%struct_size == c_sizeof(d), 'sedem_diagnostics layout')
    call sedem_instability_init(ins)
    call check(ins%struct_size == c_sizeof(ins) .and. ins%disc_id == -1_c_int64_t, 'sedem_instability layout')
    p = sedem_default_package()
    call check(p%struct_size == c_sizeof(p) .and. p%radius_max == 15.625_c_double .and. p%seed == 1, &
               'sedem_package layout')
    so = sedem_default_strain_options()
    call check(so%struct_size == c_sizeof(so) .and. so%min_neighbours == 3, 'sedem_strain_options layout')
    gr = sedem_default_grid()
    call check(gr%struct_size == c_sizeof(gr) .and. gr%dz == 1.0_c_double, 'sedem_grid layout')
    fo = sedem_default_front_options()
    call check(fo%struct_size == c_sizeof(fo) .and. fo%foreset_high_fraction == 0.8_c_double, &
               'sedem_front_options layout')
    call sedem_front_init(f)
    call check(f%struct_size == c_sizeof(f) .and. f%flags == 0, 'sedem_front layout')
  end subroutine

  ! Velocity Verlet integrates constant gravity exactly: z = z0 + v0 t - g t^2 / 2.
  subroutine test_free_fall()
    type(sedem_simulation) :: sim
    type(sedem_options) :: o
    integer(c_int32_t) :: mat
    integer(c_int64_t), allocatable :: ids(:)
    real(c_double), allocatable :: xy(:, :), v(:, :), r(:)
    real(c_double) :: t, now
    integer(c_size_t) :: n
    o = sedem_default_options()
    o%effects = 0
    o%domain_min = [-1000.0_c_double, -1000.0_c_double]
    o%domain_max = [1000.0_c_double, 1000.0_c_double]
    call check_status(sim%create(o), SEDEM_OK, 'create')
    call check(sim%is_created(), 'is_created')
    call check_status(sim%add_material(mat), SEDEM_OK, 'add_material')
    call check_status(sim%add_discs(reshape([3.0_c_double, 100.0_c_double], [2, 1]), [1.0_c_double], [mat], ids, &
                      velocities=reshape([2.0_c_double, 5.0_c_double], [2, 1])), SEDEM_OK, 'add_discs')
    call check(size(ids) == 1 .and. ids(1) == 0, 'first id is 0')
    t = 2.5_c_double
    call check_status(sim%advance(t), SEDEM_OK, 'advance')
    call check_status(sim%time(now), SEDEM_OK, 'time')
    call check(abs(now - t) < 1e-12_c_double, 'advance lands on the time')
    call check_status(sim%get_positions(xy), SEDEM_OK, 'get_positions')
    call check_status(sim%get_velocities(v), SEDEM_OK, 'get_velocities')
    call check(all(shape(xy) == [2, 1]), 'positions shape (2, n)')
    call check(near(xy(1, 1), 3.0_c_double + 2.0_c_double * t, 1e-12_c_double), 'free fall x')
    call check(near(xy(2, 1), 100.0_c_double + 5.0_c_double * t - 0.5_c_double * g * t * t, 1e-12_c_double), &
               'free fall z exact')
    call check(near(v(2, 1), 5.0_c_double - g * t, 1e-12_c_double), 'free fall vz exact')
    call check_status(sim%get_radii(r), SEDEM_OK, 'get_radii')
    call check(r(1) == 1.0_c_double, 'radius')
    call check_status(sim%disc_count(n), SEDEM_OK, 'disc_count')
    call check(n == 1, 'one disc')
    call sim%destroy()
    call check(.not. sim%is_created(), 'destroyed')
    call sim%destroy()   ! harmless
  end subroutine

  !> Two discs flying apart break their bond in tension (peak tension sqrt(K m_red) v above the
  !> strength); the counts, the bond list and the break record say so.
  subroutine test_bonds()
    type(sedem_simulation) :: sim
    type(sedem_options) :: o
    type(sedem_bond_params) :: p
    integer(c_int32_t) :: mat
    integer(c_int64_t), allocatable :: ids(:), bids(:, :)
    real(c_double), allocatable :: tension(:), shear(:), created(:), time(:), xy(:, :), force(:)
    integer(c_int32_t), allocatable :: mode(:)
    integer(c_int64_t) :: intact, broken, dropped, made
    real(c_double) :: kn, m_red, peak, dt
    o = sedem_default_options()
    o%effects = SEDEM_EFFECT_BONDS
    o%gravity = [0.0_c_double, 0.0_c_double]
    call check_status(sim%create(o), SEDEM_OK, 'create with bonds')
    call check_status(sim%add_material(mat), SEDEM_OK, 'add_material')
    call check_status(sim%add_discs(reshape([-1.0_c_double, 0.0_c_double, 1.0_c_double, 0.0_c_double], [2, 2]), &
                      [1.0_c_double, 1.0_c_double], [mat, mat], ids, &
                      velocities=reshape([-0.1_c_double, 0.0_c_double, 0.1_c_double, 0.0_c_double], [2, 2])), &
                      SEDEM_OK, 'add 2 discs')
    call check_status(sim%add_bonds(ids(1:1), ids(1:1), 1.0_c_double, 1.0_c_double), SEDEM_ERR_INVALID_ARGUMENT, &
                      'bond to itself')
    kn = 1e10_c_double
    m_red = 0.5_c_double * 2200.0_c_double * acos(-1.0_c_double)
    peak = sqrt(kn * m_red) * 0.2_c_double
    call sedem_bond_params_init(p)
    p%tensile_strength = 0.5_c_double * peak
    p%shear_strength = 1e30_c_double
    call check_status(sim%bond_touching(ids(2:2), -1_c_int32_t, 0.0_c_double, p, made), SEDEM_OK, 'bond_touching')
    call check(made == 1, 'one bond made')
    call check_status(sim%get_bonds(bids, tension, shear, created), SEDEM_OK, 'get_bonds')
    call check(all(shape(bids) == [2, 1]) .and. bids(1, 1) == ids(1) .and. bids(2, 1) == ids(2), 'bond ids')
    call check_status(sim%advance(0.01_c_double), SEDEM_OK, 'advance')
    call check_status(sim%bond_counts(intact, broken, dropped), SEDEM_OK, 'bond_counts')
    call check(intact == 0 .and. broken == 1 .and. dropped == 0, 'the bond broke')
    call check_status(sim%get_bond_breaks(0_c_size_t, bids, time, xy, force, mode), SEDEM_OK, 'get_bond_breaks')
    call check(size(time) == 1 .and. mode(1) == SEDEM_BOND_BROKE_IN_TENSION, 'broke in tension')
    call check_status(sim%time_step(dt), SEDEM_OK, 'time_step')
    ! Found at the first step past the strength: at most one step's stretch K_n v dt above it.
    call check(force(1) >= p%tensile_strength .and. force(1) <= p%tensile_strength + kn * 0.2_c_double * dt, &
               'at its strength')
    call check(abs(xy(1, 1)) < 1e-9_c_double, 'midway')
    call check_status(sim%get_bonds(bids, tension, shear, created), SEDEM_OK, 'get_bonds after')
    call check(size(tension) == 0, 'no bond left')
    call sim%destroy()
  end subroutine

  subroutine test_ids_and_errors()
    type(sedem_simulation) :: sim
    type(sedem_material) :: bad
    type(sedem_diagnostics) :: d
    integer(c_int32_t) :: mat, body, first
    integer(c_int64_t), allocatable :: ids(:)
    integer(c_int32_t), allocatable :: mats(:)
    real(c_double), allocatable :: a(:), segs(:, :)
    integer(c_size_t) :: n
    integer(c_int64_t) :: steps
    real(c_double) :: dt, limit
    call check_status(sim%create(), SEDEM_OK, 'create with defaults')
    call check_status(sim%create(), SEDEM_ERR_WRONG_ORDER, 'a second create')
    call check(index(sim%last_error(), 'destroy it first') > 0, 'second create message')
    call check_status(sim%add_material(mat), SEDEM_OK, 'add_material')
    call check_status(sim%add_body(0.5_c_double, body), SEDEM_OK, 'add_body')
    call check_status(sim%set_body_rolling_friction(body, 0.2_c_double), SEDEM_ERR_INVALID_ARGUMENT, &
                      'rolling friction without the effect')
    call check(index(sim%last_error(), 'ROLLING_RESISTANCE is off') > 0, 'rolling friction message')
    call check_status(sim%set_body_rolling_friction(body, 0.0_c_double), SEDEM_OK, 'rolling friction 0')
    call check_status(sim%add_polyline(body, reshape([-50.0_c_double, 0.0_c_double, 50.0_c_double, 0.0_c_double], &
                                       [2, 2]), first), SEDEM_OK, 'add_polyline')
    call check_status(sim%get_segments(segs), SEDEM_OK, 'get_segments')
    call check(all(shape(segs) == [4, 1]) .and. segs(3, 1) == 50.0_c_double, 'segments')
    call check_status(sim%add_discs(reshape([0.0_c_double, 5.0_c_double, 10.0_c_double, 5.0_c_double, &
                                             20.0_c_double, 5.0_c_double], [2, 3]), &
                                    [1.0_c_double, 1.0_c_double, 2.0_c_double], [mat, mat, mat]), SEDEM_OK, 'add 3 discs')
    call check_status(sim%remove_discs([1_c_int64_t]), SEDEM_OK, 'remove_discs')
    call check_status(sim%add_discs(reshape([30.0_c_double, 5.0_c_double], [2, 1]), [1.0_c_double], [mat], ids), &
                      SEDEM_OK, 'add one more')
    call check(ids(1) == 3, 'ids are never reused')
    call check_status(sim%get_ids(ids), SEDEM_OK, 'get_ids')
    call check(size(ids) == 3 .and. all(ids == [0_c_int64_t, 2_c_int64_t, 3_c_int64_t]), 'ids ascending')
    call check_status(sim%get_materials(mats), SEDEM_OK, 'get_materials')
    call check(all(mats == mat), 'materials')
    call check_status(sim%get_field(SEDEM_FIELD_POSITION, a), SEDEM_OK, 'get_field position')
    call check(size(a) == 6 .and. a(3) == 20.0_c_double, 'flat field x0 y0 x1 y1 ... (disc 1 removed)')
    call check_status(sim%time_step(dt), SEDEM_OK, 'time_step')
    call check_status(sim%time_step_limit(limit), SEDEM_OK, 'time_step_limit')
    call check(dt > 0 .and. dt < limit, 'dt below the limit')
    call check_status(sim%step(10), SEDEM_OK, 'step (default integer)')
    call check_status(sim%step(5_c_int64_t), SEDEM_OK, 'step (int64)')
    call check_status(sim%step_count(steps), SEDEM_OK, 'step_count')
    call check(steps == 15, '15 steps')
    call check_status(sim%diagnostics(d), SEDEM_OK, 'diagnostics')
    call check(d%kinetic_energy > 0 .and. d%dissipation_tracked == 0, 'diagnostics values')

    ! Errors: the status, a message naming the problem, and nothing changed.
    call check_status(sim%add_discs(reshape([40.0_c_double, 5.0_c_double], [2, 1]), [-1.0_c_double], [mat]), &
                      SEDEM_ERR_INVALID_ARGUMENT, 'negative radius')
    call check(len(sim%last_error()) > 0, 'message after a negative radius')
    call check_status(sim%add_discs(reshape([40.0_c_double, 5.0_c_double], [2, 1]), [1.0_c_double], [7]), &
                      SEDEM_ERR_UNKNOWN_ID, 'unknown material')
    call check(index(sim%last_error(), 'material') > 0, 'unknown material message: ' // sim%last_error())
    call check_status(sim%add_discs(reshape([40.0_c_double, 5.0_c_double], [2, 1]), [1.0_c_double, 2.0_c_double], &
                      [mat]), SEDEM_ERR_INVALID_ARGUMENT, 'size mismatch')
    call check(index(sim%last_error(), 'add_discs: xy') > 0, 'size mismatch message')
    call check_status(sim%remove_discs([99_c_int64_t]), SEDEM_ERR_UNKNOWN_ID, 'remove unknown')
    call check_status(sim%get_field(SEDEM_FIELD_ANGLE, a), SEDEM_ERR_EFFECT_OFF, 'angle without rotation')
    call check(index(sim%last_error(), 'ROTATION') > 0, 'effect off message')
    call check_status(sim%set_time_step(2 * limit), SEDEM_ERR_UNSTABLE_TIME_STEP, 'dt above the limit')
    call check_status(sim%scene_run_until(1.0_c_double), SEDEM_ERR_WRONG_ORDER, 'scene call on a plain simulator')
    call check(index(sim%last_error(), 'scene') > 0, 'scene message')
    call check_status(sim%step(-1), SEDEM_ERR_INVALID_ARGUMENT, 'negative step count')
    call check_status(sim%disc_count(n), SEDEM_OK, 'disc_count')
    call check(n == 3, 'nothing changed by the failed calls')
    bad = sedem_default_material()
    bad%density = -1.0_c_double
    call check_status(sim%add_material(mat, bad), SEDEM_ERR_INVALID_ARGUMENT, 'negative density')
    call check(index(sim%last_error(), 'density') > 0, 'density message')
    call sim%destroy()
    ! A call without a simulator: NULL handle, message in sedem_last_error(NULL).
    call check_status(sim%disc_count(n), SEDEM_ERR_NULL_ARGUMENT, 'call after destroy')
    call check(len(sim%last_error()) > 0, 'message of a NULL handle')
  end subroutine

  subroutine test_scene()
    type(sedem_simulation) :: sim, missing, loaded
    type(c_ptr) :: run_file
    type(sedem_front) :: front
    type(sedem_front_options) :: fo
    type(sedem_area_balance) :: ab
    character(len=:), allocatable :: yaml
    character(len=1), parameter :: nl = new_line('a')
    real(c_double), allocatable :: dep(:), pkg(:), x(:), z(:), xy(:, :), r(:), segs(:, :), z_of(:), xy2(:, :)
    real(c_double) :: t, sl, rate
    integer(c_size_t) :: n
    integer :: k
    yaml = 'materials:' // nl // &
      '  - {name: gravel, normal_stiffness: 1.0e9, shear_stiffness: 2.0e8, friction: 0.3}' // nl // &
      'bodies:' // nl // &
      '  - name: basin' // nl // &
      '    polylines:' // nl // &
      '      - [[-500, 300], [-500, 0], [0, -80], [1500, -80], [1500, 300]]' // nl // &
      'domain: {min: [-600, -400], max: [1600, 400]}' // nl // &
      'viscous_damping: 1.0e5' // nl // &
      'effects: [viscous_damping]' // nl // &
      'sea_level: {initial_m: 0, rate_m_per_ka: 0.5}' // nl // &
      'supply:' // nl // &
      '  area_m2_per_ka: 1000' // nl // &
      '  package_interval_ka: 10' // nl // &
      '  radius: {distribution: uniform, min_m: 20, max_m: 30}' // nl // &
      'time: {duration_ka: 40, model_seconds_per_ka: 1, settle_model_seconds: 2, output_ka: [20, 40]}' // nl
    call check_status(sim%from_scene_text(yaml, 'inline.yaml'), SEDEM_OK, 'from_scene_text')
    call check_status(sim%scene_run_until(25.0_c_double), SEDEM_OK, 'scene_run_until')
    call check_status(sim%scene_time(t), SEDEM_OK, 'scene_time')
    call check(t == 25.0_c_double, 'scene time 25 ka')
    call check_status(sim%scene_sea_level(sl), SEDEM_OK, 'scene_sea_level')
    call check(abs(sl - 12.5_c_double) < 1e-12_c_double, 'sea level 12.5 m')
    call check_status(sim%scene_package_interval(rate), SEDEM_OK, 'scene_package_interval')
    call check(rate == 10.0_c_double, 'package interval 10 ka')
    call check_status(sim%scene_duration(rate), SEDEM_OK, 'scene_duration')
    call check(rate == 40.0_c_double, 'duration 40 ka')
    call check_status(sim%scene_profile_spacing(rate), SEDEM_OK, 'scene_profile_spacing')
    call check(rate == 20.0_c_double, 'profile spacing = smallest radius')
    call check_status(sim%disc_count(n), SEDEM_OK, 'disc_count')
    call check(n > 0, 'the scene placed discs')
    call check_status(sim%scene_deposition_times(dep), SEDEM_OK, 'deposition times')
    call check(size(dep) == n, 'one deposition time per disc')
    call check(all(dep == 0.0_c_double .or. dep == 10.0_c_double .or. dep == 20.0_c_double), 'package times')
    call check_status(sim%scene_disc_records(SEDEM_RECORD_PACKAGE, pkg), SEDEM_OK, 'package records')
    call check(all(pkg == dep / 10.0_c_double), 'package index = deposition time / 10 ka')
    call check_status(sim%scene_disc_records(SEDEM_RECORD_CUMULATIVE_MAX_SHEAR, pkg), SEDEM_ERR_EFFECT_OFF, &
                      'cumulative strain without its effect')
    call check_status(sim%scene_supply_rate(rate), SEDEM_OK, 'scene_supply_rate')
    call check(rate == 1000.0_c_double, 'supply rate of the scene')
    call check_status(sim%scene_set_supply_rate(-1.0_c_double), SEDEM_ERR_INVALID_ARGUMENT, 'negative supply rate')
    call check(index(sim%last_error(), 'supply rate') > 0, 'supply rate message')
    call check_status(sim%scene_run_until(10.0_c_double), SEDEM_ERR_INVALID_ARGUMENT, 'run backwards')
    call check(index(sim%last_error(), 'current time') > 0, 'backwards message')

    allocate(x(401))
    x = [(-500.0_c_double + 5.0_c_double * k, k = 0, 400)]
    call check_status(sim%surface_profile(x, z), SEDEM_OK, 'surface_profile')
    call check(size(z) == size(x), 'profile size')
    call check(all(z(2:400) >= -80.0_c_double - 1e-9_c_double), 'profile above the floor')
    call check(any(z(2:400) > -70.0_c_double), 'discs raise the profile')
    ! The same from the arrays the simulator reports.
    call check_status(sim%get_positions(xy), SEDEM_OK, 'positions')
    call check_status(sim%get_radii(r), SEDEM_OK, 'radii')
    call check_status(sim%get_segments(segs), SEDEM_OK, 'segments')
    call check_status(surface_profile_of(x, z_of, xy, r, segs), SEDEM_OK, 'surface_profile_of')
    call check(all(z_of == z .or. (ieee_is_nan(z_of) .and. ieee_is_nan(z))), &
               'surface_profile_of agrees with surface_profile')
    fo = sedem_default_front_options()
    fo%sea_level_m = sl
    fo%gap_fill_m = 50.0_c_double
    call check_status(measure_front(x, z, front, fo), SEDEM_OK, 'measure_front')
    call check(front%window_used_m > 0, 'front window')
    ! A host holds sea level (the run semantics are the C API tests').
    call check_status(sim%scene_set_sea_level(-30.0_c_double), SEDEM_OK, 'scene_set_sea_level')
    call check_status(sim%scene_set_supply_rate(2000.0_c_double), SEDEM_OK, 'scene_set_supply_rate')
    call check_status(sim%scene_supply_rate(rate), SEDEM_OK, 'scene_supply_rate after setting it')
    call check(rate == 2000.0_c_double, 'supply rate as set')
    call check_status(sim%scene_run_until(28.0_c_double), SEDEM_OK, 'run on with the host values')
    call check_status(sim%scene_sea_level(sl), SEDEM_OK, 'scene_sea_level')
    call check(sl == -30.0_c_double, 'held sea level')
    call check_status(sim%scene_area_balance(ab), SEDEM_OK, 'scene_area_balance')
    call check(ab%packages > 0 .and. abs(ab%placed_m2 + ab%unplaced_m2 + ab%carried_m2 - ab%supplied_m2) <= &
               1e-9_c_double * ab%supplied_m2, 'area balance adds up')
    ! A run file written through the C API.
    call check_status(sedem_run_file_create(sim%handle, 'fortran_run.h5' // c_null_char, SEDEM_RUN_FILE_VTK_SERIES, &
                      run_file), SEDEM_OK, 'run_file_create')
    call check_status(sedem_run_file_write(run_file, sim%handle, ieee_value(1.0_c_double, ieee_quiet_nan), &
                      ieee_value(1.0_c_double, ieee_quiet_nan)), SEDEM_OK, 'run_file_write')
    call check_status(sedem_run_file_write(run_file, sim%handle, 1.0_c_double, 0.0_c_double), &
                      SEDEM_ERR_INVALID_ARGUMENT, 'run_file_write back in time')
    call check(index(sedem_run_file_last_error(run_file), 'time') > 0, 'run file message: ' // &
               sedem_run_file_last_error(run_file))
    call check_status(sedem_run_file_get_snapshot_count(run_file, n), SEDEM_OK, 'run_file_get_snapshot_count')
    call check(n == 1, 'one snapshot written')
    call check_status(sedem_run_file_close(run_file), SEDEM_OK, 'run_file_close')
    ! Checkpoint and restart: the loaded scene continues exactly as the saved one.
    call check_status(sim%save('fortran_checkpoint.h5'), SEDEM_OK, 'save')
    call check_status(sim%scene_run_until(40.0_c_double), SEDEM_OK, 'run the original on')
    call check_status(sim%get_positions(xy), SEDEM_OK, 'positions of the original')
    call check_status(loaded%load('fortran_checkpoint.h5'), SEDEM_OK, 'load')
    call check_status(loaded%scene_time(t), SEDEM_OK, 'scene_time of the loaded')
    call check(t == 28.0_c_double, 'loaded at 28 ka')
    call check_status(loaded%scene_run_until(40.0_c_double), SEDEM_OK, 'run the loaded on')
    call check_status(loaded%get_positions(xy2), SEDEM_OK, 'positions of the loaded')
    call check(size(xy2) == size(xy), 'same disc count after restart')
    if (size(xy2) == size(xy)) call check(all(xy2 == xy), 'same positions after restart')
    call loaded%destroy()
    call check_status(loaded%load('/nonexistent/checkpoint.h5'), SEDEM_ERR_INVALID_ARGUMENT, 'load a missing file')
    call check(index(loaded%last_error(), '/nonexistent/checkpoint.h5') > 0, 'missing checkpoint message')
    call sim%destroy()

    call check_status(missing%from_scene_file('/nonexistent/scene.yaml'), SEDEM_ERR_INVALID_ARGUMENT, 'missing file')
    call check(index(missing%last_error(), '/nonexistent/scene.yaml') > 0, 'missing file message names the path')
    call check(.not. missing%is_created(), 'no simulator after a failed creation')
    call check_status(missing%from_scene_text('materials:' // nl // '  - {name: g, density: -3}' // nl // &
                      'bodies: []' // nl, 'bad.yaml'), SEDEM_ERR_INVALID_ARGUMENT, 'bad scene')
    call check(index(missing%last_error(), 'bad.yaml:2') > 0, 'bad scene message: ' // missing%last_error())
  end subroutine

  subroutine test_analysis()
    real(c_double), allocatable :: x(:), z(:), strain(:, :), grid_values(:, :), ref_xy(:, :), cur_xy(:, :)
    integer(c_int64_t), allocatable :: ids(:)
    integer(c_int32_t), allocatable :: classes(:)
    type(sedem_front) :: front
    type(sedem_failure) :: failure
    real(c_double) :: col_xz(2, 9), col_r(9), col_strain(9)
    type(sedem_strain_options) :: so
    type(sedem_grid) :: grid
    real(c_double) :: shear, tan_dip
    integer :: k, i, j, flagged
    ! A disc r = 1 at (1, 1) on a floor z = 0.
    call check_status(surface_profile_of([-1.0_c_double, 1.0_c_double, 5.0_c_double], z, &
                      reshape([1.0_c_double, 1.0_c_double], [2, 1]), [1.0_c_double], &
                      reshape([0.0_c_double, 0.0_c_double, 10.0_c_double, 0.0_c_double], [4, 1])), SEDEM_OK, &
                      'surface_profile_of')
    call check(ieee_is_nan(z(1)) .and. z(2) == 2.0_c_double .and. z(3) == 0.0_c_double, 'profile values')
    call check_status(surface_profile_of([0.5_c_double], z, reshape([1.0_c_double, 1.0_c_double], [2, 1])), &
                      SEDEM_ERR_INVALID_ARGUMENT, 'disc_xz without radii')
    call check(index(sedem_error_message(), 'radii') > 0, 'module message')
    ! A wedge: topset z = 0 to x = 1000 m, a 32 degree foreset down to -200 m.
    tan_dip = tan(32.0_c_double * acos(-1.0_c_double) / 180.0_c_double)
    allocate(x(1001), z(1001))
    do k = 1, 1001
      x(k) = 2.0_c_double * (k - 1)
      z(k) = 0.0_c_double
      if (x(k) > 1000.0_c_double) z(k) = max(-200.0_c_double, -(x(k) - 1000.0_c_double) * tan_dip)
    end do
    call check_status(measure_front(x, z, front), SEDEM_OK, 'measure_front of a wedge')
    call check(iand(front%flags, SEDEM_FRONT_FORESET) /= 0 .and. iand(front%flags, SEDEM_FRONT_SHORELINE) /= 0, &
               'front flags')
    call check(abs(front%foreset_dip_deg - 32.0_c_double) < 1e-9_c_double, 'foreset dip 32 degrees')
    call check(front%front_height_m == 200.0_c_double, 'front height')
    call check_status(measure_front(x, z(1:10), front), SEDEM_ERR_INVALID_ARGUMENT, 'x and z sizes')
    call check_status(measure_front(x(1001:1:-1), z, front), SEDEM_ERR_INVALID_ARGUMENT, 'x descending')
    call check(index(sedem_error_message(), 'sedem_measure_front') > 0, 'C message of a handle-free call')
    ! A column of localised discs (r = 5 m) under the foreset at x = 1100 m, down to z = -150 m:
    ! 150 - 100 tan 32 below the profile there.
    do k = 1, 9
      col_xz(:, k) = [1100.0_c_double, -150.0_c_double + 10.0_c_double * (k - 1)]
    end do
    col_r = 5.0_c_double
    col_strain = 0.5_c_double
    call check_status(measure_front(x, z, front), SEDEM_OK, 'measure_front again')
    call check_status(measure_failure_depth(col_xz, col_r, col_strain, x, z, front, failure), SEDEM_OK, &
                      'measure_failure_depth')
    call check(failure%flags == ior(SEDEM_FAILURE_FRONT, SEDEM_FAILURE_BAND), 'failure flags')
    call check(abs(failure%depth_m - (150.0_c_double - 100.0_c_double * tan_dip)) < 1e-9_c_double, 'failure depth')
    call check(failure%band_discs == 9, 'band discs')
    call check_status(measure_failure_depth(col_xz, col_r(1:8), col_strain, x, z, front, failure), &
                      SEDEM_ERR_INVALID_ARGUMENT, 'failure depth sizes')
    ! Simple shear of a square lattice: gamma_max = g sqrt(g^2 + 4) / 2.
    allocate(ids(49), ref_xy(2, 49), cur_xy(2, 49))
    do j = 0, 6
      do i = 0, 6
        k = 1 + i + 7 * j
        ids(k) = 100 + k
        ref_xy(:, k) = [real(i, c_double), real(j, c_double)]
        cur_xy(:, k) = [real(i, c_double) + 0.5_c_double * j, real(j, c_double)]
      end do
    end do
    so = sedem_default_strain_options()
    so%neighbour_radius_m = 1.5_c_double
    call check_status(strain_between(ids, ref_xy, ids, cur_xy, so, strain), SEDEM_OK, 'strain_between')
    call check(all(shape(strain) == [SEDEM_STRAIN_COMPONENT_COUNT, 49]), 'strain shape (6, n)')
    shear = 0.5_c_double * sqrt(0.25_c_double + 4.0_c_double) / 2.0_c_double
    flagged = 0
    do k = 1, 49
      if (ieee_is_nan(strain(1 + SEDEM_STRAIN_MAX_SHEAR, k))) then
        flagged = flagged + 1
      else
        call check(abs(strain(1 + SEDEM_STRAIN_MAX_SHEAR, k) - shear) < 1e-9_c_double, 'simple shear gamma')
      end if
    end do
    call check(flagged == 0, 'no disc flagged')
    grid = sedem_default_grid()
    grid%nx = 3
    grid%nz = 2
    grid%dx = 3.0_c_double
    grid%dz = 3.0_c_double
    call check_status(strain_grid(ids, ref_xy, ids, cur_xy, so, SEDEM_STRAIN_MAX_SHEAR, grid, grid_values), &
                      SEDEM_OK, 'strain_grid')
    call check(all(shape(grid_values) == [3, 2]), 'grid shape (nx, nz)')
    call check(abs(grid_values(1, 1) - shear) < 1e-9_c_double, 'grid value')
    so%neighbour_radius_m = 0.0_c_double
    call check_status(strain_between(ids, ref_xy, ids, cur_xy, so, strain), SEDEM_ERR_INVALID_ARGUMENT, &
                      'strain without a radius')
    call check(index(sedem_error_message(), 'neighbour_radius_m') > 0, 'strain message')
    call check_status(classify_trajectory(reshape([0.0_c_double, 0.0_c_double, 10.0_c_double, 1.0_c_double, &
                      11.0_c_double, 20.0_c_double], [2, 3]), 1_c_int32_t, 0.5_c_double, classes), SEDEM_OK, &
                      'classify_trajectory')
    call check(size(classes) == 2, 'two intervals')
    call check(classes(1) == SEDEM_TRAJECTORY_PROGRADATION .and. classes(2) == SEDEM_TRAJECTORY_AGGRADATION, &
               'trajectory classes')
  end subroutine

end program test_sedem_fortran
