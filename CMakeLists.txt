cmake_minimum_required(VERSION 3.22)
project(usv_recovery VERSION 0.1.0 LANGUAGES C CXX)

# C++17 everywhere; every executable lands in build/bin (DESIGN.md section 6).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(USV_WARNINGS_AS_ERRORS "Treat warnings in the project's own code as errors" ON)
option(USV_BUILD_TESTS "Build the test suite" ON)
option(USV_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)

# Warnings apply to the project's own code only; generated DDS types get none of them.
add_library(usv_warnings INTERFACE)
target_compile_options(usv_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                               -Wcast-align -Woverloaded-virtual)
if(USV_WARNINGS_AS_ERRORS)
  target_compile_options(usv_warnings INTERFACE -Werror)
endif()

# Fuzzing build (tests/fuzz/run_fuzz.sh): clang's coverage instrumentation with ASan and UBSan
# on all code built here, so that libFuzzer sees and checks the project's code and the
# generated type support; the libFuzzer binaries themselves are in tests/fuzz.
option(USV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(USV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "USV_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

# usv_library(NAME SOURCES ... DEPS ...): a library of the project's own code under common/.
# Headers are included as "<lib>/<header>.hpp" from the common/ root.
function(usv_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/common)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE usv_warnings)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# usv_executable(NAME SOURCES ... DEPS ...): an executable; it must answer --help.
function(usv_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} usv_warnings)
  set_property(GLOBAL APPEND PROPERTY USV_EXECUTABLES ${name})
endfunction()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)

if(USV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Format check over the project's own sources (generated code lives in the build tree).
find_program(CLANG_FORMAT_EXE NAMES clang-format clang-format-14)
if(CLANG_FORMAT_EXE)
  file(GLOB_RECURSE USV_FORMAT_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/common/*.hpp ${PROJECT_SOURCE_DIR}/common/*.cpp
       ${PROJECT_SOURCE_DIR}/services/*.hpp ${PROJECT_SOURCE_DIR}/services/*.cpp
       ${PROJECT_SOURCE_DIR}/tests/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  add_custom_target(format-check
    COMMAND ${CLANG_FORMAT_EXE} --dry-run --Werror ${USV_FORMAT_SOURCES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format check" VERBATIM)
  add_custom_target(format
    COMMAND ${CLANG_FORMAT_EXE} -i ${USV_FORMAT_SOURCES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format" VERBATIM)
endif()
