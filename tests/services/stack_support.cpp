#include "stack_support.hpp"

#include <optional>

#include "adapter/convert.hpp"
#include "core/time.hpp"

namespace usv::test {

std::string demands_outside_bounds(const Recording& recording, std::size_t& checked) {
  // Restarted writers count their seq from 1 again, so a jet output's source_seq names the
  // newest control demand of that seq that arrived before it (by the recorder's log time),
  // and a control demand names its reference by stamp (the controller stamps a demand with
  // its reference's time; stamps stay unique across restarts).
  std::map<std::uint64_t, std::vector<adapter::Logged<msg::ThrustDemand>>> control;
  for (auto& d : recording.logged<msg::ThrustDemand>("control/thrust_demand")) {
    control[d.sample.seq()].push_back(d);
  }
  std::map<core::TimeNs, msg::GuidanceReference> references;
  for (const auto& r : recording.all<msg::GuidanceReference>("guidance/reference")) {
    references[r.stamp_ns()] = r;
  }
  // Arrival at the recorder is ordered per topic only, and over a lossy link a reliable
  // sample the recorder first missed arrives a heartbeat later: allow slack between topics.
  // It stays well below the time a restarted writer needs to count to the same seq again.
  constexpr std::uint64_t kSlackNs = 500'000'000;
  auto control_for =
      [&](const adapter::Logged<msg::ThrustDemand>& jet) -> const msg::ThrustDemand* {
    const auto c = control.find(jet.sample.source_seq());
    if (c == control.end()) return nullptr;
    const msg::ThrustDemand* best = nullptr;
    for (const auto& d : c->second) {
      if (d.log_time_ns <= jet.log_time_ns + kSlackNs) best = &d.sample;
    }
    return best;
  };
  auto is_zero = [](const msg::ThrustDemand& d) {
    return d.surge_pct() == 0.0 && d.sway_pct() == 0.0 && d.yaw_pct() == 0.0;
  };
  auto same_demand = [](const msg::ThrustDemand& a, const msg::ThrustDemand& b) {
    return a.surge_pct() == b.surge_pct() && a.sway_pct() == b.sway_pct() &&
           a.yaw_pct() == b.yaw_pct();
  };
  checked = 0;
  // The gateway's newest output made from a fresh demand. An output without a fresh demand
  // (source_seq 0) may only repeat it (the held demand) or be zero: it is checked by that
  // rule, and the fresh output it repeats by the bounds of its phase. The recorder reads the
  // best-effort control path like any reader, so over a lossy link it can miss outputs: after
  // a gap in the gateway's seq the held demand is unknown until the next fresh output (those
  // holds are not counted as checked). A new gateway writer (seq from 1 again) starts with none.
  enum class Held { kNone, kKnown, kUnknown };
  Held held = Held::kNone;
  std::optional<msg::ThrustDemand> last_fresh_output;
  std::uint64_t previous_seq = 0;
  for (const auto& logged_jet : recording.logged<msg::ThrustDemand>("jet/thrust_demand")) {
    const msg::ThrustDemand& jet = logged_jet.sample;
    if (previous_seq == 0 || jet.seq() <= previous_seq) {
      // A gateway writer's first recorded output: from its start only if it is seq 1.
      held = jet.seq() == 1 ? Held::kNone : Held::kUnknown;
    } else if (jet.seq() != previous_seq + 1) {
      held = Held::kUnknown;
    }
    previous_seq = jet.seq();
    if (jet.source_seq() == 0) {
      if (is_zero(jet)) {
        ++checked;
        continue;
      }
      if (held == Held::kUnknown) continue;
      if (held == Held::kNone) {
        return "non-zero demand before any fresh demand at " + std::to_string(jet.stamp_ns());
      }
      if (!same_demand(jet, *last_fresh_output)) {
        return "jet/thrust_demand seq " + std::to_string(jet.seq()) +
               " without a fresh demand is neither zero nor the held demand";
      }
      ++checked;
      continue;
    }
    held = Held::kKnown;
    last_fresh_output = jet;
    const msg::ThrustDemand* c = control_for(logged_jet);
    if (c == nullptr) continue;  // its input was not recorded (start or end)
    const auto r = references.find(c->stamp_ns());
    if (r == references.end()) continue;
    if (!adapter::within(r->second.bounds(), jet)) {
      return "jet/thrust_demand seq " + std::to_string(jet.seq()) + " (" +
             std::to_string(jet.surge_pct()) + ", " + std::to_string(jet.sway_pct()) + ", " +
             std::to_string(jet.yaw_pct()) + ") outside the phase bounds";
    }
    ++checked;
  }
  return "";
}

}  // namespace usv::test
