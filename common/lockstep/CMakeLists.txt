usv_library(usv_lockstep SOURCES scenario.cpp initial.cpp runner.cpp campaign.cpp json.cpp
            DEPS usv_sim usv_planner usv_mission usv_control usv_guidance usv_model usv_config
                 usv_core yaml-cpp Threads::Threads)
