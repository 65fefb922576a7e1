usv_test(test_guidance SOURCES test_guidance.cpp DEPS usv_guidance)
