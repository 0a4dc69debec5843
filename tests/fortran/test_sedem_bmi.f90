! Tests of the Fortran BMI face, type(bmi_sedem) of module sedem_bmi (docs/bmi.md "Fortran"), from
! a host's side: the C struct mirror, calls before initialize, the time rules (years; update lands
! on package times, update_until exactly), inputs reaching the run, the profile and disc grids,
! names, types, sizes, 1-based indices, and failures with messages. The scene is the one of
! tests/bmi/test_bmi_c.c, written to a temporary file.
program test_sedem_bmi
  use, intrinsic :: iso_c_binding
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  use bmif_2_0
  use sedem_bmi
  implicit none

  ! The C API calls the checks compare with (include/sedem/sedem.h).
  interface
    function sedem_scene_get_sea_level(sim, sea_level_m) bind(C, name="sedem_scene_get_sea_level") result(st)
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: sea_level_m
      integer(c_int) :: st
    end function
    function sedem_scene_get_supply_rate(sim, rate) bind(C, name="sedem_scene_get_supply_rate") result(st)
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: rate
      integer(c_int) :: st
    end function
    function sedem_scene_get_time(sim, t_ka) bind(C, name="sedem_scene_get_time") result(st)
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: t_ka
      integer(c_int) :: st
    end function
    function sedem_get_disc_count(sim, n) bind(C, name="sedem_get_disc_count") result(st)
      import :: c_ptr, c_size_t, c_int
      type(c_ptr), value :: sim
      integer(c_size_t), intent(out) :: n
      integer(c_int) :: st
    end function
  end interface

  character(len=*), parameter :: SEA = 'sea_water_surface__elevation'
  character(len=*), parameter :: SUPPLY = 'channel_exit_water_sediment~bedload__volume-per-width_rate'
  character(len=*), parameter :: SURFACE = 'sea_bottom_surface__elevation'
  character(len=*), parameter :: IDS = 'sediment_particle__identification_number'
  character(len=*), parameter :: AGE = 'sediment_particle_deposition__age'

  integer :: failures = 0
  character(len=:), allocatable :: scene_path

  call write_scene()
  call test_struct_and_unbound()
  call test_time_and_updates()
  call test_variables_inputs_and_outputs()
  call test_grids()
  call remove_scene()

  if (failures > 0) then
    print '(a, i0, a)', 'FORTRAN BMI TESTS FAILED: ', failures, ' check(s)'
    error stop 1
  end if
  print '(a)', 'FORTRAN BMI TESTS PASSED'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      print '(2a)', 'FAILED: ', what
    end if
  end subroutine

  subroutine ok(model, status, what)
    class(bmi_sedem), intent(in) :: model
    integer, intent(in) :: status
    character(len=*), intent(in) :: what
    if (status /= BMI_SUCCESS) then
      failures = failures + 1
      print '(4a)', 'FAILED: ', what, ': ', model%last_error()
    end if
  end subroutine

  ! A call that must fail with a message containing text.
  subroutine fails(model, status, text, what)
    class(bmi_sedem), intent(in) :: model
    integer, intent(in) :: status
    character(len=*), intent(in) :: text, what
    character(len=:), allocatable :: message
    if (status /= BMI_FAILURE) then
      failures = failures + 1
      print '(3a)', 'FAILED: ', what, ': succeeded, should fail'
      return
    end if
    message = model%last_error()
    if (index(message, text) == 0) then
      failures = failures + 1
      print '(6a)', 'FAILED: ', what, ": message '", message, "' lacks ", text
    end if
  end subroutine

  logical function has(names, name)
    character(len=*), intent(in) :: names(:), name
    integer :: k
    has = .false.
    do k = 1, size(names)
      if (trim(names(k)) == name) has = .true.
    end do
  end function

  ! The scene of tests/bmi/test_bmi_c.c, in a new file under $TMPDIR (or /tmp).
  subroutine write_scene()
    character(len=1024) :: dir
    character(len=64) :: leaf
    integer :: u, ios, length, attempt, clock(8)
    real :: r
    call get_environment_variable('TMPDIR', dir, length)
    if (length == 0 .or. length > len(dir)) dir = '/tmp'
    call random_seed()
    do attempt = 1, 20
      call date_and_time(values=clock)
      call random_number(r)
      write(leaf, '(a, i0, a, i0, a)') 'sedem_bmi_fortran_', clock(7) * 1000 + clock(8), '_', &
                                       int(r * 1.0e8), '.yaml'
      scene_path = trim(dir) // '/' // trim(leaf)
      open(newunit=u, file=scene_path, status='new', action='write', iostat=ios)
      if (ios == 0) exit
    end do
    if (ios /= 0) error stop 'cannot create a scene file in $TMPDIR or /tmp'
    write(u, '(a)') 'materials:'
    write(u, '(a)') '  - {name: gravel, normal_stiffness: 1.0e9, shear_stiffness: 2.0e8, friction: 0.3}'
    write(u, '(a)') 'bodies:'
    write(u, '(a)') '  - name: basin'
    write(u, '(a)') '    polylines:'
    write(u, '(a)') '      - [[-500, 300], [-500, 0], [0, -80], [1500, -80], [1500, 300]]'
    write(u, '(a)') 'domain: {min: [-600, -400], max: [1600, 400]}'
    write(u, '(a)') 'viscous_damping: 1.0e5'
    write(u, '(a)') 'effects: [viscous_damping, cumulative_strain]'
    write(u, '(a)') 'sea_level: {initial_m: 0, rate_m_per_ka: 0.5}'
    write(u, '(a)') 'supply:'
    write(u, '(a)') '  area_m2_per_ka: 1000'
    write(u, '(a)') '  package_interval_ka: 10'
    write(u, '(a)') '  radius: {distribution: uniform, min_m: 20, max_m: 30}'
    write(u, '(a)') 'time: {duration_ka: 40, model_seconds_per_ka: 1, settle_model_seconds: 2, output_ka: [20, 40]}'
    close(u)
  end subroutine

  subroutine remove_scene()
    integer :: u, ios
    open(newunit=u, file=scene_path, status='old', iostat=ios)
    if (ios == 0) close(u, status='delete')
    deallocate(scene_path)
  end subroutine

  ! The struct mirror has the C layout and register_bmi_sedem sets every pointer; an object with
  ! no model fails with C's messages; a bad scene file fails naming it.
  subroutine test_struct_and_unbound()
    type(c_bmi) :: raw
    integer(c_intptr_t) :: words(42)
    type(bmi_sedem) :: m
    double precision :: t
    integer :: n
    call check(c_sizeof(raw) == 42 * c_sizeof(c_null_ptr), 'type(c_bmi) is data + 41 function pointers')
    call check(c_associated(register_bmi_sedem(raw)), 'register_bmi_sedem returns the struct')
    words = transfer(raw, words)
    call check(words(1) == 0, 'registered struct: data NULL')
    call check(all(words(2:) /= 0), 'registered struct: every function pointer set')
    call fails(m, m%get_current_time(t), 'not initialized', 'get_current_time before initialize')
    call fails(m, m%get_output_item_count(n), 'not initialized', 'get_output_item_count before initialize')
    call check(.not. c_associated(m%simulator()), 'no simulator before initialize')
    call fails(m, m%initialize('/nonexistent/scene.yaml'), '/nonexistent/scene.yaml', 'missing scene file')
    call fails(m, m%update(), 'not initialized', 'update after a failed initialize')
    call ok(m, m%finalize(), 'finalize after a failed initialize')
    call ok(m, m%finalize(), 'finalize twice')
  end subroutine

  subroutine test_time_and_updates()
    type(bmi_sedem) :: m
    character(len=BMI_MAX_COMPONENT_NAME), pointer :: name
    character(len=16), pointer :: short_name
    character(len=BMI_MAX_UNITS_NAME) :: units
    character(len=1) :: tiny
    double precision :: t0, t1, dt, now
    real(c_double) :: ka
    call ok(m, m%initialize(scene_path), 'initialize')
    call check(c_associated(m%simulator()), 'simulator after initialize')
    nullify(name, short_name)
    call ok(m, m%get_component_name(name), 'get_component_name')
    if (associated(name)) call check(trim(name) == 'sedem', 'component name "sedem"')
    call fails(m, m%get_component_name(short_name), 'BMI_MAX_COMPONENT_NAME', 'component name pointer of len 16')
    call check(.not. associated(short_name), 'failed get_component_name leaves name disassociated')
    call ok(m, m%get_time_units(units), 'get_time_units')
    call check(units == 'yr', 'time units "yr"')
    call fails(m, m%get_time_units(tiny), 'needs 2', 'time units into character(len=1)')
    call ok(m, m%get_start_time(t0), 'get_start_time')
    call ok(m, m%get_end_time(t1), 'get_end_time')
    call ok(m, m%get_time_step(dt), 'get_time_step')
    call check(t0 == 0d0 .and. t1 == 40000d0 .and. dt == 10000d0, 'start 0, end 40000 yr, step 10000 yr')
    call ok(m, m%get_current_time(now), 'get_current_time')
    call check(now == 0d0, 'current time 0 after initialize')

    call ok(m, m%update(), 'update')
    call ok(m, m%get_current_time(now), 'get_current_time')
    call check(now == 10000d0, 'update lands on the package time 10000 yr')
    call ok(m, m%update_until(12345d0), 'update_until 12345')
    call ok(m, m%get_current_time(now), 'get_current_time')
    call check(now == 12345d0, 'update_until lands exactly on 12345 yr')
    call check(sedem_scene_get_time(m%simulator(), ka) == 0, 'sedem_scene_get_time')
    call check(abs(ka - 12.345d0) < 1d-12, 'the scene is at 12.345 ka')
    call ok(m, m%update(), 'update from between package times')
    call ok(m, m%get_current_time(now), 'get_current_time')
    call check(now == 20000d0, 'update goes to the next package time (20000 yr), not now + dt')
    call fails(m, m%update_until(1000d0), 'before the current time', 'update_until into the past')
    call fails(m, m%update_until(50000d0), 'after the end time', 'update_until past the end')
    call ok(m, m%update_until(40000d0), 'update_until the end time')
    call fails(m, m%update(), 'end time', 'update at the end time')

    ! initialize again: the object is intent(out), so the old model is finalized first.
    call ok(m, m%initialize(scene_path), 'initialize an initialized object')
    call ok(m, m%get_current_time(now), 'get_current_time after re-initialize')
    call check(now == 0d0, 're-initialized model starts at 0')
    call ok(m, m%finalize(), 'finalize')
    call check(.not. c_associated(m%simulator()), 'no simulator after finalize')
    call fails(m, m%get_current_time(now), 'not initialized', 'get_current_time after finalize')
  end subroutine

  subroutine test_variables_inputs_and_outputs()
    type(bmi_sedem) :: m
    character(len=BMI_MAX_VAR_NAME), pointer :: inputs(:), outputs(:)
    character(len=10), pointer :: short_names(:)
    character(len=BMI_MAX_TYPE_NAME) :: type
    double precision :: v(1), back(1), two(2)
    double precision, pointer :: p(:)
    real :: r(1)
    integer :: nin, nout, k, i1(1)
    real(c_double) :: x
    call ok(m, m%initialize(scene_path), 'initialize')
    call ok(m, m%get_input_item_count(nin), 'get_input_item_count')
    call ok(m, m%get_output_item_count(nout), 'get_output_item_count')
    call check(nin == 2, '2 inputs')
    call check(nout == 18, '18 outputs (with the cumulative_strain effect)')
    nullify(inputs, outputs, short_names)
    call ok(m, m%get_input_var_names(inputs), 'get_input_var_names')
    call ok(m, m%get_output_var_names(outputs), 'get_output_var_names')
    if (associated(inputs) .and. associated(outputs)) then
      call check(size(inputs) == nin .and. size(outputs) == nout, 'name lists as long as the counts')
      call check(has(inputs, SEA) .and. has(inputs, SUPPLY), 'inputs: sea level and supply')
      call check(has(outputs, SURFACE) .and. has(outputs, IDS) .and. &
                 has(outputs, 'sediment_particle__cumulative_max_shear_strain'), 'outputs listed')
      do k = 1, size(outputs)
        call ok(m, m%get_var_type(outputs(k), type), 'get_var_type of every output (padded name)')
      end do
    else
      call check(.false., 'name pointers associated')
    end if
    call fails(m, m%get_output_var_names(short_names), 'BMI_MAX_VAR_NAME', 'names pointer of len 10')

    ! Inputs reach the run: a held sea level, a supply in m2/yr (x 1000 per ka).
    v = 20d0
    call ok(m, m%set_value_double(SEA, v), 'set sea level')
    call ok(m, m%get_value_double(SEA, back), 'get sea level')
    call check(back(1) == 20d0, 'sea level back: 20 m')
    v = 3d0
    call ok(m, m%set_value_double(SUPPLY, v), 'set supply')
    call check(sedem_scene_get_supply_rate(m%simulator(), x) == 0, 'sedem_scene_get_supply_rate')
    call check(abs(x - 3000d0) < 1d-9, 'supply 3 m2/yr reaches the scene as 3000 m2/ka')
    call ok(m, m%get_value_double(SUPPLY, back), 'get supply')
    call check(abs(back(1) - 3d0) < 1d-12, 'supply back: 3 m2/yr')
    call ok(m, m%set_value_at_indices_double(SUPPLY, [1], [2d0]), 'set supply at index 1')
    call ok(m, m%get_value_at_indices_double(SUPPLY, back, [1]), 'get supply at index 1')
    call check(abs(back(1) - 2d0) < 1d-12, 'supply at index 1: 2 m2/yr')
    call fails(m, m%set_value_at_indices_double(SUPPLY, [2], [2d0]), 'index 2 out of [1, 1]', &
               'index 2 of a scalar (indices are 1-based)')
    call fails(m, m%get_value_at_indices_double(SUPPLY, back, [0]), 'index 0 out of [1, 1]', 'index 0')
    call fails(m, m%set_value_double(SEA, two), 'src has 2 elements', 'two values for a scalar')
    call fails(m, m%set_value_double(SURFACE, [(0d0, k = 1, 101)]), 'output variable', 'setting an output')
    call fails(m, m%set_value_int(IDS, [1]), 'output variable', 'set_value_int on the ids')
    call fails(m, m%set_value_int(SEA, [1]), 'use set_value_double', 'set_value_int on a double input')
    call fails(m, m%set_value_float(SEA, [1.0]), 'use set_value_double', 'set_value_float')
    call fails(m, m%get_value_float(SEA, r), 'use get_value_double', 'get_value_float')
    call fails(m, m%get_value_int(SEA, i1), 'use get_value_double', 'get_value_int on a double')
    nullify(p)
    call fails(m, m%get_value_ptr_double(SURFACE, p), 'get_value', 'get_value_ptr_double')
    call check(.not. associated(p), 'get_value_ptr_double leaves dest_ptr as it was')
    call fails(m, m%get_value_double('porosity', back), "unknown variable 'porosity'", 'a bad variable name')
    call fails(m, m%get_var_units('porosity', type), "unknown variable 'porosity'", 'units of a bad name')
    call fails(m, m%set_value_double(SEA, [ieee_nan()]), 'sea', 'NaN sea level')

    call ok(m, m%update(), 'update')
    call check(sedem_scene_get_sea_level(m%simulator(), x) == 0, 'sedem_scene_get_sea_level')
    call check(x == 20d0, 'the sea level set is held through the update')
    call ok(m, m%get_value_double(SEA, back), 'get sea level after update')
    call check(back(1) == 20d0, 'sea level still 20 m')
    call ok(m, m%finalize(), 'finalize')
  end subroutine

  function ieee_nan() result(x)
    double precision :: x
    x = ieee_value(x, ieee_quiet_nan)
  end function

  function disc_count(m) result(n)
    class(bmi_sedem), intent(in) :: m
    integer :: n
    if (m%get_grid_size(1, n) /= BMI_SUCCESS) n = -1
  end function

  subroutine test_grids()
    type(bmi_sedem) :: m
    character(len=BMI_MAX_TYPE_NAME) :: type, units, loc
    integer :: grid, rank, n, shape(1), nbytes, itemsize, k, count, before, n_ids, no_faces(0)
    integer :: bad_shape(1)
    integer(c_size_t) :: n_c
    integer, allocatable :: disc_ids(:), edges(:), picked(:)
    double precision :: spacing(1), origin(1)
    double precision, allocatable :: x(:), z(:), zz(:), ages(:), cx(:), wrong(:)
    call ok(m, m%initialize(scene_path), 'initialize')
    call ok(m, m%update(), 'update to 10 ka')

    ! The profile: grid 0, uniform rectilinear, rank 1.
    call ok(m, m%get_var_grid(SURFACE, grid), 'get_var_grid')
    call check(grid == 0, 'the profile is grid 0')
    call ok(m, m%get_grid_type(grid, type), 'get_grid_type')
    call check(type == 'uniform_rectilinear', 'grid 0 uniform_rectilinear')
    call ok(m, m%get_grid_rank(grid, rank), 'get_grid_rank')
    call check(rank == 1, 'grid 0 rank 1')
    call ok(m, m%get_grid_size(grid, n), 'get_grid_size')
    call check(n == 101, 'grid 0: 101 nodes (-500 .. 1500 m every 20 m)')
    call ok(m, m%get_grid_shape(grid, shape), 'get_grid_shape')
    call check(shape(1) == n, 'shape [grid size]')
    call ok(m, m%get_grid_spacing(grid, spacing), 'get_grid_spacing')
    call ok(m, m%get_grid_origin(grid, origin), 'get_grid_origin')
    call check(spacing(1) == 20d0 .and. origin(1) == -500d0, 'spacing 20 m, origin -500 m')
    call ok(m, m%get_var_type(SURFACE, type), 'get_var_type')
    call check(type == 'double precision', 'profile type "double precision"')
    call ok(m, m%get_var_units(SURFACE, units), 'get_var_units')
    call check(units == 'm', 'profile units m')
    call ok(m, m%get_var_location(SURFACE, loc), 'get_var_location')
    call check(loc == 'node', 'profile on nodes')
    call ok(m, m%get_var_itemsize(SURFACE, itemsize), 'get_var_itemsize')
    call ok(m, m%get_var_nbytes(SURFACE, nbytes), 'get_var_nbytes')
    call check(itemsize == 8 .and. nbytes == itemsize * n, 'nbytes = itemsize x grid size (double)')
    allocate(x(n), z(n), zz(2 * n))
    call ok(m, m%get_grid_x(grid, x), 'get_grid_x')
    call check(all(x == [(origin(1) + spacing(1) * (k - 1), k = 1, n)]), 'node x = x0 + (k-1) dx')
    call ok(m, m%get_value_double(SURFACE, z), 'get_value_double of the profile')
    call check(any(z == z), 'the profile has values')
    zz = -1d30
    call ok(m, m%get_value_double(SURFACE, zz(1:2 * n:2)), 'get_value_double into a strided section')
    call check(all(zz(1:2 * n:2) == z .or. (z /= z .and. zz(1:2 * n:2) /= zz(1:2 * n:2))), &
               'strided section gets the same values')
    call check(all(zz(2:2 * n:2) == -1d30), 'strided section: the other elements untouched')
    allocate(wrong(n - 1))
    call fails(m, m%get_value_double(SURFACE, wrong), 'dest has 100 elements', 'dest one element short')
    call fails(m, m%get_grid_y(grid, x), 'no y', 'grid 0 has no y')
    call fails(m, m%get_grid_shape(grid, bad_shape(1:0)), 'rank 1', 'shape array with no element')
    call ok(m, m%get_grid_edge_count(grid, count), 'get_grid_edge_count')
    call check(count == n - 1, 'profile: n - 1 edges')
    allocate(edges(2 * count))
    call ok(m, m%get_grid_edge_nodes(grid, edges), 'get_grid_edge_nodes')
    call check(all(edges(1:2 * count:2) == [(k, k = 1, count)]) .and. &
               all(edges(2:2 * count:2) == [(k + 1, k = 1, count)]), 'edges (k, k+1), nodes from 1')

    ! The discs: grid 1, unstructured, nodes at the disc centres.
    call ok(m, m%get_var_grid(AGE, grid), 'get_var_grid of the ages')
    call check(grid == 1, 'the discs are grid 1')
    call ok(m, m%get_grid_type(grid, type), 'get_grid_type')
    call check(type == 'unstructured', 'grid 1 unstructured')
    call ok(m, m%get_grid_size(grid, n), 'get_grid_size')
    call check(sedem_get_disc_count(m%simulator(), n_c) == 0, 'sedem_get_disc_count')
    call check(n == int(n_c) .and. n > 0, 'grid 1 size = disc count')
    allocate(ages(n), disc_ids(n), cx(n))
    call ok(m, m%get_value_double(AGE, ages), 'get_value_double of the ages')
    call check(all(ages == 10000d0 .or. ages == 0d0), 'ages 10000 or 0 yr (packages at 0 and 10 ka)')
    call ok(m, m%get_var_type(IDS, type), 'get_var_type of the ids')
    call check(type == 'integer', 'ids type "integer"')
    call ok(m, m%get_var_itemsize(IDS, itemsize), 'get_var_itemsize of the ids')
    call ok(m, m%get_var_nbytes(IDS, nbytes), 'get_var_nbytes of the ids')
    call check(itemsize == storage_size(0) / 8 .and. nbytes == itemsize * n, &
               'ids: itemsize of a default integer, nbytes = itemsize x grid size')
    call ok(m, m%get_value_int(IDS, disc_ids), 'get_value_int of the ids')
    call check(all(disc_ids(2:) > disc_ids(:n - 1)), 'ids ascending')
    allocate(picked(2))
    call ok(m, m%get_value_at_indices_int(IDS, picked, [1, n]), 'get_value_at_indices_int')
    call check(picked(1) == disc_ids(1) .and. picked(2) == disc_ids(n), 'ids at indices 1 and n')
    call fails(m, m%get_value_double(IDS, ages), 'use get_value_int', 'get_value_double of the ids')
    call ok(m, m%get_grid_x(grid, cx), 'get_grid_x of the discs')
    call ok(m, m%get_grid_node_count(grid, count), 'get_grid_node_count')
    call check(count == n, 'node count = grid size')
    call ok(m, m%get_grid_face_count(grid, count), 'get_grid_face_count')
    call check(count == 0, 'no faces')
    call ok(m, m%get_grid_edge_count(grid, count), 'get_grid_edge_count of the discs')
    call check(count == 0, 'no edges between discs')
    call ok(m, m%get_grid_face_edges(grid, no_faces), 'get_grid_face_edges (no faces)')
    call ok(m, m%get_grid_face_nodes(grid, no_faces), 'get_grid_face_nodes (no faces)')
    call ok(m, m%get_grid_nodes_per_face(grid, no_faces), 'get_grid_nodes_per_face (no faces)')
    call fails(m, m%get_grid_z(grid, cx), 'no z', 'get_grid_z of a rank-2 grid')
    call fails(m, m%get_grid_shape(grid, shape), 'only grid 0', 'shape of grid 1')
    call fails(m, m%get_grid_size(7, n), 'unknown grid 7', 'unknown grid')

    ! The supply reaches the run: none, no new discs; some, a new package.
    call ok(m, m%set_value_double(SUPPLY, [0d0]), 'supply 0')
    before = disc_count(m)
    call ok(m, m%update(), 'update with no supply')
    call check(disc_count(m) <= before, 'no supply: no new discs')
    call ok(m, m%set_value_double(SUPPLY, [3d0]), 'supply 3 m2/yr')
    before = disc_count(m)
    call ok(m, m%update(), 'update with supply')
    n_ids = disc_count(m)
    call check(n_ids > before, 'supply set: the next package adds discs')
    call ok(m, m%finalize(), 'finalize')
  end subroutine

end program test_sedem_bmi
