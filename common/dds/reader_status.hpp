#pragma once
// What a reader or writer of the DDS layer reports about itself: counters for health, and
// the events it surfaces to the service (DESIGN.md section 5).
#include <cstdint>
#include <functional>
#include <string>

namespace usv::dds {

/// Something that happened to a reader.
struct ReaderEvent {
  enum class Kind {
    kDeadlineMissed,    ///< no sample within the deadline of its QoS profile (input stale)
    kStartupTimeout,    ///< never received a sample within Options::startup_timeout
    kRecovered,         ///< a sample was accepted again after kDeadlineMissed/kStartupTimeout
    kRejected,          ///< a sample failed to deserialise or to validate and was dropped
    kLivelinessLost,    ///< a matched writer lost its liveliness (process gone or stalled)
    kLivelinessGained,  ///< a writer became alive
    kIncompatibleQos,   ///< a writer was found whose QoS cannot match this reader's
  };
  Kind kind;
  std::string topic;
  std::uint64_t total = 0;  ///< running total of this kind of event on this reader
  std::string detail;       ///< reason of a rejection, and similar
};

const char* to_string(ReaderEvent::Kind kind);

/// Counters of one reader; all are totals since the reader was created.
struct ReaderCounters {
  std::uint64_t accepted = 0;              ///< samples handed to the service
  std::uint64_t rejected_undecodable = 0;  ///< samples that failed to deserialise
  std::uint64_t rejected_invalid = 0;      ///< samples that failed the validator
  std::uint64_t deadline_missed = 0;       ///< deadline misses (RequestedDeadlineMissed)
  std::uint64_t startup_timeouts = 0;      ///< 1 if the startup timeout fired
  std::uint64_t liveliness_lost = 0;       ///< writers that went not-alive
  std::uint64_t incompatible_qos = 0;      ///< writers with incompatible QoS
  std::int32_t matched_writers = 0;        ///< writers matched now
  std::int32_t alive_writers = 0;          ///< matched writers alive now
  bool stale = false;  ///< deadline missed or startup timed out, and no sample since
  std::uint64_t rejected() const { return rejected_undecodable + rejected_invalid; }
};

/// Counters of one writer.
struct WriterCounters {
  std::uint64_t published = 0;         ///< samples written
  std::uint64_t write_failures = 0;    ///< write() calls that failed
  std::uint64_t deadline_missed = 0;   ///< offered deadline misses (we wrote too late)
  std::uint64_t liveliness_lost = 0;   ///< times this writer lost liveliness
  std::uint64_t incompatible_qos = 0;  ///< readers with incompatible QoS
  std::int32_t matched_readers = 0;    ///< readers matched now
};

using ReaderEventCallback = std::function<void(const ReaderEvent&)>;

}  // namespace usv::dds
