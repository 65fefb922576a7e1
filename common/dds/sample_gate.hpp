#pragma once
// SampleGate: the checks of the guarded take that need more than the sample itself - its
// stamp against the reader's clock, its seq against what the same writer sent before.
//   - stamp_ns more than max_future_ns ahead of now: rejected (kStampFuture); a forged or
//     broken clock, which would otherwise hold a demand "fresh" for as long as it likes.
//   - stamp_ns more than max_age_ns behind now: rejected (kStampPast); a replay or a sample
//     from a clock far behind.
//   - seq equal to the writer's previous accepted seq (kSeqRepeated) or lower
//     (kSeqDecreasing): a replay or a broken writer. Publisher<T> numbers 1, 2, ... per
//     writer; a restarted process is a new writer (new GUID) and starts again at 1.
// Both time limits are multiplied by Now::tolerance_scale (the time warp of a simulated
// clock: at warp 10 a reader 0.2 s late in wall time is 2 s late in stack time). Without a
// `now` (a simulated clock that has not started) the stamp checks are skipped.
// Plain logic: time is an input, the state (last seq per writer) is explicit.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

#include "core/time.hpp"
#include "dds/validation.hpp"

namespace usv::dds {

struct SampleGateLimits {
  core::TimeNs max_future_ns = 0;  ///< 0: no future check
  core::TimeNs max_age_ns = 0;     ///< 0: no age check
  bool check_seq = true;
};

/// The reader's notion of now.
struct SampleGateNow {
  core::TimeNs now_ns = 0;
  double tolerance_scale = 1.0;  ///< >= 1: the time limits are stretched by this
};

class SampleGate {
 public:
  using Limits = SampleGateLimits;
  using Now = SampleGateNow;
  /// Writers remembered at once; the one not heard from longest is forgotten first.
  static constexpr std::size_t kMaxWriters = 64;

  explicit SampleGate(const Limits& limits = {}) : limits_(limits) {}

  /// Checks a sample of writer `writer_id`; an accepted sample's seq becomes the writer's
  /// newest. A rejected one leaves the state as it was.
  validation::Verdict admit(std::uint64_t writer_id, core::TimeNs stamp_ns, std::uint64_t seq,
                            const std::optional<Now>& now);

  const Limits& limits() const { return limits_; }
  std::size_t writers() const { return writers_.size(); }
  void reset() { writers_.clear(); }

 private:
  struct WriterState {
    std::uint64_t last_seq = 0;
    std::uint64_t last_use = 0;
  };
  Limits limits_;
  std::map<std::uint64_t, WriterState> writers_;
  std::uint64_t uses_ = 0;
};

}  // namespace usv::dds
