usv_executable(usv-recorder SOURCES main.cpp DEPS usv_adapter usv_mcap)
