usv_executable(usv-stack SOURCES main.cpp DEPS usv_adapter)
# The stack starts the services from its own folder: build them with it.
add_dependencies(usv-stack usv-nav-ingest usv-auv-tracker usv-planner usv-guidance usv-controller
                 usv-jet-gateway usv-simulator usv-recorder)
