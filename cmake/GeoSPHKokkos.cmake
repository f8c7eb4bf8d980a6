# Find the Kokkos the user (or scripts/bootstrap) points at with Kokkos_ROOT, report it, and refuse
# a Serial-only build unless GEOSPH_ALLOW_SERIAL is set: GeoSPH is meant to run in parallel.
find_package(Kokkos REQUIRED)
set(_geosph_parallel "")
foreach(_dev IN ITEMS OPENMP CUDA HIP SYCL THREADS)
  if(_dev IN_LIST Kokkos_DEVICES)
    list(APPEND _geosph_parallel ${_dev})
  endif()
endforeach()
message(STATUS "Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}; backends: ${Kokkos_DEVICES}")
if(NOT _geosph_parallel AND NOT GEOSPH_ALLOW_SERIAL)
  message(FATAL_ERROR
    "This Kokkos (${Kokkos_DIR}) has no parallel backend (only: ${Kokkos_DEVICES}). "
    "Point Kokkos_ROOT at a Kokkos built with OpenMP, CUDA or HIP (scripts/bootstrap builds one), "
    "or pass -DGEOSPH_ALLOW_SERIAL=ON to accept a serial build.")
endif()
