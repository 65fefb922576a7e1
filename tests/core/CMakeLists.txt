usv_test(test_core SOURCES test_angles.cpp test_random.cpp test_args.cpp DEPS usv_core usv_cli)
