# Soak of the process stack (synchronous simulation, the soak scenario's mission that keeps
# retrying): memory, file descriptors and shared-memory segments of every process.
# test_soak: the short version (USV_SOAK_SIM_S unset: 420 s simulated, well under a minute),
# in the default run. test_soak_2h (label long) and the custom target `soak`: 7300 s
# simulated, about 10-15 minutes on two cores.
usv_test(test_soak SOURCES test_soak.cpp DEPS usv_stack_test_support LABELS "integration;soak"
         TIMEOUT 240)
add_dependencies(test_soak usv-stack)

add_test(NAME test_soak_2h COMMAND ${CMAKE_COMMAND} -E env USV_SOAK_SIM_S=7300
                                   $<TARGET_FILE:test_soak>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_soak_2h PROPERTIES LABELS "long;soak" TIMEOUT 5400 RUN_SERIAL TRUE)

add_custom_target(soak
  COMMAND ${CMAKE_COMMAND} -E env USV_SOAK_SIM_S=7300 $<TARGET_FILE:test_soak>
  DEPENDS test_soak usv-stack
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Soak: 2 h of simulated time through the process stack (synchronous)"
  USES_TERMINAL)
