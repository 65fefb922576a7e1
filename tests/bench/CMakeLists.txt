find_package(benchmark REQUIRED)
# Benchmarks print figures; they are not tests. `cmake --build build --target bench` builds and
# runs every one of them.
add_custom_target(bench)

# usv_benchmark(NAME SOURCES ... DEPS ...): a Google Benchmark executable in build/bin, run by
# the `bench` target.
function(usv_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark usv_warnings)
  target_compile_definitions(${name} PRIVATE USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_custom_target(run_${name} COMMAND ${name} DEPENDS ${name} VERBATIM)
  add_dependencies(bench run_${name})
endfunction()

# Simulator steps per second (io and physics).
usv_benchmark(bench_simulator SOURCES bench_simulator.cpp DEPS usv_sim)
# DDS layer: validation, (de)serialisation and the cross-process loopback round trip.
usv_benchmark(bench_dds SOURCES bench_dds.cpp DEPS usv_dds)
# Planning time percentiles of the initial-phase planner.
usv_benchmark(bench_planner SOURCES bench_planner.cpp DEPS usv_planner usv_model)
# Sim-vs-measured workflow on a 900 s log (target <= 10 s).
usv_benchmark(bench_simgap SOURCES bench_simgap.cpp DEPS usv_simgap)
# Recorder: sustained messages per second (MCAP writer alone; DDS take -> MCAP write) and
# bytes per hour of a full stack run (runs usv-stack once; USV_BENCH_RECORDING=FILE skips it).
usv_benchmark(bench_recorder SOURCES bench_recorder.cpp DEPS usv_adapter usv_mcap usv_dds)
target_include_directories(bench_recorder PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_recorder PRIVATE USV_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_recorder usv-stack usv-recorder)
