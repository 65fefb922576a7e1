#pragma once
// The IDL topic types the fuzz targets cover: every type of a topic of dds/topics.hpp.
#include "usv_idl/types.hpp"

#define USV_FUZZ_CDR_TYPES(X) \
  X(NavRaw)                   \
  X(NavState)                 \
  X(AuvFix)                   \
  X(AuvState)                 \
  X(PlannedPath)              \
  X(MissionState)             \
  X(GuidanceReference)        \
  X(ThrustDemand)             \
  X(KeepAlive)                \
  X(JetStatus)                \
  X(StingerCommand)           \
  X(StingerState)             \
  X(SimTruth)                 \
  X(SimClock)                 \
  X(Health)
