# Case parsing: host only, the one library that sees toml++ (nvcc cannot parse it). It does not
# link Kokkos, and a CUDA build hands its files to the host compiler.
add_library(geosph_case STATIC
  case/expression.cpp
  case/section.cpp
  case/case.cpp
  case/dem_case.cpp)
target_include_directories(geosph_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geosph_case PUBLIC geosph_options PRIVATE tomlplusplus::tomlplusplus)
# Kokkos's nvcc_wrapper compiles every .cpp as CUDA (-x cu) unless told this one is host code.
if(CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper$")
  target_compile_options(geosph_case PRIVATE --host-only)
endif()

# Host side: geometry, the stepper, I/O. The CLI is a thin layer on geosph_core.
add_library(geosph_core STATIC
  geometry/fill.cpp
  io/text_files.cpp
  io/snapshot.cpp
  sim/system.cpp
  sim/sph_tables.cpp
  sim/grain_tables.cpp
  sim/initial_state.cpp
  sim/neighbours.cpp
  sim/step.cpp
  sim/state_checks.cpp
  sim/state_io.cpp
  sim/system_probes.cpp
  dem/contact_table.cpp
  dem/packing.cpp
  sim/run.cpp
  sim/soil_report.cpp
  sim/sweep.cpp
  sim/convergence.cpp)
target_include_directories(geosph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
# sweep.cpp finds its plot script in the source tree (tools/plot_sweep.py)
target_compile_definitions(geosph_core PRIVATE GEOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(geosph_core PUBLIC geosph_case geosph_kernels ${HDF5_C_LIBRARIES})

add_executable(geosph cli/main.cpp)
target_link_libraries(geosph PRIVATE geosph_core)
add_executable(snapshot_drift cli/snapshot_drift.cpp)  # two runs of a case compared (GPU vs CPU)
target_link_libraries(snapshot_drift PRIVATE geosph_core)
