cmake_minimum_required(VERSION 3.25)
project(sedem VERSION 0.1.0 LANGUAGES C CXX)

# sedem: a 2D discrete element library for sediment mechanics, behind a stable C ABI.
set(SEDEM_SOVERSION 1)  # = SEDEM_ABI_VERSION in include/sedem/sedem.h

option(SEDEM_BUILD_TESTS "Build the test suites" ON)
option(SEDEM_BUILD_EXAMPLES "Build the example programs" ON)
option(SEDEM_BUILD_BENCH "Build the benchmarks" ON)
# The pair and disc loops gain ~1.6x from the host's vector units and FMA (measured on Exp 1).
# Turn off for a binary that must run on other CPUs; results then differ in the last bits.
option(SEDEM_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
# Effects whose stepping loops are compiled in (bit mask of sedem_effect, default all). Only the
# effects benchmark (bench/perf.py) builds with less, to show that an effect compiled in but off
# costs nothing against the same loop with it compiled out.
set(SEDEM_COMPILED_EFFECTS all CACHE STRING "Bit mask of the effects compiled into the stepper, or all")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(SEDEM_NATIVE)
  add_compile_options(-march=native)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

include(GNUInstallDirs)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# The C++ core: internal, linked into the shared library and into the C++ tests.
# The stepping loop (lib/core/stepper.hpp), one unit per compiled effect combination: compiled
# together in one unit, GCC compiled the same combination's loop differently from a build that
# has only it (0.7% more instructions in Scene A, as if a unit-wide growth limit were reached).
set(SEDEM_STEPPER_SOURCES lib/core/stepper_table.cpp)
file(STRINGS lib/physics/effects.hpp _sedem_count_line REGEX "constexpr std::uint32_t count = [0-9]+")
string(REGEX MATCH "count = ([0-9]+)" _sedem_count_match "${_sedem_count_line}")
set(_sedem_effect_count ${CMAKE_MATCH_1})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS lib/physics/effects.hpp)
math(EXPR _sedem_last_mask "(1 << ${_sedem_effect_count}) - 1")
if(SEDEM_COMPILED_EFFECTS STREQUAL "all")
  set(_sedem_compiled ${_sedem_last_mask})
else()
  set(_sedem_compiled ${SEDEM_COMPILED_EFFECTS})
endif()
foreach(mask RANGE 0 ${_sedem_last_mask})
  math(EXPR _outside "${mask} & ~${_sedem_compiled}")
  if(_outside EQUAL 0)
    set(SEDEM_EFFECT_MASK ${mask})
    configure_file(lib/core/stepper_effects.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/stepper/stepper_effects_${mask}.cpp @ONLY)
    list(APPEND SEDEM_STEPPER_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/stepper/stepper_effects_${mask}.cpp)
  endif()
endforeach()
add_library(sedem_core STATIC
  lib/core/simulation.cpp
  ${SEDEM_STEPPER_SOURCES}
  lib/deposition/planner.cpp
  lib/deposition/packages.cpp)
target_include_directories(sedem_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lib>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sedem_core PUBLIC OpenMP::OpenMP_CXX)
# No code reads errno after a math call (sqrt is then one instruction, not a call check) or the
# floating-point exception flags (so branch-free selects over a division may vectorise).
target_compile_options(sedem_core PRIVATE -Wall -Wextra -Wno-unknown-pragmas -fno-math-errno -fno-trapping-math)
# The stepping loop fuses a multiply and an add only where its code says so (mul_add,
# core/fp_mode.hpp). GCC's default (-ffp-contract=fast) fuses wherever it chooses, separately in
# each inlined copy of a loop, and its choices moved with unrelated changes around them: a pass
# that ends a run and one that goes on (two copies of the pair loop and the end of step) then
# rounded differently, and a run of n steps no longer equalled n runs of one step.
set_source_files_properties(${SEDEM_STEPPER_SOURCES} PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# On a CPU with AVX-512, 512-bit vectors in the force pass: Scene A 7-9% faster than GCC's default
# 256-bit choice once the pass was bound by its vectorised pair loop (docs/performance.md). It only
# states a preference: without AVX-512 it changes nothing.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mprefer-vector-width=512 SEDEM_HAS_PREFER_VECTOR_WIDTH)
if(SEDEM_NATIVE AND SEDEM_HAS_PREFER_VECTOR_WIDTH)
  target_compile_options(sedem_core PRIVATE -mprefer-vector-width=512)
endif()
# On AMD Zen, 8-wide gathers as scalar loads: GCC 12 knows no Zen 4 and tunes it as Zen 3, whose
# tuning emulates 2- and 4-wide gathers but leaves 8-wide ones (8 doubles with AVX-512; on Zen 3
# only the guard's check has some, of 32-bit values) to the hardware; on Zen 4 those made Scene A
# 22.3 ns per particle-step against 17.1 emulated (docs/performance.md). Later GCCs name the
# switch use_gather_8parts.
if(SEDEM_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE SEDEM_NATIVE_TARGET ERROR_QUIET)
  if(SEDEM_NATIVE_TARGET MATCHES "-mtune=[ \t]+znver")
    # The first switch this compiler accepts (the newer name first).
    foreach(ctrl use_gather_8parts use_gather)
      check_cxx_compiler_flag(-mtune-ctrl=^${ctrl} SEDEM_HAS_TUNE_CTRL_${ctrl})
      if(SEDEM_HAS_TUNE_CTRL_${ctrl})
        target_compile_options(sedem_core PRIVATE -mtune-ctrl=^${ctrl})
        break()
      endif()
    endforeach()
  endif()
endif()
target_compile_definitions(sedem_core PRIVATE SEDEM_COMPILED_EFFECTS=${_sedem_compiled})

# The installed shared library: only sedem_* symbols are exported (visibility + version script).
add_library(sedem SHARED lib/capi/capi.cpp)
target_link_libraries(sedem PRIVATE sedem_core sedem_delta sedem_scene sedem_analysis)
target_include_directories(sedem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sedem PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${SEDEM_SOVERSION})
target_link_options(sedem PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/lib/capi/sedem.map"
                                  "LINKER:--no-undefined")
set_property(TARGET sedem APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/capi/sedem.map)
add_library(sedem::sedem ALIAS sedem)

# The CSDMS BMI 2.0 face in C (include/sedem/bmi_sedem.h): a client of libsedem's C API only, in its
# own library so a host loads it by the names BMI frameworks expect (register_bmi_sedem).
add_library(sedem_bmi SHARED lib/bmi/bmi_sedem.cpp)
target_link_libraries(sedem_bmi PUBLIC sedem)
target_compile_options(sedem_bmi PRIVATE -Wall -Wextra)
# Installed next to libsedem: it finds it there wherever the prefix is, under any linker default
# (Debian links with --as-needed, so a consumer's own rpath does not reach libsedem's).
set_target_properties(sedem_bmi PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${SEDEM_SOVERSION}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON INSTALL_RPATH "$ORIGIN")
target_link_options(sedem_bmi PRIVATE "LINKER:--no-undefined")
add_library(sedem::sedem_bmi ALIAS sedem_bmi)

# Delta-growth layers (issue 3): scene files and run output, each its own static library.
add_subdirectory(lib/scene)
add_subdirectory(lib/io)
add_subdirectory(lib/delta)
# Analysis (issue 4): strain between states, surface profiles, front metrics; pure functions on arrays.
add_subdirectory(lib/analysis)
add_subdirectory(tools/cli)

# Install: library, header, CMake package, pkg-config file.
install(TARGETS sedem sedem_bmi EXPORT sedemTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/sedem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT sedemTargets NAMESPACE sedem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sedem)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/sedemConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sedemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sedem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sedemConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sedemConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sedemConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sedem)
# Relocatable: the prefix is found from the .pc file's own place.
file(RELATIVE_PATH SEDEM_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(cmake/sedem.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sedem.pc @ONLY)
configure_file(cmake/sedem-bmi.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sedem-bmi.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sedem.pc ${CMAKE_CURRENT_BINARY_DIR}/sedem-bmi.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Language bindings (issue 5): Python (SWIG + numpy, bindings/python) and Fortran 2008
# (bindings/fortran), each on by default when its tools are found (bindings/find_tools.cmake).
include(bindings/find_tools.cmake)
option(SEDEM_BUILD_PYTHON "Build the Python bindings (SWIG, numpy)" ${SEDEM_PYTHON_TOOLS_FOUND})
option(SEDEM_BUILD_FORTRAN "Build the Fortran 2008 bindings (libsedem_fortran, sedem.mod)"
       ${SEDEM_FORTRAN_TOOLS_FOUND})
if(SEDEM_BUILD_FORTRAN)
  enable_language(Fortran)
endif()
if(SEDEM_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
if(SEDEM_BUILD_FORTRAN)
  add_subdirectory(bindings/fortran)
endif()

if(SEDEM_BUILD_TESTS)
  enable_testing()
endif()
if(SEDEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SEDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SEDEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
