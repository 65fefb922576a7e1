usv_test(test_sim SOURCES test_simulator.cpp test_effects.cpp test_contact.cpp DEPS usv_sim)
usv_test(test_replay SOURCES test_replay.cpp DEPS usv_sim)
add_dependencies(test_replay usv-replay)
