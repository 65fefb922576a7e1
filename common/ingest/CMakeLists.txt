usv_library(usv_ingest SOURCES position_gate.cpp pose_change.cpp DEPS usv_config usv_core)
