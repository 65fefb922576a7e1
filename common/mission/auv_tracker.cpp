#include "mission/auv_tracker.hpp"

#include <cmath>
#include <iterator>

namespace usv::mission {

void declare(config::Schema& s, AuvTrackerParams& p) {
  s.number("timeout_s", p.timeout_s, 10.0, {0.1, 600.0}, "s",
           "without a fix for this long the AUV estimate is invalid");
  s.number("velocity_gain", p.velocity_gain, 0.1, {0.0, 1.0}, "-",
           "smoothing gain of the AUV drift-velocity estimate");
}

void AuvTracker::reset() {
  has_fix_ = false;
  vn_ = ve_ = 0.0;
  waiting_.clear();
}

void AuvTracker::fix(core::TimeNs t_ns, const core::Pose2D& nose) {
  // Fixes come in stamp order from one writer; one out of order goes to its place.
  auto at = waiting_.end();
  while (at != waiting_.begin() && std::prev(at)->t_ns > t_ns) --at;
  waiting_.insert(at, Fix{t_ns, nose});
  if (waiting_.size() > kMaxWaiting) {
    apply(waiting_.front());
    waiting_.pop_front();
  }
}

void AuvTracker::apply(const Fix& f) {
  const core::TimeNs t_ns = f.t_ns;
  const core::Pose2D& nose = f.nose;
  if (has_fix_ && t_ns > fix_ns_) {
    const double dt = core::to_seconds(t_ns - fix_ns_);
    const double measured_vn = (nose.x_m - nose_.x_m) / dt;
    const double measured_ve = (nose.y_m - nose_.y_m) / dt;
    vn_ += params_.velocity_gain * (measured_vn - vn_);
    ve_ += params_.velocity_gain * (measured_ve - ve_);
  }
  has_fix_ = true;
  fix_ns_ = t_ns;
  nose_ = nose;
}

AuvEstimate AuvTracker::estimate(core::TimeNs now_ns) {
  for (; !waiting_.empty() && waiting_.front().t_ns <= now_ns; waiting_.pop_front()) {
    apply(waiting_.front());
  }
  AuvEstimate e;
  if (!has_fix_) return e;
  e.age_s = core::to_seconds(now_ns - fix_ns_);
  e.valid = e.age_s <= params_.timeout_s;
  e.nose = nose_;
  e.nose.x_m += vn_ * e.age_s;
  e.nose.y_m += ve_ * e.age_s;
  e.velocity_north_m_s = vn_;
  e.velocity_east_m_s = ve_;
  e.last_fix_ns = fix_ns_;
  e.last_fix_nose = nose_;
  return e;
}

}  // namespace usv::mission
