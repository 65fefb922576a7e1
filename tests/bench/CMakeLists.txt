find_package(benchmark REQUIRED)
# Benchmarks print figures; they are not tests. `cmake --build build --target bench` runs them.
add_custom_target(bench)

# DDS layer: validation, (de)serialisation and the cross-process loopback round trip.
add_executable(bench_dds bench_dds.cpp)
target_link_libraries(bench_dds PRIVATE usv_dds benchmark::benchmark usv_warnings)
target_compile_definitions(bench_dds PRIVATE USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench bench_dds)
