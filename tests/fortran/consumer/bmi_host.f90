! A Fortran BMI host outside the sedem tree: the installed modules bmif_2_0 and sedem_bmi only.
! Runs the scene given as the first argument through one update.
program bmi_host
  use bmif_2_0
  use sedem_bmi
  implicit none
  type(bmi_sedem) :: model
  character(len=1024) :: scene
  double precision :: t
  call get_command_argument(1, scene)
  if (model%initialize(trim(scene)) /= BMI_SUCCESS) then
    print '(a)', model%last_error()
    error stop 1
  end if
  if (model%update() /= BMI_SUCCESS) error stop 2
  if (model%get_current_time(t) /= BMI_SUCCESS) error stop 3
  if (.not. (t > 0d0)) error stop 4
  if (model%finalize() /= BMI_SUCCESS) error stop 5
  print '(a, g0)', 'fortran bmi host ok: t = ', t
end program bmi_host
