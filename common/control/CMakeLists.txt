usv_library(usv_control SOURCES preset.cpp laws.cpp allocation.cpp predictor.cpp controller.cpp gateway.cpp
            nav_filter.cpp
            DEPS usv_model usv_guidance usv_config usv_core)
