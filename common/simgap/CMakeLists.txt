find_package(ZLIB REQUIRED)
usv_library(usv_simgap
  SOURCES log.cpp effects.cpp replay.cpp fit.cpp identify.cpp analysis.cpp output.cpp generator.cpp base_fit.cpp waves.cpp
  DEPS usv_sim usv_model usv_config usv_core Eigen3::Eigen ZLIB::ZLIB)
