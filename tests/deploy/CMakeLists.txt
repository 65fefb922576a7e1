# Deployment files: systemd units verified by systemd-analyze, the compose file by
# docker-compose config (containers are not run).
add_test(NAME systemd_units_verify
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_systemd_units.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(systemd_units_verify PROPERTIES LABELS deploy TIMEOUT 60)
add_test(NAME docker_compose_config
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docker_compose_config PROPERTIES LABELS deploy TIMEOUT 60
                                                      SKIP_RETURN_CODE 77)
