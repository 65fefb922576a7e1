#pragma once
// How the Thrust-mode demands use the two Hamilton HJ292 jets' inputs (RPM, nozzle, bucket),
// from the ranges the thesis measured (sections 2.1.2 and 3.2.1, figures 2.3-2.5, 3.6-3.8):
//
//   demand   RPM unchanged (idle) in   nozzle moves in   bucket moves in
//   surge    [-60, 60]                  never             [-60, 70]
//   sway     [-30, 30]                  [-30, 40]         [-30, 40]
//   yaw      [-50, 50]                  [-50, 50]         never
//
// Used twice: by algorithm 1 (which inputs a demand change moves decides its time constant)
// and for the jets' view (RPM, nozzle and bucket per jet, for jet status and jet wash).
#include "config/schema.hpp"
#include "model/vessel_model.hpp"

namespace usv::sim {

/// The demand interval (percent) in which an input moves; `moves` false: it never does.
struct InputRange {
  bool moves;
  double lo;
  double hi;
};

/// Ranges of one demand axis (0 surge, 1 sway, 2 yaw).
struct AxisRanges {
  double rpm_idle_lo, rpm_idle_hi;  // RPM moves outside [lo, hi]
  InputRange nozzle;
  InputRange bucket;
};
const AxisRanges& axis_ranges(int axis);

/// Which jet inputs move when the demand of `axis` goes from `from_pct` to `to_pct`.
struct MovingInputs {
  bool rpm = false;
  bool nozzle = false;
  bool bucket = false;
  bool only_rpm() const { return rpm && !nozzle && !bucket; }
};
MovingInputs moving_inputs(int axis, double from_pct, double to_pct);

struct JetState {
  double rpm[2];     // port, starboard [rev/min]
  double nozzle[2];  // nozzle angle, -100 (full port) .. 100 (full starboard) [%]
  double bucket[2];  // bucket, -100 (full astern) .. 100 (full ahead) [%]
};

/// RPM figures of section 3.2.2: idle 700 rpm, 1925 rpm at 100 % surge.
struct JetParams {
  double idle_rpm = 700.0;
  double max_rpm = 1925.0;
};
void declare(config::Schema& schema, JetParams& params);

/// The jets' view of active demands. An approximation of the open-loop Thrust-mode allocation
/// (HamiltonJet does not publish it): within each axis' ranges above, an input moves linearly
/// over its range; RPM rises linearly from idle at the edge of the idle range to max_rpm at
/// 100 % (summed over axes, saturated); sway moves the buckets differentially (port +,
/// starboard -); nozzles move together.
JetState jet_state(const model::Vector3& active_pct, const JetParams& params);

/// 0 when both jets idle, 1 at max RPM: the throttle above idle, for jet wash.
double throttle_above_idle(const JetState& jets, const JetParams& params);

}  // namespace usv::sim
