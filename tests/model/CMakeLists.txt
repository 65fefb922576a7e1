usv_test(test_model SOURCES test_vessel_model.cpp DEPS usv_model)
