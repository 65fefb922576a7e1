usv_library(usv_mcap SOURCES mcap.cpp)
