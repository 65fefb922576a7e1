find_package(benchmark REQUIRED)
# Benchmarks print figures; they are not tests. `cmake --build build --target bench` runs them.
add_custom_target(bench)

# Simulator steps per second (io and physics): bench_simulator.
add_executable(bench_simulator bench_simulator.cpp)
target_link_libraries(bench_simulator PRIVATE usv_sim benchmark::benchmark usv_warnings)
target_compile_definitions(bench_simulator PRIVATE USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(run_bench_simulator COMMAND bench_simulator DEPENDS bench_simulator VERBATIM)
add_dependencies(bench run_bench_simulator)

# Sim-vs-measured workflow on a 900 s log (issue 8: <= 10 s): bench_simgap.
add_executable(bench_simgap bench_simgap.cpp)
target_link_libraries(bench_simgap PRIVATE usv_simgap benchmark::benchmark usv_warnings)
target_compile_definitions(bench_simgap PRIVATE USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(run_bench_simgap COMMAND bench_simgap DEPENDS bench_simgap VERBATIM)
add_dependencies(bench run_bench_simgap)
