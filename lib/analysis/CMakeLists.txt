# sedem_analysis: incremental strain between two particle states, surface profiles, delta-front
# metrics and brink trajectories (docs/analysis.md). Pure functions on arrays: it needs only the
# error type of lib/core (a header) and the status codes of sedem.h, not the simulator, scene or
# delta layers.
add_library(sedem_analysis STATIC strain.cpp surface.cpp front.cpp failure.cpp)
target_include_directories(sedem_analysis PUBLIC
  ${PROJECT_SOURCE_DIR}/lib
  ${PROJECT_SOURCE_DIR}/include)
set_target_properties(sedem_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(sedem_analysis PRIVATE -Wall -Wextra)
