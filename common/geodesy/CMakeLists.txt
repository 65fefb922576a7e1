usv_library(usv_geodesy SOURCES geodesy.cpp DEPS usv_config usv_model ${GeographicLib_LIBRARIES})
target_include_directories(usv_geodesy SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
