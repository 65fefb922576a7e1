#pragma once
// The nav_ingest filter: turns a navigation sample into the state the chain uses. Sway and
// yaw rate are low-pass filtered (section 3.3.4); surge and the pose pass through (the pose is
// near noise-free from the INS, section 3.3.1).
#include "config/schema.hpp"
#include "control/low_pass.hpp"
#include "control/types.hpp"
#include "core/time.hpp"

namespace usv::control {

struct NavFilterParams {
  bool low_pass_enabled = true;
  double sway_time_constant_s = 0.3;
  double yaw_rate_time_constant_s = 0.3;
  bool wave_notch_enabled = false;    // improvement: notch the wave band out of r
  double wave_frequency_rad_s = 1.4;  // table 3.2 omega_n
  double wave_notch_zeta_zero = 0.05;
  double wave_notch_zeta_pole = 0.7;
  double sample_period_s = 0.1;
};
void declare(config::Schema& schema, NavFilterParams& params);

class NavIngestFilter {
 public:
  explicit NavIngestFilter(const NavFilterParams& params = {});
  VesselState step(core::TimeNs t_ns, const core::Pose2D& eta, const Vector3& nu);
  void reset();

 private:
  NavFilterParams params_;
  LowPassFilter sway_;
  LowPassFilter yaw_rate_;
  NotchFilter yaw_rate_notch_;
  bool has_previous_ = false;
  core::TimeNs previous_ns_ = 0;
};

}  // namespace usv::control
