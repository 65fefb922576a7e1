find_package(benchmark REQUIRED)
# Benchmarks print figures; they are not tests. `cmake --build build --target bench` runs them.
add_custom_target(bench)
