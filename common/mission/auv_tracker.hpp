#pragma once
// The auv_tracker's logic: holds the AUV nose pose from its (slower, possibly missing) fixes
// and estimates its drift velocity, so that guidance can follow an AUV that moves with the
// current and can tell a drift from a push (section 6.3's "AUV pose has changed").
#include <optional>

#include "config/schema.hpp"
#include "core/pose.hpp"
#include "core/time.hpp"

namespace usv::mission {

struct AuvTrackerParams {
  double timeout_s = 10.0;     // no fix for this long: the estimate is invalid
  double velocity_gain = 0.1;  // alpha-beta beta-like gain on the velocity [-]
};
void declare(config::Schema& schema, AuvTrackerParams& params);

struct AuvEstimate {
  bool valid = false;
  core::Pose2D nose;  // extrapolated to the query time with the drift velocity
  double velocity_north_m_s = 0.0;
  double velocity_east_m_s = 0.0;
  double age_s = 0.0;            // since the last fix
  core::TimeNs last_fix_ns = 0;  // stamp of the last fix
  core::Pose2D last_fix_nose;    // the last fix as received (no extrapolation)
};

class AuvTracker {
 public:
  explicit AuvTracker(const AuvTrackerParams& params = {}) : params_(params) {}
  /// A fix of the AUV's nose pose taken at `t_ns`.
  void fix(core::TimeNs t_ns, const core::Pose2D& nose);
  AuvEstimate estimate(core::TimeNs now_ns) const;
  void reset();

 private:
  AuvTrackerParams params_;
  bool has_fix_ = false;
  core::TimeNs fix_ns_ = 0;
  core::Pose2D nose_;
  double vn_ = 0.0;
  double ve_ = 0.0;
};

}  // namespace usv::mission
