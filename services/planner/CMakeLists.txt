usv_executable(usv-planner SOURCES main.cpp DEPS usv_adapter)
