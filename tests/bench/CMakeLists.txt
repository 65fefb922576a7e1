find_package(benchmark REQUIRED)
# Benchmarks print figures; they are not tests. `cmake --build build --target bench` runs them.
add_custom_target(bench)

add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE usv_planner usv_model benchmark::benchmark usv_warnings)
add_dependencies(bench bench_planner)
