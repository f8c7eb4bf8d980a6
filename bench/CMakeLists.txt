find_package(benchmark REQUIRED)
add_executable(geosph_bench bench_main.cpp bench_sph.cpp bench_soil.cpp bench_coupling.cpp bench_dem.cpp)
target_link_libraries(geosph_bench PRIVATE geosph_core benchmark::benchmark)
target_compile_definitions(geosph_bench PRIVATE GEOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
