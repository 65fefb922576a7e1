usv_executable(usv-simulator SOURCES main.cpp DEPS usv_adapter)
