# DDS Security (Fast DDS built-in plugins) over loopback: each binary makes its own test PKI
# with deploy/security/make-test-pki.sh in the build tree and shares it (and its secured
# processes) across its cases, since security handshakes are slow; hence one ctest entry
# per binary (two labels).
usv_test(test_dds_security SOURCES test_dds_security.cpp DEPS usv_stack_test_support
         LABELS "integration;security" TIMEOUT 180)
add_dependencies(test_dds_security usv-jet-gateway)

usv_test(test_secured_stack SOURCES test_secured_stack.cpp DEPS usv_stack_test_support
         LABELS "integration;security" TIMEOUT 180)
add_dependencies(test_secured_stack usv-stack)
