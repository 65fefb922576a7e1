#pragma once
// What a reader or writer of the DDS layer reports about itself: counters for health, and
// the events it surfaces to the service (DESIGN.md section 5).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace usv::dds {

/// Why a sample was rejected by the guarded take; each kind is counted on its own in health
/// (as "rej_<name>", see to_string()).
enum class RejectKind {
  kUndecodable,    ///< malformed CDR: the deserialiser threw or failed
  kNonFinite,      ///< a NaN or infinite number
  kOutOfRange,     ///< a value outside its IDL range or physical plausibility, an enum value
                   ///< outside its enumeration, a sequence longer than its bound
  kStampFuture,    ///< stamp_ns further ahead of the reader's clock than allowed
  kStampPast,      ///< stamp_ns older than allowed by the reader's clock
  kSeqRepeated,    ///< the same seq again from the same writer (a replay)
  kSeqDecreasing,  ///< a lower seq than the writer's previous accepted one
};
inline constexpr std::size_t kRejectKinds = 7;

/// Health counter name of a rejection kind, e.g. "rej_nonfinite".
const char* to_string(RejectKind kind);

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
  RejectKind reject_kind = RejectKind::kUndecodable;  ///< why, for kRejected only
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
  /// Rejections by kind (index: RejectKind); rejected_undecodable is the kUndecodable entry,
  /// rejected_invalid the sum of all others.
  std::array<std::uint64_t, kRejectKinds> rejected_by{};
  std::uint64_t rejected() const { return rejected_undecodable + rejected_invalid; }
  std::uint64_t rejected_of(RejectKind kind) const {
    return rejected_by[static_cast<std::size_t>(kind)];
  }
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
