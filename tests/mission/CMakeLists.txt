usv_test(test_mission SOURCES test_mission.cpp DEPS usv_mission)
