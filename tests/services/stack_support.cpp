#include "stack_support.hpp"

#include "adapter/convert.hpp"

namespace usv::test {

std::string demands_outside_bounds(const Recording& recording, std::size_t& checked) {
  std::map<std::uint64_t, msg::ThrustDemand> control;
  for (const auto& d : recording.all<msg::ThrustDemand>("control/thrust_demand")) {
    control[d.seq()] = d;
  }
  std::map<std::uint64_t, msg::GuidanceReference> references;
  for (const auto& r : recording.all<msg::GuidanceReference>("guidance/reference")) {
    references[r.seq()] = r;
  }
  checked = 0;
  std::optional<msg::DemandBounds> current;
  for (const auto& jet : recording.all<msg::ThrustDemand>("jet/thrust_demand")) {
    if (jet.source_seq() != 0) {
      const auto c = control.find(jet.source_seq());
      if (c == control.end()) continue;  // its input was not recorded (start or end)
      const auto r = references.find(c->second.source_seq());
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
