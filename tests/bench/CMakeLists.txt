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

# Lockstep missions per second of the normal scenario on one and two threads.
usv_benchmark(bench_lockstep SOURCES bench_lockstep.cpp DEPS usv_lockstep)

# Sensor-to-actuator latency through the real processes over DDS (a whole-process run, not a
# Google Benchmark): run by bench-table, and for an hour at 10 Hz under load by
# bench-latency-long.
add_executable(bench_chain_latency bench_chain_latency.cpp)
target_link_libraries(bench_chain_latency PRIVATE usv_adapter usv_sim usv_geodesy usv_cli
                                                  usv_warnings)
target_compile_definitions(bench_chain_latency PRIVATE USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_chain_latency PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
# The machine's floor under that latency: the same number of cross-process wake-ups, no DDS.
add_executable(bench_wake_floor bench_wake_floor.cpp)
target_link_libraries(bench_wake_floor PRIVATE usv_core usv_cli Threads::Threads usv_warnings)
set(USV_BENCH_SERVICES usv-nav-ingest usv-auv-tracker usv-planner usv-guidance usv-controller
                       usv-jet-gateway usv-simulator usv-recorder usv-stack usv-campaign)

# One table of every figure (tests/bench/run_table.py): `cmake --build build --target
# bench-table`. It builds what it runs; it uses stress-ng for the loaded figures and valgrind
# (callgrind) for the lockstep instruction count.
add_custom_target(bench-table
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_table.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
  DEPENDS bench_simulator bench_lockstep bench_chain_latency bench_wake_floor bench_planner
          bench_simgap
          bench_recorder
          ${USV_BENCH_SERVICES}
  USES_TERMINAL VERBATIM)
# The long one: one hour at the real 10 Hz with a CPU hog on every core, zero misses wanted.
add_custom_target(bench-latency-long
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_table.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          --long-latency
  DEPENDS bench_chain_latency ${USV_BENCH_SERVICES}
  USES_TERMINAL VERBATIM)
