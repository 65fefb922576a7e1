find_package(ZLIB REQUIRED)
usv_library(usv_sim SOURCES effects.cpp jets.cpp contact.cpp simulator.cpp replay.cpp
            DEPS usv_model usv_config usv_core ZLIB::ZLIB)
