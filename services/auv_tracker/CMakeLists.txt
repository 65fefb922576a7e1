usv_executable(usv-auv-tracker SOURCES main.cpp DEPS usv_adapter)
