# Benchmarks (Google Benchmark). Report ratios against a baseline measured in the same process.
add_executable(geometry_bench geometry_bench.cc)
target_link_libraries(geometry_bench PRIVATE ag_core_geometry benchmark::benchmark)
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE ag_core_sim benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE AG_RESOURCE_DIR="${AG_RESOURCE_DIR}")
add_executable(zdf_line_probe zdf_line_probe.cc)
target_link_libraries(zdf_line_probe PRIVATE ag_core_sim ag_core_vision)
target_compile_definitions(zdf_line_probe PRIVATE AG_RESOURCE_DIR="${AG_RESOURCE_DIR}")
