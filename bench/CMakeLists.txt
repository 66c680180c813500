# Speed benchmarks (Google Benchmark); figures are reported in docs/performance.md.
add_executable(bench_flight bench_flight.cpp)
target_link_libraries(bench_flight PRIVATE loft_core benchmark::benchmark)
loft_optimize_at_link(bench_flight)
target_compile_definitions(bench_flight PRIVATE LOFT_RESOURCES_DIR="${LOFT_RESOURCES_DIR}")
