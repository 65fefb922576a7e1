usv_library(usv_guidance SOURCES guidance.cpp DEPS usv_core usv_config)
