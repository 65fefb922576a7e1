usv_test(test_planner SOURCES test_zones.cpp test_turn_radius.cpp test_planner.cpp
         DEPS usv_planner)
