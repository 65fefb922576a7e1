#pragma once
// The auv_tracker's logic: holds the AUV nose pose from its (slower, possibly missing) fixes
// and estimates its drift velocity, so that guidance can follow an AUV that moves with the
// current and can tell a drift from a push (section 6.3's "AUV pose has changed").
#include <cstddef>
#include <deque>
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
  /// A fix of the AUV's nose pose taken at `t_ns`. It counts from the first estimate at or
  /// after `t_ns`: a fix can arrive before the navigation tick that precedes it has been
  /// estimated (its process held up for longer than a tick), and an estimate for that earlier
  /// tick must not use it (its age would be negative; guidance rejects such an auv/state).
  void fix(core::TimeNs t_ns, const core::Pose2D& nose);
  /// The estimate at `now_ns` from the fixes taken at or before it.
  AuvEstimate estimate(core::TimeNs now_ns);
  void reset();
  /// Fixes that wait for an estimate to reach their stamp.
  std::size_t waiting_fixes() const { return waiting_.size(); }

 private:
  struct Fix {
    core::TimeNs t_ns;
    core::Pose2D nose;
  };
  void apply(const Fix& f);
  // At most this many wait (a tick's fix per nav sample for longer than any hold-up seen);
  // beyond it the oldest is applied, so that a clock far behind the fixes loses none.
  static constexpr std::size_t kMaxWaiting = 64;

  AuvTrackerParams params_;
  std::deque<Fix> waiting_;  // in stamp order
  bool has_fix_ = false;
  core::TimeNs fix_ns_ = 0;
  core::Pose2D nose_;
  double vn_ = 0.0;
  double ve_ = 0.0;
};

}  // namespace usv::mission
