# The DDS layer: the only library of common/ that touches DDS (DESIGN.md section 3).
usv_library(usv_dds
  SOURCES participant.cpp guarded_type.cpp stop_signal.cpp clock.cpp raw_type.cpp
          validation.cpp sample_gate.cpp domain.cpp topics.cpp health.cpp security.cpp
          lossy_link.cpp
  DEPS usv_idl usv_core fastrtps fastcdr Threads::Threads)
# Where the QoS profiles live when nothing else is said (--qos, USV_QOS_FILE).
target_compile_definitions(usv_dds PRIVATE
  USV_DEFAULT_QOS_FILE="${PROJECT_SOURCE_DIR}/config/qos/usv_qos.xml")
