#pragma once
// Position-jump gate of nav_ingest: GNSS positions can jump (the thesis saw jumps of metres in
// section 5.1.4) while the INS velocities stay smooth. A position that the velocities cannot
// explain is rejected and the position is dead-reckoned from the last accepted one; when the
// jump is sustained (the new position is where the receiver stays) the gate re-initialises on
// the measured position, so that a real offset is not fought forever.
#include "config/schema.hpp"
#include "core/time.hpp"

namespace usv::ingest {

struct PositionGateParams {
  bool enabled = true;
  double max_innovation_m = 3.0;  // measured minus dead-reckoned position allowed per sample
  double speed_margin_m_s = 1.0;  // ... plus this times dt (velocity error)
  double reinit_after_s = 3.0;    // a jump rejected this long in a row is accepted
};
void declare(config::Schema& schema, PositionGateParams& params);

struct GatedPosition {
  double north_m = 0.0;
  double east_m = 0.0;
  bool rejected = false;       // the measured position was replaced by the dead-reckoned one
  bool reinitialised = false;  // a sustained jump was accepted on this sample
  double innovation_m = 0.0;   // measured minus predicted position
};

class PositionJumpGate {
 public:
  explicit PositionJumpGate(const PositionGateParams& params = {}) : params_(params) {}
  /// One sample: measured position [m, NED], heading [rad] and BODY velocity [m/s].
  GatedPosition step(core::TimeNs t_ns, double north_m, double east_m, double psi_rad, double u_m_s,
                     double v_m_s);
  void reset() { has_previous_ = false; }

 private:
  PositionGateParams params_;
  bool has_previous_ = false;
  core::TimeNs previous_ns_ = 0;
  double north_m_ = 0.0, east_m_ = 0.0;  // last output position
  double psi_rad_ = 0.0, u_m_s_ = 0.0, v_m_s_ = 0.0;
  core::TimeNs rejecting_since_ns_ = -1;
};

}  // namespace usv::ingest
