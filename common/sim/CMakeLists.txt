usv_library(usv_sim SOURCES effects.cpp jets.cpp contact.cpp simulator.cpp
            DEPS usv_model usv_config usv_core)
