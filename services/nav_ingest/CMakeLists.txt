usv_executable(usv-nav-ingest SOURCES main.cpp DEPS usv_adapter)
