usv_library(usv_model SOURCES vessel_model.cpp DEPS usv_config usv_core Eigen3::Eigen)
