usv_executable(usv-controller SOURCES main.cpp DEPS usv_adapter)
