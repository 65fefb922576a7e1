usv_test(test_geodesy SOURCES test_geodesy.cpp DEPS usv_geodesy)
