#include "simgap/effects.hpp"

#include <cmath>
#include <stdexcept>

#include "core/angles.hpp"

namespace usv::simgap {

const std::vector<Candidate>& candidate_library() {
  static const std::vector<Candidate> library{
      {EffectKind::kActuatorDelay, "actuator_delay", {"delay_s"}, {0.0}, {3.0}, {0.0}, {0.1}},
      {EffectKind::kActuatorLag, "actuator_lag", {"time_constant_s"}, {0.0}, {10.0}, {0.0}, {0.1}},
      {EffectKind::kWorldForce,
       "world_force",
       {"force_north_N", "force_east_N"},
       {-3000.0, -3000.0},
       {3000.0, 3000.0},
       {0.0, 0.0},
       {20.0, 20.0}},
      {EffectKind::kCurrent,
       "current",
       {"current_north_ms", "current_east_ms"},
       {-3.0, -3.0},
       {3.0, 3.0},
       {0.0, 0.0},
       {0.02, 0.02}},
      {EffectKind::kStingerAsymmetry,
       "stinger_asymmetry",
       {"yaw_moment_per_neg_surge"},
       {-500.0},
       {500.0},
       {0.0},
       {0.5}},
      {EffectKind::kInertiaMismatch,
       "inertia_mismatch",
       {"iz_scale", "m_scale"},
       {0.2, 0.2},
       {5.0, 5.0},
       {1.0, 1.0},
       {0.05, 0.05}},
      {EffectKind::kVelocityBias,
       "velocity_bias",
       {"u", "v", "r"},
       {-2.0, -2.0, -0.5},
       {2.0, 2.0, 0.5},
       {0.0, 0.0, 0.0},
       {0.005, 0.005, 0.001}},
      {EffectKind::kWaves,
       "waves",
       {"gain_north", "gain_east", "gain_yaw", "natural_frequency_rad_s", "damping"},
       {0.0, 0.0, 0.0, 0.2, 0.01},
       {1e5, 1e5, 1e5, 5.0, 1.0},
       {0.0, 0.0, 0.0, 1.4, 0.1},
       {100.0, 100.0, 100.0, 0.1, 0.02}},
  };
  return library;
}

const Candidate& candidate(EffectKind kind) {
  return candidate_library()[static_cast<std::size_t>(kind)];
}

EffectKind effect_kind(const std::string& name) {
  for (const auto& c : candidate_library())
    if (c.name == name) return c.kind;
  throw std::invalid_argument("unknown effect '" + name + "'");
}

std::vector<double> get_internal(const EffectSet& e, EffectKind kind) {
  switch (kind) {
    case EffectKind::kActuatorDelay:
      return {e.delay_s};
    case EffectKind::kActuatorLag:
      return {e.lag_time_constant_s};
    case EffectKind::kWorldForce:
      return {e.world_force_north_N, e.world_force_east_N};
    case EffectKind::kCurrent:
      return {e.current_north_ms, e.current_east_ms};
    case EffectKind::kStingerAsymmetry:
      return {e.yaw_moment_per_neg_surge};
    case EffectKind::kInertiaMismatch:
      return {e.iz_scale, e.m_scale};
    case EffectKind::kVelocityBias:
      return {e.velocity_bias.x(), e.velocity_bias.y(), e.velocity_bias.z()};
    case EffectKind::kWaves:
      return {e.wave_gain_north, e.wave_gain_east, e.wave_gain_yaw, e.wave_natural_frequency,
              e.wave_damping};
  }
  return {};
}

void set_internal(EffectSet& e, EffectKind kind, const std::vector<double>& p) {
  switch (kind) {
    case EffectKind::kActuatorDelay:
      e.delay_s = p.at(0);
      break;
    case EffectKind::kActuatorLag:
      e.lag_time_constant_s = p.at(0);
      break;
    case EffectKind::kWorldForce:
      e.world_force_north_N = p.at(0);
      e.world_force_east_N = p.at(1);
      break;
    case EffectKind::kCurrent:
      e.current_north_ms = p.at(0);
      e.current_east_ms = p.at(1);
      break;
    case EffectKind::kStingerAsymmetry:
      e.yaw_moment_per_neg_surge = p.at(0);
      break;
    case EffectKind::kInertiaMismatch:
      e.iz_scale = p.at(0);
      e.m_scale = p.at(1);
      break;
    case EffectKind::kVelocityBias:
      e.velocity_bias = Vector3(p.at(0), p.at(1), p.at(2));
      break;
    case EffectKind::kWaves:
      e.wave_gain_north = p.at(0);
      e.wave_gain_east = p.at(1);
      e.wave_gain_yaw = p.at(2);
      e.wave_natural_frequency = p.at(3);
      e.wave_damping = p.at(4);
      break;
  }
}

void clear_effect(EffectSet& e, EffectKind kind) {
  set_internal(e, kind, candidate(kind).neutral);
  if (kind == EffectKind::kStingerAsymmetry) e.asymmetry_when_raised = false;
  if (kind == EffectKind::kCurrent) e.current_measured_relative = false;
}

namespace {
double covariance_at(const std::vector<std::vector<double>>& cov, std::size_t i, std::size_t j) {
  if (i >= cov.size() || j >= cov[i].size()) return 0.0;
  return cov[i][j];
}
}  // namespace

PublicParams public_params(const EffectSet& e, EffectKind kind,
                           const std::vector<std::vector<double>>& cov) {
  PublicParams out;
  const auto internal = get_internal(e, kind);
  auto add = [&out](const std::string& name, double value, double half_width) {
    out.names.push_back(name);
    out.values.push_back(value);
    out.ci_low.push_back(value - half_width);
    out.ci_high.push_back(value + half_width);
  };
  constexpr double kZ95 = 1.959964;
  auto polar = [&](const std::string& magnitude_name) {
    // Delta method: magnitude and direction from the Cartesian (north, east) estimate.
    const double n = internal[0];
    const double east = internal[1];
    const double magnitude = std::hypot(n, east);
    double direction = core::rad2deg(std::atan2(east, n));
    if (direction < 0.0) direction += 360.0;
    const double cnn = covariance_at(cov, 0, 0);
    const double cee = covariance_at(cov, 1, 1);
    const double cne = covariance_at(cov, 0, 1);
    double var_mag = 0.0;
    double var_dir = 0.0;
    if (magnitude > 0.0) {
      const double gn = n / magnitude;
      const double ge = east / magnitude;
      var_mag = gn * gn * cnn + ge * ge * cee + 2.0 * gn * ge * cne;
      const double hn = -east / (magnitude * magnitude);
      const double he = n / (magnitude * magnitude);
      var_dir = hn * hn * cnn + he * he * cee + 2.0 * hn * he * cne;
    }
    add(magnitude_name, magnitude, kZ95 * std::sqrt(std::max(var_mag, 0.0)));
    add("direction_deg", direction,
        std::min(180.0, core::rad2deg(kZ95 * std::sqrt(std::max(var_dir, 0.0)))));
  };
  const Candidate& c = candidate(kind);
  switch (kind) {
    case EffectKind::kWorldForce:
      polar("force_N");
      break;
    case EffectKind::kCurrent:
      polar("speed_ms");
      break;
    default: {
      std::vector<std::string> names = c.internal_names;
      if (kind == EffectKind::kVelocityBias) names = {"u", "v", "r"};
      for (std::size_t i = 0; i < internal.size(); ++i)
        add(names[i], internal[i], kZ95 * std::sqrt(std::max(covariance_at(cov, i, i), 0.0)));
    }
  }
  return out;
}

model::VesselParams apply_to_vessel(const model::VesselParams& vessel, const EffectSet& e) {
  model::VesselParams out = vessel;
  for (model::HydroParams* p : {&out.raised, &out.submerged}) {
    p->m *= e.m_scale;
    p->I_z *= e.iz_scale;
  }
  // N_extra = c max(0, -x_d) = -c x_d for x_d < 0: the k7_neg term of eq. 2.2 becomes
  // (k7_neg - c) x_d.
  out.submerged.k7_neg -= e.yaw_moment_per_neg_surge;
  if (e.asymmetry_when_raised) out.raised.k7_neg -= e.yaw_moment_per_neg_surge;
  return out;
}

}  // namespace usv::simgap
