usv_test(test_sim SOURCES test_simulator.cpp DEPS usv_sim)
