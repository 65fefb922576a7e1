#include "simgap/output.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"

namespace usv::simgap {

void declare(config::Schema& s, EffectsFileParams& p) {
  s.group(
      "integration", "time steps and integrator (the simulator's group)", [&](config::Schema& g) {
        g.number("io_period_s", p.io_period_s, 0.1, {0.01, 1.0}, "s", "demand/measurement period");
        g.number("internal_step_s", p.internal_step_s, 0.01, {1e-4, 0.1}, "s", "physics step");
        g.text("integrator", p.integrator, "euler", {"euler", "rk4"},
               "integration scheme of the physics step");
      });
  s.group("actuator_delay", "thesis 3.1.2: demands take effect later", [&](config::Schema& g) {
    g.flag("enabled", p.delay_enabled, false, "switch the effect on");
    g.number("delay_s", p.delay_s, 0.0, {0.0, 5.0}, "s", "delay from sent to in effect");
  });
  s.group("actuator_lag", "first-order jet response to demands", [&](config::Schema& g) {
    g.flag("enabled", p.lag_enabled, false, "switch the effect on");
    g.number("time_constant_s", p.lag_time_constant_s, 0.0, {0.0, 20.0}, "s",
             "first-order time constant from demand to active demand");
  });
  s.group("world_force", "eq. 3.8: constant force in NED", [&](config::Schema& g) {
    g.flag("enabled", p.world_force_enabled, false, "switch the effect on");
    g.number("force_N", p.force_N, 0.0, {0.0, 1e5}, "N", "magnitude F");
    g.number("direction_deg", p.force_direction_deg, 0.0, {-360.0, 360.0}, "deg",
             "direction it pushes toward, clockwise from north");
  });
  s.group("current", "water velocity; C and D act on the relative velocity",
          [&](config::Schema& g) {
            g.flag("enabled", p.current_enabled, false, "switch the effect on");
            g.number("speed_ms", p.current_speed_ms, 0.0, {0.0, 10.0}, "m/s", "water speed");
            g.number("direction_deg", p.current_direction_deg, 0.0, {-360.0, 360.0}, "deg",
                     "direction it flows toward, clockwise from north");
            g.flag("measured_relative", p.current_measured_relative, false,
                   "the logged velocities are through the water, not over ground");
          });
  s.group("velocity_bias", "constant bias of the measured BODY velocities", [&](config::Schema& g) {
    g.flag("enabled", p.bias_enabled, false, "switch the effect on");
    g.number("u", p.bias_u, 0.0, {-5.0, 5.0}, "m/s", "surge velocity bias");
    g.number("v", p.bias_v, 0.0, {-5.0, 5.0}, "m/s", "sway velocity bias");
    g.number("r", p.bias_r, 0.0, {-1.0, 1.0}, "rad/s", "yaw rate bias");
  });
  s.group("measurement_noise", "eq. 3.4, table 3.1", [&](config::Schema& g) {
    g.flag("enabled", p.noise_enabled, true, "switch the effect on");
    g.numbers("white_std", p.white_std, {0.01, 0.01, 0.002}, 3, {0.0, 10.0}, "m/s, m/s, rad/s",
              "sigma_w per velocity");
    g.numbers("bias_std", p.bias_std, {0.0, 0.0, 0.0}, 3, {0.0, 10.0}, "per sqrt(s)",
              "sigma_b per velocity");
  });
  s.group("waves", "eq. 3.5-3.7, table 3.2", [&](config::Schema& g) {
    g.flag("enabled", p.waves_enabled, false, "switch the effect on");
    g.numbers("gain", p.wave_gain, {1000.0, 1000.0, 1000.0}, 3, {0.0, 1e6}, "N, N, N m",
              "K_w per DOF (unit-variance w_1 at a 0.1 s step)");
    g.numbers("damping", p.wave_damping, {0.1, 0.1, 0.1}, 3, {0.0, 10.0}, "-", "lambda per DOF");
    g.numbers("natural_frequency", p.wave_natural_frequency, {1.4, 1.4, 1.4}, 3, {0.0, 100.0},
              "rad/s", "omega_n per DOF");
  });
}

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
    y << "actuator_delay:\n  enabled: true\n  delay_s: " << number(e.delay_s - kIoPeriod_s)
      << "  # in effect after " << number(e.delay_s) << " s (N+1 ticks of the queue)\n";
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
  if (e.velocity_bias.norm() > 0.0) {
    y << "velocity_bias:\n  enabled: true\n  u: " << number(e.velocity_bias.x())
      << "\n  v: " << number(e.velocity_bias.y()) << "\n  r: " << number(e.velocity_bias.z())
      << "\n";
  }
  if (e.wave_gain > 0.0) {
    const std::string g = number(e.wave_gain);
    const std::string l = number(e.wave_damping);
    const std::string w = number(e.wave_natural_frequency);
    y << "waves:\n  enabled: true\n  gain: [" << g << ", " << g << ", " << g << "]\n  damping: ["
      << l << ", " << l << ", " << l << "]\n  natural_frequency: [" << w << ", " << w << ", " << w
      << "]\n";
  }
  y << "measurement_noise:\n  enabled: true\n  white_std: [" << number(noise_std.x()) << ", "
    << number(noise_std.y()) << ", " << number(noise_std.z()) << "]\n";
  return y.str();
}

EffectSet effects_from_file(const EffectsFileParams& p) {
  EffectSet e;
  if (p.delay_enabled) e.delay_s = p.delay_s + p.io_period_s;  // N+1 ticks (see above)
  if (p.lag_enabled) e.lag_time_constant_s = p.lag_time_constant_s;
  if (p.world_force_enabled) {
    const double a = core::deg2rad(p.force_direction_deg);
    e.world_force_north_N = p.force_N * std::cos(a);
    e.world_force_east_N = p.force_N * std::sin(a);
  }
  if (p.current_enabled) {
    const double a = core::deg2rad(p.current_direction_deg);
    e.current_north_ms = p.current_speed_ms * std::cos(a);
    e.current_east_ms = p.current_speed_ms * std::sin(a);
    e.current_measured_relative = p.current_measured_relative;
  }
  if (p.bias_enabled) e.velocity_bias = Vector3(p.bias_u, p.bias_v, p.bias_r);
  if (p.waves_enabled) {
    e.wave_gain = p.wave_gain[0];
    e.wave_damping = p.wave_damping[0];
    e.wave_natural_frequency = p.wave_natural_frequency[0];
  }
  return e;
}

EffectSet load_effects_file(const std::string& path) {
  return effects_from_file(config::load_params<EffectsFileParams>(path));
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
