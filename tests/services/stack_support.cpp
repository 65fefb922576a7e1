#include "stack_support.hpp"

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
  // Arrival at the recorder is ordered per topic only: allow a little slack between topics.
  constexpr std::uint64_t kSlackNs = 50'000'000;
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
  checked = 0;
  std::optional<msg::DemandBounds> current;
  for (const auto& logged_jet : recording.logged<msg::ThrustDemand>("jet/thrust_demand")) {
    const msg::ThrustDemand& jet = logged_jet.sample;
    if (jet.source_seq() != 0) {
      const msg::ThrustDemand* c = control_for(logged_jet);
      if (c == nullptr) continue;  // its input was not recorded (start or end)
      const auto r = references.find(c->stamp_ns());
      if (r == references.end()) continue;
      current = r->second.bounds();
    }
    if (!current) {
      // Before any fresh demand only zero may go out.
      if (jet.surge_pct() != 0.0 || jet.sway_pct() != 0.0 || jet.yaw_pct() != 0.0) {
        return "non-zero demand before any fresh demand at " + std::to_string(jet.stamp_ns());
      }
      ++checked;
      continue;
    }
    if (!adapter::within(*current, jet)) {
      return "jet/thrust_demand seq " + std::to_string(jet.seq()) + " (" +
             std::to_string(jet.surge_pct()) + ", " + std::to_string(jet.sway_pct()) + ", " +
             std::to_string(jet.yaw_pct()) + ") outside the phase bounds";
    }
    ++checked;
  }
  return "";
}

}  // namespace usv::test
