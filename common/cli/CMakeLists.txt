usv_library(usv_cli SOURCES args.cpp)
