usv_executable(usv-guidance SOURCES main.cpp DEPS usv_adapter)
