usv_library(usv_config SOURCES schema.cpp DEPS yaml-cpp)
