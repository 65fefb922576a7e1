# Fuzz targets: CDR deserialisation + validation of every IDL topic type (fuzz_cdr.cpp, the
# type from USV_FUZZ_TYPE) and the YAML config loader with the real schemas (fuzz_config.cpp).
# The same entry points are built two ways:
#  - always (g++ or clang): with replay_main.cpp, a driver that runs the committed corpus
#    (tests/fuzz/corpus) plus deterministic truncations and byte overwrites; ctest runs it
#    per type (label unit), so every build checks the corpus and the regression inputs.
#  - with -DUSV_FUZZ=ON and clang++ (see run_fuzz.sh): libFuzzer binaries with ASan and
#    UBSan; target `fuzz` builds them, ctest runs each for 1 s (label fuzz), target
#    `fuzz_long` runs at least 10^6 executions of each.
set(USV_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(USV_FUZZ_TYPES NavRaw NavState AuvFix AuvState PlannedPath MissionState GuidanceReference
                   ThrustDemand KeepAlive JetStatus StingerCommand StingerState SimTruth SimClock
                   Health)

function(usv_fuzz_entry name source deps)
  add_executable(${name} ${source} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${deps} usv_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
endfunction()

usv_fuzz_entry(usv_fuzz_cdr_replay fuzz_cdr.cpp usv_dds replay_main.cpp)
usv_fuzz_entry(usv_fuzz_config_replay fuzz_config.cpp usv_adapter replay_main.cpp)
usv_fuzz_entry(usv_fuzz_make_seeds make_seeds.cpp usv_idl)

foreach(type ${USV_FUZZ_TYPES})
  add_test(NAME fuzz_corpus_${type}
           COMMAND usv_fuzz_cdr_replay --mutate ${USV_FUZZ_CORPUS}/cdr/${type})
  set_tests_properties(fuzz_corpus_${type} PROPERTIES ENVIRONMENT USV_FUZZ_TYPE=${type}
                                                      LABELS unit TIMEOUT 60)
endforeach()
# The committed config corpus with mutations, and every config file of the tree as is.
add_test(NAME fuzz_corpus_config
         COMMAND usv_fuzz_config_replay --mutate ${USV_FUZZ_CORPUS}/config)
add_test(NAME fuzz_corpus_config_tree COMMAND usv_fuzz_config_replay ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(fuzz_corpus_config fuzz_corpus_config_tree PROPERTIES LABELS unit
                                                                           TIMEOUT 120)

if(USV_FUZZ)
  usv_fuzz_entry(usv_fuzz_cdr fuzz_cdr.cpp usv_dds)
  usv_fuzz_entry(usv_fuzz_config fuzz_config.cpp usv_adapter)
  target_link_options(usv_fuzz_cdr PRIVATE -fsanitize=fuzzer)
  target_link_options(usv_fuzz_config PRIVATE -fsanitize=fuzzer)
  add_custom_target(fuzz DEPENDS usv_fuzz_cdr usv_fuzz_config)
  set(USV_FUZZ_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh)
  set(USV_FUZZ_WORK ${PROJECT_BINARY_DIR}/fuzz)
  foreach(type ${USV_FUZZ_TYPES} config)
    add_test(NAME fuzz_short_${type}
             COMMAND ${USV_FUZZ_SCRIPT} --bin ${PROJECT_BINARY_DIR}/tests --work ${USV_FUZZ_WORK}
                     --seconds 1 ${type})
    set_tests_properties(fuzz_short_${type} PROPERTIES LABELS fuzz TIMEOUT 60)
  endforeach()
  add_custom_target(fuzz_long
    COMMAND ${USV_FUZZ_SCRIPT} --bin ${PROJECT_BINARY_DIR}/tests --work ${USV_FUZZ_WORK}
            --runs 1000000 ${USV_FUZZ_TYPES} config
    DEPENDS usv_fuzz_cdr usv_fuzz_config USES_TERMINAL
    COMMENT "libFuzzer: 10^6 executions per target")
endif()
