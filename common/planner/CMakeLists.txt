# OMPL's package config also lists Boost's unversioned .so links, which only Boost's -dev
# packages provide; libompl itself records its Boost dependencies, so link libompl alone.
list(GET OMPL_LIBRARIES 0 USV_OMPL_LIBRARY)
usv_library(usv_planner SOURCES params.cpp geometry.cpp zones.cpp turn_radius.cpp dubins.cpp planner.cpp
            replan.cpp async_planner.cpp
            DEPS usv_config usv_core usv_model ${USV_OMPL_LIBRARY} Threads::Threads)
target_include_directories(usv_planner SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
