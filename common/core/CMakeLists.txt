add_library(usv_core INTERFACE)
target_include_directories(usv_core INTERFACE ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(usv_core INTERFACE Eigen3::Eigen)
