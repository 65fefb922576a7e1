usv_test(test_planner SOURCES test_zones.cpp DEPS usv_planner)
