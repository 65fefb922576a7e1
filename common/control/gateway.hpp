#pragma once
// The jet gateway's logic (DESIGN.md section 5): the last line before the jets. It saturates
// demands to the phase's bounds, rejects non-finite values, and commands zero demand when the
// latest demand is older than the staleness limit; it re-arms on the next fresh demand.
#include <string>

#include "config/schema.hpp"
#include "control/types.hpp"
#include "core/time.hpp"

namespace usv::control {

struct GatewayParams {
  double stale_after_s = 0.3;
};
void declare(config::Schema& schema, GatewayParams& params);

struct GatewayOutput {
  Vector3 demand_pct = Vector3::Zero();
  bool stale = false;
  bool rejected = false;  // the last input was not finite and was dropped
  bool rearmed = false;   // fresh demands arrived after a stale period
};

class JetGateway {
 public:
  explicit JetGateway(const GatewayParams& params = {}) : params_(params) {}
  /// A demand arrives, stamped by its sender.
  void receive(const Vector3& demand_pct, const DemandLimits& limits, core::TimeNs stamp_ns);
  /// What goes to the jets at `now_ns`.
  GatewayOutput output(core::TimeNs now_ns);
  int rejected_count() const { return rejected_count_; }

 private:
  GatewayParams params_;
  Vector3 demand_pct_ = Vector3::Zero();
  bool has_demand_ = false;
  core::TimeNs stamp_ns_ = 0;
  bool was_stale_ = true;
  bool last_rejected_ = false;
  int rejected_count_ = 0;
};

}  // namespace usv::control
