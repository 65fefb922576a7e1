find_package(GTest REQUIRED)
include(GoogleTest)

# usv_test(NAME SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s] [RUN_SERIAL]): a GoogleTest
# binary, its cases registered with ctest one by one. RUN_SERIAL keeps ctest from running
# anything else at the same time (real-time measurements must not share the cores).
function(usv_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # "support/..."
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main usv_warnings)
  target_compile_definitions(${name} PRIVATE USV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             USV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  list(LENGTH ARG_LABELS label_count)
  if(ARG_RUN_SERIAL OR label_count GREATER 1)
    # One ctest entry for the whole binary: gtest_discover_tests cannot carry a list-valued
    # property (several labels) or RUN_SERIAL through to the discovered cases.
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
    if(ARG_RUN_SERIAL)
      set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
    endif()
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Test folders mirror the libraries and services they test; picked up automatically.
file(GLOB USV_SUBDIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
list(SORT USV_SUBDIRS)
foreach(dir ${USV_SUBDIRS})
  if(dir STREQUAL "bench" AND NOT USV_BUILD_BENCHMARKS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
