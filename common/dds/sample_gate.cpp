#include "dds/sample_gate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace usv::dds {

namespace {
core::TimeNs scaled(core::TimeNs limit_ns, double scale) {
  const double factor = std::isfinite(scale) ? std::max(1.0, scale) : 1.0;
  const double value = static_cast<double>(limit_ns) * factor;
  // Saturate instead of overflowing int64 for absurd scales.
  return value >= 9.0e18 ? static_cast<core::TimeNs>(9.0e18) : static_cast<core::TimeNs>(value);
}
}  // namespace

validation::Verdict SampleGate::admit(std::uint64_t writer_id, core::TimeNs stamp_ns,
                                      std::uint64_t seq, const std::optional<Now>& now) {
  if (now) {
    // Differences in long double: stamps anywhere in int64 must not overflow.
    const long double ahead =
        static_cast<long double>(stamp_ns) - static_cast<long double>(now->now_ns);
    if (limits_.max_future_ns > 0) {
      const core::TimeNs limit = scaled(limits_.max_future_ns, now->tolerance_scale);
      if (ahead > static_cast<long double>(limit)) {
        return {RejectKind::kStampFuture, "stamp_ns " + std::to_string(stamp_ns) + " is " +
                                              std::to_string(static_cast<double>(ahead) * 1e-9) +
                                              " s ahead of the reader's clock"};
      }
    }
    if (limits_.max_age_ns > 0) {
      const core::TimeNs limit = scaled(limits_.max_age_ns, now->tolerance_scale);
      if (-ahead > static_cast<long double>(limit)) {
        return {RejectKind::kStampPast, "stamp_ns " + std::to_string(stamp_ns) + " is " +
                                            std::to_string(static_cast<double>(-ahead) * 1e-9) +
                                            " s behind the reader's clock"};
      }
    }
  }
  if (!limits_.check_seq) return {};
  const auto it = writers_.find(writer_id);
  if (it != writers_.end()) {
    if (seq == it->second.last_seq) {
      return {RejectKind::kSeqRepeated, "seq " + std::to_string(seq) + " repeated"};
    }
    if (seq < it->second.last_seq) {
      return {RejectKind::kSeqDecreasing,
              "seq " + std::to_string(seq) + " after " + std::to_string(it->second.last_seq)};
    }
    it->second = {seq, ++uses_};
    return {};
  }
  if (writers_.size() >= kMaxWriters) {
    auto oldest = std::min_element(
        writers_.begin(), writers_.end(),
        [](const auto& a, const auto& b) { return a.second.last_use < b.second.last_use; });
    writers_.erase(oldest);
  }
  writers_[writer_id] = {seq, ++uses_};
  return {};
}

}  // namespace usv::dds
