usv_executable(usv-log SOURCES main.cpp DEPS usv_simgap_export usv_adapter usv_omgidl usv_dds usv_cli)
