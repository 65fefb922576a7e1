usv_test(test_core SOURCES test_angles.cpp test_random.cpp test_args.cpp test_statistics.cpp
                   test_input_pairing.cpp test_cpu_latency.cpp DEPS usv_core usv_cli)
