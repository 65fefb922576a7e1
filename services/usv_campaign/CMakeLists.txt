usv_executable(usv-campaign SOURCES main.cpp DEPS usv_lockstep usv_report usv_cli)
