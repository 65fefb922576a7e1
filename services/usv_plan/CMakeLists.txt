usv_executable(usv-plan SOURCES main.cpp DEPS usv_planner usv_cli usv_model)
