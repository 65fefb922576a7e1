usv_test(test_mcap SOURCES test_mcap.cpp DEPS usv_mcap)
