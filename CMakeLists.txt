cmake_minimum_required(VERSION 3.16)
project(GeoSPH VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(GEOSPH_REAL "double" CACHE STRING "Floating-point type of all particle fields: double or float")
set_property(CACHE GEOSPH_REAL PROPERTY STRINGS double float)
option(GEOSPH_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
option(GEOSPH_ALLOW_SERIAL "Accept a Kokkos with only the Serial backend" OFF)
option(GEOSPH_BUILD_TESTS "Build the test suite" ON)
option(GEOSPH_BUILD_BENCH "Build the Google Benchmarks" ON)
option(GEOSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEOSPH_CHECK_PASSES "Check every pass of the step against its declared write set (slow: debug)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GeoSPHKokkos)
include(GeoSPHWarnings)

find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)

# Options every GeoSPH target shares (applied per target, never directory-wide).
add_library(geosph_options INTERFACE)
if(GEOSPH_REAL STREQUAL "float")
  target_compile_definitions(geosph_options INTERFACE GEOSPH_REAL_FLOAT=1)
elseif(NOT GEOSPH_REAL STREQUAL "double")
  message(FATAL_ERROR "GEOSPH_REAL must be double or float, not '${GEOSPH_REAL}'")
endif()
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/geosph_version.hpp @ONLY)
target_include_directories(geosph_options INTERFACE ${PROJECT_BINARY_DIR}/generated)
if(GEOSPH_NATIVE)
  target_compile_options(geosph_options INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()
if(GEOSPH_CHECK_PASSES)
  target_compile_definitions(geosph_options INTERFACE GEOSPH_CHECK_PASSES=1)
endif()
if(GEOSPH_SANITIZE)
  target_compile_options(geosph_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(geosph_options INTERFACE -fsanitize=address,undefined)
endif()
# sqrt without errno bookkeeping: same results, a branch less in every pair loop.
target_compile_options(geosph_options INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
geosph_warnings(geosph_options)
message(STATUS "GeoSPH ${PROJECT_VERSION}: precision ${GEOSPH_REAL}, native ${GEOSPH_NATIVE}")

add_subdirectory(kernels)
add_subdirectory(src)
if(GEOSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GEOSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# `cmake --install build/openmp --prefix DIR`: the binary and the drift tool in bin/, the
# post-processing tools and the shipped cases (with their reference data) in share/geosph/.
include(GNUInstallDirs)
install(TARGETS geosph snapshot_drift RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/geosph/tools
        USE_SOURCE_PERMISSIONS PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/geosph/cases)
