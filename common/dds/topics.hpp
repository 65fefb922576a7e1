#pragma once
// Every topic of the stack (DESIGN.md section 2): its name, its message type and its QoS
// class. A TopicSpec<T> ties the name to the type at compile time, so a topic can never be
// opened with the wrong type. To add a topic: see common/dds/README.md.
#include <string>
#include <vector>

#include "usv_idl/types.hpp"

namespace usv::dds {

/// Which pair of profiles of config/qos/usv_qos.xml a topic uses.
enum class QosClass {
  kControl,  ///< 10 Hz control topics: keep-last 1, deadline, liveliness
  kEvent,    ///< events: reliable, transient-local
  kHealth,   ///< health: keyed by service, reliable, transient-local, 3 s deadline
  kClock,    ///< sim/clock
};

/// Profile names of a QoS class in config/qos/usv_qos.xml.
const char* writer_profile(QosClass qos);
const char* reader_profile(QosClass qos);
/// The recorder's reliable deep reader for a class (transient-local for events and health).
const char* recorder_reader_profile(QosClass qos);

template <class T>
struct TopicSpec {
  const char* name;
  QosClass qos;
};

namespace topics {
inline constexpr TopicSpec<msg::NavRaw> kNavRaw{"sim/nav_raw", QosClass::kControl};
inline constexpr TopicSpec<msg::NavState> kNavState{"nav/state", QosClass::kControl};
inline constexpr TopicSpec<msg::AuvFix> kAuvFix{"sim/auv_fix", QosClass::kEvent};
inline constexpr TopicSpec<msg::AuvState> kAuvState{"auv/state", QosClass::kControl};
inline constexpr TopicSpec<msg::PlannedPath> kPlanPath{"plan/path", QosClass::kEvent};
inline constexpr TopicSpec<msg::MissionState> kMissionState{"mission/state", QosClass::kEvent};
inline constexpr TopicSpec<msg::GuidanceReference> kGuidanceReference{"guidance/reference",
                                                                      QosClass::kControl};
inline constexpr TopicSpec<msg::ThrustDemand> kControlThrustDemand{"control/thrust_demand",
                                                                   QosClass::kControl};
inline constexpr TopicSpec<msg::ThrustDemand> kJetThrustDemand{"jet/thrust_demand",
                                                               QosClass::kControl};
inline constexpr TopicSpec<msg::KeepAlive> kJetKeepAlive{"jet/keep_alive", QosClass::kControl};
inline constexpr TopicSpec<msg::JetStatus> kJetStatus{"jet/status", QosClass::kControl};
inline constexpr TopicSpec<msg::StingerCommand> kStingerCommand{"stinger/command",
                                                                QosClass::kEvent};
inline constexpr TopicSpec<msg::StingerState> kStingerState{"stinger/state", QosClass::kEvent};
inline constexpr TopicSpec<msg::SimTruth> kSimTruth{"sim/truth", QosClass::kControl};
inline constexpr TopicSpec<msg::SimClock> kSimClock{"sim/clock", QosClass::kClock};
inline constexpr TopicSpec<msg::Health> kHealth{"health", QosClass::kHealth};
}  // namespace topics

/// A topic without its compile-time type: for the recorder and for tests.
struct TopicInfo {
  std::string name;
  std::string type_name;  ///< DDS type name, e.g. "usv::msg::NavState"
  QosClass qos;
  bool keyed = false;  ///< the type has @key fields (a raw reader/writer must say so)
};

/// All topics of topics:: above, in the order of DESIGN.md section 2.
const std::vector<TopicInfo>& all_topics();

}  // namespace usv::dds
