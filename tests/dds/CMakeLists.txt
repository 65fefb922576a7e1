find_package(tinyxml2 REQUIRED)

# In-process DDS tests (participants talk over loopback inside one test process).
usv_test(test_dds_layer
  SOURCES test_guarded_take.cpp test_qos_profiles.cpp test_clock_and_stop.cpp
          test_idl_types.cpp test_validation.cpp test_raw_samples.cpp
          test_sample_gate.cpp test_sample_loss.cpp
  DEPS usv_dds tinyxml2::tinyxml2
  LABELS dds TIMEOUT 60)

# Multi-process loopback tests: drive the usv-dds-smoke pair.
usv_test(test_dds_smoke SOURCES test_loopback_smoke.cpp DEPS usv_dds LABELS integration
         TIMEOUT 90)
add_dependencies(test_dds_smoke usv-dds-smoke)

# No generated type code may be committed (fastddsgen output lives in the build tree only).
add_test(NAME no_generated_type_code_in_git
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_generated_code.cmake)
set_tests_properties(no_generated_type_code_in_git PROPERTIES LABELS unit TIMEOUT 30)
