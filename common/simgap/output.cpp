#include "simgap/output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"

namespace usv::simgap {

namespace {
constexpr double kIoPeriod_s = 0.1;  // the logs' and the simulator's io period (10 Hz)
std::string number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}
double direction_deg(double north, double east) {
  double d = core::rad2deg(std::atan2(east, north));
  return d < 0.0 ? d + 360.0 : d;
}
}  // namespace

std::string effects_yaml(const EffectSet& e, const Vector3& noise_std) {
  std::ostringstream y;
  y << "# Effects found by usv-sim-gap (effects file of the simulator and usv-replay).\n"
    << "integration:\n  io_period_s: 0.1\n  internal_step_s: 0.01\n  integrator: euler\n";
  if (e.delay_s > 0.0) {
    // The simulator's queue (section 3.1.2, 3 x (N+1)) puts a demand in effect N+1 io ticks
    // after it was sent, N = delay_s / io period: the file holds the delay in effect minus
    // one period, so that the simulator reproduces the log (loading adds the period back).
    // A delay below one io period cannot be held by the queue: it is written as the shortest.
    y << "actuator_delay:\n  enabled: true\n  delay_s: "
      << number(std::max(0.0, e.delay_s - kIoPeriod_s)) << "  # in effect after "
      << number(e.delay_s) << " s (N+1 ticks of the queue)\n";
  }
  if (e.lag_time_constant_s > 0.0)
    y << "actuator_lag:\n  enabled: true\n  time_constant_s: " << number(e.lag_time_constant_s)
      << "\n";
  const double force = std::hypot(e.world_force_north_N, e.world_force_east_N);
  if (force > 0.0) {
    y << "world_force:\n  enabled: true\n  force_N: " << number(force)
      << "\n  direction_deg: " << number(direction_deg(e.world_force_north_N, e.world_force_east_N))
      << "\n";
  }
  const double speed = std::hypot(e.current_north_ms, e.current_east_ms);
  if (speed > 0.0) {
    y << "current:\n  enabled: true\n  speed_ms: " << number(speed)
      << "\n  direction_deg: " << number(direction_deg(e.current_north_ms, e.current_east_ms))
      << "\n";
    if (e.current_measured_relative) y << "  measured_relative: true\n";
  }
  if (e.yaw_moment_per_neg_surge != 0.0) {
    y << "stinger_asymmetry:\n  enabled: true\n  yaw_moment_per_neg_surge: "
      << number(e.yaw_moment_per_neg_surge) << "\n";
    if (e.asymmetry_when_raised) y << "  when_raised: true\n";
  }
  if (e.iz_scale != 1.0 || e.m_scale != 1.0) {
    y << "inertia_mismatch:\n  enabled: true\n  iz_scale: " << number(e.iz_scale)
      << "\n  m_scale: " << number(e.m_scale) << "\n";
  }
  if (e.velocity_bias.norm() > 0.0) {
    y << "velocity_bias:\n  enabled: true\n  u: " << number(e.velocity_bias.x())
      << "\n  v: " << number(e.velocity_bias.y()) << "\n  r: " << number(e.velocity_bias.z())
      << "\n";
  }
  if (e.wave_gain_north > 0.0 || e.wave_gain_east > 0.0 || e.wave_gain_yaw > 0.0) {
    // Eq. 3.5 per NED DOF: K_w each; lambda and omega_n shared (table 3.2 form).
    const std::string gn = number(e.wave_gain_north);
    const std::string ge = number(e.wave_gain_east);
    const std::string gy = number(e.wave_gain_yaw);
    const std::string l = number(e.wave_damping);
    const std::string w = number(e.wave_natural_frequency);
    y << "waves:\n  enabled: true\n  gain: [" << gn << ", " << ge << ", " << gy << "]\n  damping: ["
      << l << ", " << l << ", " << l << "]\n  natural_frequency: [" << w << ", " << w << ", " << w
      << "]\n";
  }
  y << "measurement_noise:\n  enabled: true\n  white_std: [" << number(noise_std.x()) << ", "
    << number(noise_std.y()) << ", " << number(noise_std.z()) << "]\n";
  return y.str();
}

sim::SimParams simulator_params(const EffectSet& effects, const Vector3& noise_std) {
  sim::SimParams params;
  config::Schema schema;
  sim::declare(schema, params);
  config::load_text(effects_yaml(effects, noise_std), "effects_yaml", schema);
  sim::validate(params);
  return params;
}

EffectSet effects_from_sim(const sim::SimParams& p) {
  EffectSet e;
  if (p.actuator_delay.enabled) {
    // The queue of section 3.1.2 puts a demand in effect N+1 io ticks after it was sent.
    const long ticks = std::lround(p.actuator_delay.delay_s / p.io_period_s);
    e.delay_s = static_cast<double>(ticks + 1) * p.io_period_s;
  }
  if (p.actuator_lag.enabled) e.lag_time_constant_s = p.actuator_lag.time_constant_s;
  if (p.world_force.enabled) {
    const double a = core::deg2rad(p.world_force.direction_deg);
    e.world_force_north_N = p.world_force.force_N * std::cos(a);
    e.world_force_east_N = p.world_force.force_N * std::sin(a);
  }
  if (p.current.enabled) {
    const double a = core::deg2rad(p.current.direction_deg);
    e.current_north_ms = p.current.speed_ms * std::cos(a);
    e.current_east_ms = p.current.speed_ms * std::sin(a);
    e.current_measured_relative = p.current.measured_relative;
  }
  if (p.stinger_asymmetry.enabled) {
    e.yaw_moment_per_neg_surge = p.stinger_asymmetry.yaw_moment_per_neg_surge;
    e.asymmetry_when_raised = p.stinger_asymmetry.when_raised;
  }
  if (p.inertia_mismatch.enabled) {
    e.iz_scale = p.inertia_mismatch.iz_scale;
    e.m_scale = p.inertia_mismatch.m_scale;
  }
  if (p.velocity_bias.enabled)
    e.velocity_bias = Vector3(p.velocity_bias.u_ms, p.velocity_bias.v_ms, p.velocity_bias.r_rads);
  if (p.waves.enabled) {
    e.wave_gain_north = p.waves.gain[0];
    e.wave_gain_east = p.waves.gain[1];
    e.wave_gain_yaw = p.waves.gain[2];
    e.wave_damping = p.waves.damping[0];
    e.wave_natural_frequency = p.waves.natural_frequency[0];
  }
  return e;
}

EffectSet load_effects_file(const std::string& path) {
  return effects_from_sim(sim::load_sim_params(path));
}

std::string vessel_yaml(const model::VesselParams& vessel, const std::string& header_comment) {
  model::VesselParams copy = vessel;
  config::Schema schema;
  model::declare(schema, copy);
  copy = vessel;  // declaring wrote the defaults; put the values back
  std::string text;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) text += "# " + line + "\n";
  return text + schema.to_yaml() + "\n";
}

namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", v);
  return buffer;
}
std::string gap_json(const Gap& g) {
  return "{\"u\": " + json_number(g.u) + ", \"v\": " + json_number(g.v) +
         ", \"r\": " + json_number(g.r) + ", \"pos_m\": " + json_number(g.pos_m) + "}";
}
}  // namespace

std::string verdict_json(const Identification& id, const std::vector<FlaggedWindow>& windows,
                         const Gap& before, const Gap& after, const std::string& model_out) {
  std::ostringstream j;
  j << "{\n  \"verdict\": " << json_string(id.verdict) << ",\n  \"effects\": [";
  for (std::size_t i = 0; i < id.effects.size(); ++i) {
    const FoundEffect& e = id.effects[i];
    j << (i ? "," : "") << "\n    {\"name\": " << json_string(candidate(e.kind).name)
      << ", \"params\": {";
    for (std::size_t p = 0; p < e.params.names.size(); ++p)
      j << (p ? ", " : "") << json_string(e.params.names[p]) << ": "
        << json_number(e.params.values[p]);
    j << "}, \"ci\": {";
    for (std::size_t p = 0; p < e.params.names.size(); ++p)
      j << (p ? ", " : "") << json_string(e.params.names[p]) << ": ["
        << json_number(e.params.ci_low[p]) << ", " << json_number(e.params.ci_high[p]) << "]";
    j << "}, \"delta_bic\": " << json_number(e.delta_bic) << "}";
  }
  j << (id.effects.empty() ? "" : "\n  ") << "],\n  \"disagreement\": [";
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const FlaggedWindow& w = windows[i];
    j << (i ? "," : "") << "\n    {\"state\": " << json_string(w.state)
      << ", \"t0\": " << json_number(w.t0) << ", \"t1\": " << json_number(w.t1)
      << ", \"regime\": " << json_string(w.regime) << "}";
  }
  j << (windows.empty() ? "" : "\n  ") << "],\n  \"gap_before\": " << gap_json(before)
    << ",\n  \"gap_after\": " << gap_json(after) << ",\n  \"model_out\": " << json_string(model_out)
    << "\n}\n";
  return j.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the file");
  out << text;
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace usv::simgap
