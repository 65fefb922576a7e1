usv_test(test_config SOURCES test_schema.cpp DEPS usv_config yaml-cpp)
