# The docs/fortran.md example and a Fortran BMI host built against an installed sedem with
# find_package.
cmake_minimum_required(VERSION 3.25)
project(sedem_fortran_consumer Fortran)
find_package(sedem 0.1 REQUIRED)
add_executable(free_fall free_fall.f90)
target_link_libraries(free_fall PRIVATE sedem::sedem_fortran)
add_executable(bmi_host bmi_host.f90)
target_link_libraries(bmi_host PRIVATE sedem::sedem_bmi_fortran)
