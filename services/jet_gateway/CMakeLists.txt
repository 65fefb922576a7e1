usv_executable(usv-jet-gateway SOURCES main.cpp DEPS usv_adapter)
