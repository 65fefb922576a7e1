usv_executable(usv-replay SOURCES main.cpp DEPS usv_sim usv_cli usv_config)
