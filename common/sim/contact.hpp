#pragma once
// Contact between the Stinger tip and the AUV, and the AUV's own motion (beyond the thesis,
// which kept the AUV fixed, section 6.3).
//
// Geometry (local NED, SI): the Stinger tip is a point behind the USV origin (vessel file,
// stinger.tip_offset_*). The AUV is described by its nose point and heading; its hull runs
// from the nose astern along -heading. The nose plane is the vertical plane through the nose
// perpendicular to the AUV's heading. The USV recovers the AUV by reversing into it from
// ahead, the two headings aligned, so the tip approaches the nose plane from the AUV's front.
//
// Contact happens when the tip crosses the nose plane from ahead to astern within
// `detection_lateral_range_m` of the nose. It is classified:
//   latched    |sideways error| <= 0.20 m (section 2.3), |heading difference| <= 10 deg and
//              closing speed in [0.3, 2.0] m/s (all configurable), Stinger submerged;
//   collision  the tip strikes the hull off-axis: latched tolerance < |sideways| <= hull
//              half-width (or struck on-axis while the Stinger is not submerged);
//   miss       anything else (passes beside the nose, or on-axis with the wrong heading or
//              closing speed: the rope does not catch the hook).
#include <vector>

#include "config/schema.hpp"
#include "core/time.hpp"
#include "model/vessel_model.hpp"

namespace usv::sim {

enum class ContactOutcome { kLatched, kMiss, kCollision };

struct ContactEvent {
  core::TimeNs t_ns;
  ContactOutcome outcome;
  double sideways_error_m;   // tip relative to the nose, across the AUV (+ starboard of AUV)
  double heading_error_deg;  // ssa(psi_usv - psi_auv)
  double closing_speed_ms;   // tip speed toward the nose plane, relative to the AUV
};

const char* to_string(ContactOutcome outcome);

struct ContactParams {
  double latch_sideways_tolerance_m = 0.20;  // section 2.3
  double latch_heading_tolerance_deg = 10.0;
  double min_closing_speed_ms = 0.3;
  double max_closing_speed_ms = 2.0;
  double hull_half_width_m = 0.44;         // Hugin-class hull radius (0.875 m diameter)
  double detection_lateral_range_m = 2.0;  // crossings farther than this are no contact
};
void declare(config::Schema& schema, ContactParams& params);

/// Classifies one crossing of the nose plane (pure; used by the simulator and in tests).
ContactOutcome classify_contact(const ContactParams& params, double sideways_error_m,
                                double heading_error_deg, double closing_speed_ms,
                                bool stinger_submerged);

/// The AUV's dynamics beyond the thesis. Each part has its own switch.
struct AuvParams {
  double length_m = 5.5;              // nose to tail, for the turn when struck
  bool drift_with_current = true;     // the AUV moves with the water (only acts with `current` on)
  bool jet_wash = false;              // pushed by jet wash when close and the jets above idle
  double wash_speed_ms = 0.5;         // water speed the wash imparts at the outlet, full throttle
  double wash_range_m = 15.0;         // no wash beyond this distance from the jet outlet
  double wash_decay_length_m = 4.0;   // e-folding distance of the wash speed
  double jet_outlet_x_m = -5.0;       // jet outlets in USV BODY x from the origin
  bool turn_when_struck = false;      // an off-axis strike turns (and pushes) the AUV
  double strike_turn_gain = 0.5;      // yaw rate per (sideways m x closing m/s) [1/m]
  double strike_push_fraction = 0.5;  // fraction of the closing speed passed to the AUV
  double response_time_constant_s = 5.0;  // AUV velocity relaxes to the water's in this time
};
void declare(config::Schema& schema, AuvParams& params);

/// AUV fixes: slower and irregular compared with the USV's navigation.
struct AuvFixParams {
  double period_s = 1.0;
  double jitter_s = 0.0;  // each interval drawn uniformly from period +- jitter
  double dropout_probability = 0.0;
  double position_noise_m = 0.0;  // std of white noise on the reported nose position
  double heading_noise_deg = 0.0;
};
void declare(config::Schema& schema, AuvFixParams& params);

}  // namespace usv::sim
