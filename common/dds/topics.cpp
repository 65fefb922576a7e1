#include "dds/topics.hpp"

#include "dds/reader_status.hpp"

namespace usv::dds {

const char* writer_profile(QosClass qos) {
  switch (qos) {
    case QosClass::kControl:
      return "control_writer";
    case QosClass::kEvent:
      return "event_writer";
    case QosClass::kHealth:
      return "health_writer";
    case QosClass::kClock:
      return "clock_writer";
  }
  return "control_writer";
}

const char* reader_profile(QosClass qos) {
  switch (qos) {
    case QosClass::kControl:
      return "control_reader";
    case QosClass::kEvent:
      return "event_reader";
    case QosClass::kHealth:
      return "health_reader";
    case QosClass::kClock:
      return "clock_reader";
  }
  return "control_reader";
}

const char* recorder_reader_profile(QosClass qos) {
  switch (qos) {
    case QosClass::kEvent:
    case QosClass::kHealth:
      return "recorder_event_reader";
    case QosClass::kControl:
    case QosClass::kClock:
      return "recorder_reader";
  }
  return "recorder_reader";
}

namespace {
template <class T>
TopicInfo info(const TopicSpec<T>& spec) {
  const typename idl::TypeSupport<T>::PubSubType support;
  return {spec.name, idl::TypeSupport<T>::kTypeName, spec.qos, support.m_isGetKeyDefined};
}
}  // namespace

const std::vector<TopicInfo>& all_topics() {
  static const std::vector<TopicInfo> topics = {
      info(topics::kNavRaw),
      info(topics::kNavState),
      info(topics::kAuvFix),
      info(topics::kAuvState),
      info(topics::kPlanPath),
      info(topics::kMissionState),
      info(topics::kGuidanceReference),
      info(topics::kControlThrustDemand),
      info(topics::kJetThrustDemand),
      info(topics::kJetKeepAlive),
      info(topics::kJetStatus),
      info(topics::kStingerCommand),
      info(topics::kStingerState),
      info(topics::kSimTruth),
      info(topics::kSimClock),
      info(topics::kHealth),
  };
  return topics;
}

const char* to_string(ReaderEvent::Kind kind) {
  switch (kind) {
    case ReaderEvent::Kind::kDeadlineMissed:
      return "deadline missed";
    case ReaderEvent::Kind::kStartupTimeout:
      return "startup timeout";
    case ReaderEvent::Kind::kRecovered:
      return "recovered";
    case ReaderEvent::Kind::kRejected:
      return "rejected";
    case ReaderEvent::Kind::kLivelinessLost:
      return "liveliness lost";
    case ReaderEvent::Kind::kLivelinessGained:
      return "liveliness gained";
    case ReaderEvent::Kind::kIncompatibleQos:
      return "incompatible QoS";
  }
  return "unknown";
}

const char* to_string(RejectKind kind) {
  switch (kind) {
    case RejectKind::kUndecodable:
      return "rej_undecodable";
    case RejectKind::kNonFinite:
      return "rej_nonfinite";
    case RejectKind::kOutOfRange:
      return "rej_out_of_range";
    case RejectKind::kStampFuture:
      return "rej_stamp_future";
    case RejectKind::kStampPast:
      return "rej_stamp_past";
    case RejectKind::kSeqRepeated:
      return "rej_seq_repeated";
    case RejectKind::kSeqDecreasing:
      return "rej_seq_decreasing";
  }
  return "rej_unknown";
}

}  // namespace usv::dds
