# Integration tests of the process stack over loopback DDS (each test process on its own DDS
# domain). They drive the executables in build/bin.
add_library(usv_stack_test_support STATIC stack_support.cpp)
target_include_directories(usv_stack_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(usv_stack_test_support PUBLIC usv_adapter usv_mcap PRIVATE usv_warnings)
target_compile_definitions(usv_stack_test_support PUBLIC USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         USV_BINARY_DIR="${PROJECT_BINARY_DIR}")

usv_test(test_stack_sync SOURCES test_stack_sync.cpp DEPS usv_stack_test_support usv_lockstep
         LABELS integration TIMEOUT 150)
add_dependencies(test_stack_sync usv-stack)

usv_test(test_stack_faults SOURCES test_stack_faults.cpp DEPS usv_stack_test_support
         LABELS integration TIMEOUT 120)
add_dependencies(test_stack_faults usv-stack)

# Real time: takes a minute and more by design; in the default run (label slow, not long).
# It runs alone: another stack test at SCHED_FIFO on the same two cores would steal its ticks.
usv_test(test_stack_realtime SOURCES test_stack_realtime.cpp DEPS usv_stack_test_support
         LABELS "integration;slow" TIMEOUT 150 RUN_SERIAL)
add_dependencies(test_stack_realtime usv-stack)

usv_test(test_jet_gateway SOURCES test_jet_gateway.cpp DEPS usv_stack_test_support
         LABELS integration TIMEOUT 60)
add_dependencies(test_jet_gateway usv-jet-gateway)

usv_test(test_convert SOURCES test_convert.cpp DEPS usv_adapter)

# Bad input at every reader of every service (each service alone, on the wall clock).
usv_test(test_bad_input SOURCES test_bad_input.cpp DEPS usv_stack_test_support
         LABELS integration TIMEOUT 90)
add_dependencies(test_bad_input usv-nav-ingest usv-auv-tracker usv-controller usv-guidance
                 usv-planner usv-jet-gateway usv-simulator usv-recorder)

# Fault injection mid-recovery (kill -9, SIGSTOP, the heartbeat trap), service by service.
# Default run: a representative service per fault kind; the full matrix of the eight services
# (about 15 min) under label long. Each prints its table.
usv_test(test_stack_fault_matrix SOURCES test_stack_fault_matrix.cpp fault_analysis.cpp
         DEPS usv_stack_test_support LABELS "integration;faults" TIMEOUT 600 RUN_SERIAL)
add_dependencies(test_stack_fault_matrix usv-stack)
add_test(NAME test_stack_fault_matrix_full COMMAND test_stack_fault_matrix
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_stack_fault_matrix_full PROPERTIES LABELS "long;faults" TIMEOUT 3600
                     RUN_SERIAL TRUE ENVIRONMENT "USV_FAULT_MATRIX=full")

# Startup with an upstream missing: each service alone, and the stack without one chain service.
usv_test(test_stack_startup_missing SOURCES test_stack_startup_missing.cpp
         DEPS usv_stack_test_support LABELS "integration;faults" TIMEOUT 400 RUN_SERIAL)
add_dependencies(test_stack_startup_missing usv-stack)

# A lossy link (10 % loss, 20 +- 20 ms): recovery rate next to the clean one. Two seeds in the
# default run; 50 under label long (USV_LOSSY_RUNS=50, about 40 min).
usv_test(test_stack_lossy_link SOURCES test_stack_lossy_link.cpp DEPS usv_stack_test_support
         LABELS "integration;faults" TIMEOUT 900 RUN_SERIAL)
add_dependencies(test_stack_lossy_link usv-stack)
add_test(NAME test_stack_lossy_link_50 COMMAND test_stack_lossy_link
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_stack_lossy_link_50 PROPERTIES LABELS "long;faults" TIMEOUT 10800
                     RUN_SERIAL TRUE ENVIRONMENT "USV_LOSSY_RUNS=50")

# The systemd notification client (READY, STOPPING, watchdog pings) against a socket the test
# creates, and usv-jet-gateway under it: no pings while the fault-injection trap holds it.
usv_test(test_systemd_notify SOURCES test_systemd_notify.cpp DEPS usv_stack_test_support
         LABELS integration TIMEOUT 60)
add_dependencies(test_systemd_notify usv-jet-gateway)
