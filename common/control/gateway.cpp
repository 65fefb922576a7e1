#include "control/gateway.hpp"

#include <algorithm>

namespace usv::control {

void declare(config::Schema& s, GatewayParams& p) {
  s.number("stale_after_s", p.stale_after_s, 0.3, {0.05, 5.0}, "s",
           "a demand older than this is replaced by zero demand (DESIGN.md section 5)");
}

void JetGateway::receive(const Vector3& demand_pct, const DemandLimits& limits,
                         core::TimeNs stamp_ns) {
  if (!demand_pct.allFinite()) {
    last_rejected_ = true;
    ++rejected_count_;
    return;
  }
  last_rejected_ = false;
  demand_pct_ = demand_pct.cwiseMax(limits.lower()).cwiseMin(limits.upper());
  stamp_ns_ = stamp_ns;
  has_demand_ = true;
}

GatewayOutput JetGateway::output(core::TimeNs now_ns) {
  GatewayOutput out;
  out.rejected = last_rejected_;
  const bool stale = !has_demand_ || core::to_seconds(now_ns - stamp_ns_) > params_.stale_after_s;
  out.stale = stale;
  if (!stale) {
    out.demand_pct = demand_pct_;
    out.rearmed = was_stale_;
  }
  was_stale_ = stale;
  return out;
}

}  // namespace usv::control
