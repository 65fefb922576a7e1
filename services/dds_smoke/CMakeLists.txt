usv_executable(usv-dds-smoke SOURCES main.cpp DEPS usv_dds usv_cli)
