#include "sim/contact.hpp"

#include <cmath>

namespace usv::sim {

const char* to_string(ContactOutcome outcome) {
  switch (outcome) {
    case ContactOutcome::kLatched:
      return "latched";
    case ContactOutcome::kMiss:
      return "miss";
    case ContactOutcome::kCollision:
      return "collision";
  }
  return "unknown";
}

void declare(config::Schema& s, ContactParams& p) {
  s.number("latch_sideways_tolerance_m", p.latch_sideways_tolerance_m, 0.20, {0.0, 5.0}, "m",
           "largest |sideways error| at contact that latches (thesis 2.3: +-20 cm)");
  s.number("latch_heading_tolerance_deg", p.latch_heading_tolerance_deg, 10.0, {0.0, 90.0}, "deg",
           "largest |heading difference| USV - AUV that latches");
  s.number("min_closing_speed_ms", p.min_closing_speed_ms, 0.3, {0.0, 10.0}, "m/s",
           "slowest closing speed that latches (the rope must engage the hook)");
  s.number("max_closing_speed_ms", p.max_closing_speed_ms, 2.0, {0.0, 10.0}, "m/s",
           "fastest closing speed that latches");
  s.number("hull_half_width_m", p.hull_half_width_m, 0.44, {0.01, 5.0}, "m",
           "AUV hull radius: a tip this close off-axis strikes the hull");
  s.number("detection_lateral_range_m", p.detection_lateral_range_m, 2.0, {0.01, 50.0}, "m",
           "crossings of the nose plane farther than this from the nose are not contacts");
}

ContactOutcome classify_contact(const ContactParams& p, double sideways_error_m,
                                double heading_error_deg, double closing_speed_ms,
                                bool stinger_submerged) {
  const double sideways = std::abs(sideways_error_m);
  const bool on_axis = sideways <= p.latch_sideways_tolerance_m;
  if (on_axis && stinger_submerged &&
      std::abs(heading_error_deg) <= p.latch_heading_tolerance_deg &&
      closing_speed_ms >= p.min_closing_speed_ms && closing_speed_ms <= p.max_closing_speed_ms) {
    return ContactOutcome::kLatched;
  }
  if (on_axis && !stinger_submerged) return ContactOutcome::kCollision;  // stern hits the nose
  if (!on_axis && sideways <= p.hull_half_width_m) return ContactOutcome::kCollision;
  return ContactOutcome::kMiss;
}

void declare(config::Schema& s, AuvParams& p) {
  s.number("length_m", p.length_m, 5.5, {0.5, 30.0}, "m", "AUV length, nose to tail");
  s.flag("drift_with_current", p.drift_with_current, true,
         "the AUV moves with the water (acts only when the current effect is on)");
  s.flag("jet_wash", p.jet_wash, false,
         "the jets' wash pushes the AUV when the USV is close and the jets above idle (2.1.2)");
  s.number("wash_speed_ms", p.wash_speed_ms, 0.5, {0.0, 10.0}, "m/s",
           "water speed of the wash at the outlet at full throttle above idle");
  s.number("wash_range_m", p.wash_range_m, 15.0, {0.0, 200.0}, "m",
           "no wash beyond this distance from the jet outlets");
  s.number("wash_decay_length_m", p.wash_decay_length_m, 4.0, {0.01, 200.0}, "m",
           "e-folding distance of the wash speed");
  s.number("jet_outlet_x_m", p.jet_outlet_x_m, -5.0, {-30.0, 30.0}, "m",
           "jet outlets in USV BODY x from the origin");
  s.flag("turn_when_struck", p.turn_when_struck, false,
         "an off-axis strike of the Stinger tip turns and pushes the AUV");
  s.number("strike_turn_gain", p.strike_turn_gain, 0.5, {0.0, 100.0}, "1/m",
           "yaw rate given per (sideways offset m x closing speed m/s)");
  s.number("strike_push_fraction", p.strike_push_fraction, 0.5, {0.0, 1.0}, "-",
           "fraction of the tip's closing velocity passed to the AUV by a strike");
  s.number("response_time_constant_s", p.response_time_constant_s, 5.0, {0.01, 1e4}, "s",
           "the AUV's velocity relaxes to the local water velocity with this time constant");
}

void declare(config::Schema& s, AuvFixParams& p) {
  s.number("period_s", p.period_s, 1.0, {0.01, 60.0}, "s", "mean interval between AUV fixes");
  s.number("jitter_s", p.jitter_s, 0.0, {0.0, 60.0}, "s",
           "each interval is drawn uniformly in period +- jitter");
  s.number("dropout_probability", p.dropout_probability, 0.0, {0.0, 1.0}, "-",
           "probability that a due fix is lost");
  s.number("position_noise_m", p.position_noise_m, 0.0, {0.0, 100.0}, "m",
           "standard deviation of white noise on each reported nose coordinate");
  s.number("heading_noise_deg", p.heading_noise_deg, 0.0, {0.0, 180.0}, "deg",
           "standard deviation of white noise on the reported heading");
}

}  // namespace usv::sim
