# Benchmarks (Google Benchmark). Report ratios against a baseline measured in the same process.
add_executable(geometry_bench geometry_bench.cc)
target_link_libraries(geometry_bench PRIVATE ag_core_geometry benchmark::benchmark)
