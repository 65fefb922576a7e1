usv_library(usv_planner SOURCES params.cpp geometry.cpp zones.cpp DEPS usv_config usv_core)
