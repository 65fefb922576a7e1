#include "fault_analysis.hpp"

#include <algorithm>
#include <vector>

#include "core/time.hpp"

namespace usv::test {

namespace {

using Demand = adapter::Logged<msg::ThrustDemand>;

bool is_zero(const msg::ThrustDemand& d) {
  return d.surge_pct() == 0.0 && d.sway_pct() == 0.0 && d.yaw_pct() == 0.0;
}

std::vector<Demand> by_arrival(std::vector<Demand> list) {
  std::stable_sort(list.begin(), list.end(),
                   [](const Demand& a, const Demand& b) { return a.log_time_ns < b.log_time_ns; });
  return list;
}

}  // namespace

FaultEffect analyse_fault(const adapter::Recording& recording, std::uint64_t inject_wall_ns,
                          double stale_after_s, bool gateway_faulted) {
  FaultEffect effect;
  const std::vector<Demand> jets =
      by_arrival(recording.logged<msg::ThrustDemand>("jet/thrust_demand"));
  std::vector<Demand> fresh;
  if (gateway_faulted) {
    for (const Demand& j : jets) {
      if (j.sample.source_seq() != 0) fresh.push_back(j);
    }
  } else {
    fresh = by_arrival(recording.logged<msg::ThrustDemand>("control/thrust_demand"));
  }
  // The gap the fault caused: it begins between 0.5 s before and 5 s after the injection (wall).
  const std::uint64_t window_begin = inject_wall_ns - 500'000'000ULL;
  const std::uint64_t window_end = inject_wall_ns + 5'000'000'000ULL;
  const auto stale_ns = core::from_seconds(stale_after_s);
  std::optional<std::size_t> before;  // index of the last fresh demand before the gap
  bool gap_to_end = false;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    if (fresh[i].log_time_ns < window_begin) continue;
    if (fresh[i].log_time_ns > window_end) break;
    if (i + 1 == fresh.size()) {
      before = i;
      gap_to_end = true;
      break;
    }
    const auto stack_gap = fresh[i + 1].sample.stamp_ns() - fresh[i].sample.stamp_ns();
    const auto wall_gap = fresh[i + 1].log_time_ns - fresh[i].log_time_ns;
    if (stack_gap > stale_ns || wall_gap > 500'000'000ULL) {
      before = i;
      break;
    }
  }
  if (!before) return effect;
  effect.chain_interrupted = true;
  const Demand& last = fresh[*before];
  const core::TimeNs last_stamp = last.sample.stamp_ns();
  effect.last_fresh_s = core::to_seconds(last_stamp);
  const std::optional<Demand> next =
      gap_to_end ? std::nullopt : std::optional<Demand>(fresh[*before + 1]);
  if (next) effect.gap_stack_s = core::to_seconds(next->sample.stamp_ns() - last_stamp);

  // The gateway's outputs from the last fresh demand until the next fresh one is forwarded.
  for (const Demand& j : jets) {
    if (j.log_time_ns <= last.log_time_ns) continue;
    if (next) {
      const bool next_forwarded =
          gateway_faulted ? j.log_time_ns >= next->log_time_ns
                          : (j.sample.source_seq() == next->sample.seq() ||
                             (j.sample.source_seq() != 0 && j.log_time_ns > next->log_time_ns));
      if (next_forwarded) break;
    }
    if (!gateway_faulted && j.sample.source_seq() == last.sample.seq()) continue;  // its output
    if (is_zero(j.sample)) {
      if (!effect.zero_after_s) {
        effect.zero_after_s = core::to_seconds(j.sample.stamp_ns() - last_stamp);
      }
    } else if (effect.zero_after_s && effect.nonzero_while_stale.empty()) {
      effect.nonzero_while_stale =
          "jet/thrust_demand seq " + std::to_string(j.sample.seq()) +
          " at t=" + std::to_string(core::to_seconds(j.sample.stamp_ns())) + " s is not zero";
    }
  }
  // The jets themselves: neutral once the keep-alive is older than its timeout.
  for (const auto& s : recording.logged<msg::JetStatus>("jet/status")) {
    if (s.sample.stamp_ns() < last_stamp || s.log_time_ns <= last.log_time_ns) continue;
    if (s.sample.tripped()) {
      effect.jets_neutral_after_s = core::to_seconds(s.sample.stamp_ns() - last_stamp);
      break;
    }
  }
  return effect;
}

}  // namespace usv::test
