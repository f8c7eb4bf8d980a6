# Device code: every particle kernel, explicitly instantiated for 2D and 3D.
add_library(geosph_kernels STATIC
  neighbour/cell_list.cpp
  neighbour/reorder.cpp
  sph/fluid_rates.cpp
  boundary/adami_wall.cpp
  boundary/wall_motion.cpp
  soil/soil_rates.cpp
  coupling/porosity.cpp
  coupling/interaction.cpp
  integrate/predictor_corrector.cpp
  diagnostics/step_scan.cpp
  diagnostics/probes.cpp
  dem/grain_forces.cpp
  dem/grain_integrate.cpp
  dem/grain_table.cpp
  dem/grain_probes.cpp
  dem/box_walls.cpp)
target_include_directories(geosph_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geosph_kernels PUBLIC Kokkos::kokkos geosph_options)
