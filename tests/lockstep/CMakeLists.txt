usv_test(test_lockstep SOURCES test_lockstep.cpp DEPS usv_lockstep LABELS campaign TIMEOUT 600)
