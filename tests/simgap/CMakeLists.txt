usv_test(test_simgap SOURCES test_simgap.cpp DEPS usv_simgap)
usv_test(test_simgap_samples SOURCES test_samples.cpp DEPS usv_simgap usv_sim TIMEOUT 120)
add_dependencies(test_simgap_samples usv-sim-gap)
usv_test(test_simgap_blind SOURCES test_blind.cpp DEPS usv_simgap usv_sim TIMEOUT 120)
# The larger blind campaign with the confusion matrix: `ctest -L long -R BlindCampaign -V`.
usv_test(test_simgap_blind_campaign SOURCES blind_campaign.cpp DEPS usv_simgap usv_sim LABELS long
         TIMEOUT 3600)
