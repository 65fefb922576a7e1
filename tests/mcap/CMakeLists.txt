usv_test(test_mcap SOURCES test_mcap.cpp DEPS usv_mcap)

# The same files read by the reference TypeScript implementation (installed by
# deploy/setup.sh into the build tree).
find_program(NODE_EXE node)
if(NODE_EXE)
  target_compile_definitions(test_mcap PRIVATE USV_NODE_EXE="${NODE_EXE}"
      USV_REFERENCE_READER="${CMAKE_CURRENT_SOURCE_DIR}/read_with_reference.js"
      USV_NODE_PATH="${PROJECT_BINARY_DIR}/tools/node_modules")
endif()
