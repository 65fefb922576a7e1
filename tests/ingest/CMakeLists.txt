usv_test(test_ingest SOURCES test_position_gate.cpp test_pose_change.cpp DEPS usv_ingest)
