usv_executable(usv-sim-gap SOURCES main.cpp report.cpp DEPS usv_simgap usv_simgap_export usv_cli usv_config)
