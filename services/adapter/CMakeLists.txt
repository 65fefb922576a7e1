# The service adapter library: what every DDS service of the stack shares (configuration,
# common options, message conversions, health at 1 Hz). Logic stays in common/.
usv_library(usv_adapter SOURCES stack_config.cpp convert.cpp service.cpp systemd_notify.cpp
            DEPS usv_dds usv_lockstep usv_ingest usv_geodesy usv_cli usv_config usv_core)
target_include_directories(usv_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Where the service parameters live when nothing else is said (--config, USV_STACK_CONFIG).
target_compile_definitions(usv_adapter PRIVATE
  USV_DEFAULT_STACK_CONFIG="${PROJECT_SOURCE_DIR}/config/services/stack.yaml")
# A recording as a sim-vs-measured log (usv-log export --simgap, usv-sim-gap --log).
usv_library(usv_simgap_export SOURCES simgap_export.cpp DEPS usv_adapter usv_mcap usv_simgap usv_geodesy)
