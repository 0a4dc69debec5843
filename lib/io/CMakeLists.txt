# sedem_io: HDF5 + XDMF run output (layout: docs/output-format.md). HDF5's C API only.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(sedem_io STATIC run_output.cpp state_file.cpp vtk_series.cpp)
target_link_libraries(sedem_io PUBLIC sedem_core)
target_include_directories(sedem_io PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(sedem_io PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(sedem_io PRIVATE ${HDF5_C_LIBRARIES})
set_target_properties(sedem_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(sedem_io PRIVATE -Wall -Wextra)
