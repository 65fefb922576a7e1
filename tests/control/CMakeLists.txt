usv_test(test_control SOURCES test_laws.cpp test_allocation.cpp test_cholesky3.cpp test_predictor.cpp
         test_filters.cpp DEPS usv_control)
