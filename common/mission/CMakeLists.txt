usv_library(usv_mission SOURCES phase.cpp auv_tracker.cpp guidance_mission.cpp
            DEPS usv_control usv_guidance usv_model usv_config usv_core)
