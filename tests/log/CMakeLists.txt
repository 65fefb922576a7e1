# Recordings and the log tools: the recorder killed mid-mission, the sim-gap export replayed
# (one calm stack run shared by both), and usv-log's commands.
# Two labels make it one ctest entry, so its cases share the one stack run.
usv_test(test_recording_stack SOURCES test_recording_stack.cpp
         DEPS usv_stack_test_support usv_sim LABELS "integration;recording" TIMEOUT 120)
add_dependencies(test_recording_stack usv-stack usv-recorder usv-log usv-replay usv-sim-gap)

# usv-log info/export/errors on a recording written by the test, and play onto DDS.
usv_test(test_usv_log SOURCES test_usv_log.cpp DEPS usv_stack_test_support LABELS integration
         TIMEOUT 60)
add_dependencies(test_usv_log usv-log)

# The recording -> sim-gap conversion, tick by tick.
usv_test(test_simgap_export SOURCES test_simgap_export.cpp DEPS usv_simgap_export)
