#include "simgap/identify.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace usv::simgap {

namespace {

bool contains(const std::vector<EffectKind>& kinds, EffectKind kind) {
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

// Starting grids for the candidates whose chi-square is not close to quadratic from the
// neutral value (a delay or lag shifts every transient; inertia scales them).
// Eq. 3.7: the wave force is a NED force rotated into BODY. The BODY u, v residual rotated
// back with the logged heading is the NED velocity disturbance (M is m in surge and sway, so
// the rotation commutes with the hull's inertia; C(nu) is the rotating frame's share), whose
// spectrum is the force's, without the spreading by the USV's own turning; the white noise
// keeps its statistics (table 3.1: the same sigma in u and v).
Vector3 surge_sway_to_ned(const Vector3& body, double psi) {
  const double c = std::cos(psi);
  const double s = std::sin(psi);
  return Vector3(c * body.x() - s * body.y(), s * body.x() + c * body.y(), body.z());
}

// Zero-phase band-pass (a resonator biquad run forward and backward) around omega [rad/s].
void band_pass(std::vector<double>& x, double omega, double period_s) {
  const double w0 = omega * period_s;
  const double alpha = std::sin(w0) / (2.0 * 1.5);  // Q = 1.5: passes the wave peak
  const double a0 = 1.0 + alpha;
  const double b0 = alpha / a0, b2 = -alpha / a0;
  const double a1 = -2.0 * std::cos(w0) / a0, a2 = (1.0 - alpha) / a0;
  auto pass = [&](auto begin, auto end) {
    double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
    for (auto it = begin; it != end; ++it) {
      const double y = b0 * *it + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = *it;
      y2 = y1;
      y1 = y;
      *it = y;
    }
  };
  pass(x.begin(), x.end());
  pass(x.rbegin(), x.rend());
}

// The yaw wave turns the hull under its own velocity. The anchored replay's velocities do not
// turn with it, so the u, v residual also carries what C(nu) of eq. 2.1 makes of the wave's
// heading oscillation psi_w: linearised, u' = v r and v' = -u r give (v psi_w, -u psi_w).
// psi_w is the yaw residual in the wave band, integrated (band-passed again to remove the
// integration's drift); this removes that share from u, v (residual i is log sample i + 1).
void remove_yaw_wave_coupling(std::vector<Vector3>& residual, const Log& log, double omega) {
  if (residual.empty() || omega <= 0.0) return;
  std::vector<double> psi(residual.size());
  for (std::size_t i = 0; i < residual.size(); ++i) psi[i] = residual[i].z();
  band_pass(psi, omega, log.period_s);
  double integral = 0.0;
  for (double& value : psi) {
    integral += log.period_s * value;
    value = integral;
  }
  band_pass(psi, omega, log.period_s);
  for (std::size_t i = 0; i < residual.size(); ++i) {
    const Vector3& nu = log.nu[i + 1];
    residual[i].x() -= nu.y() * psi[i];
    residual[i].y() += nu.x() * psi[i];
  }
}

std::vector<std::vector<double>> start_grid(EffectKind kind) {
  std::vector<std::vector<double>> grid;
  switch (kind) {
    case EffectKind::kActuatorDelay:
      for (double d : {0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0, 1.3, 1.7, 2.2})
        grid.push_back({d});
      break;
    case EffectKind::kActuatorLag:
      for (double t : {0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.2, 3.0, 4.5, 7.0})
        grid.push_back({t});
      break;
    case EffectKind::kInertiaMismatch:
      for (double iz : {0.5, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0, 3.0})
        for (double m : {0.7, 1.0, 1.4}) grid.push_back({iz, m});
      break;
    default:
      break;
  }
  return grid;
}

}  // namespace

Identifier::Identifier(const ReplayEngine& engine, const IdentifyOptions& options)
    : engine_(engine), options_(options) {
  const Log& log = engine_.log();
  const std::size_t n = log.size();
  all_.assign(n, 1);
  all_[0] = 0;  // the first sample is the initial condition
  train_ = all_;
  holdout_.assign(n, 0);
  // Blocks short enough that a short log still has several of each kind.
  const double block =
      std::max(std::min(options_.holdout_block_s, log.duration_s() / 6.0), 5.0 * log.period_s);
  for (std::size_t k = 1; k < n; ++k) {
    const auto index = static_cast<long>(std::floor((log.t_s[k] - log.t_s[0]) / block));
    if (index % 2 == 1) {
      train_[k] = 0;
      holdout_[k] = 1;
    }
  }
  residual_count_ = 3 * static_cast<std::size_t>(std::count(all_.begin(), all_.end(), 1));
  holdout_count_ = static_cast<std::size_t>(std::count(holdout_.begin(), holdout_.end(), 1));
  // Residual sample i is log sample i + 1; the period after it is in that sample's state.
  for (std::size_t k = 1; k < n; ++k) wave_modes_.push_back(log.stinger[k] ? 1 : 0);
}

void Identifier::residuals(const EffectSet& effects, const std::vector<char>& mask,
                           std::vector<double>& out) const {
  ReplayOptions replay;
  replay.step_s = options_.step_s;
  replay.anchor_pose = true;
  thread_local ReplayResult result;
  engine_.run(effects, replay, result);
  const Log& log = engine_.log();
  out.clear();
  if (wave_model_) {
    // Innovations of the wave-plus-noise filter over the whole series, then the mask.
    thread_local std::array<std::vector<double>, 3> series;
    thread_local std::array<std::vector<double>, 3> white;
    thread_local std::vector<Vector3> residual;
    residual.resize(log.size() - 1);
    for (std::size_t k = 1; k < log.size(); ++k)
      residual[k - 1] = log.nu[k] - result.measurement[k];
    remove_yaw_wave_coupling(residual, log, wave_frequency_rad_s_);
    for (auto& s : series) s.resize(log.size() - 1);
    for (std::size_t k = 1; k < log.size(); ++k) {
      const Vector3 e = surge_sway_to_ned(residual[k - 1], log.eta[k].z());
      for (std::size_t j = 0; j < 3; ++j) series[j][k - 1] = e[static_cast<int>(j)];
    }
    for (std::size_t j = 0; j < 3; ++j) wave_filters_[j].whiten(series[j], white[j]);
    for (std::size_t k = 1; k < log.size(); ++k) {
      if (!mask[k]) continue;
      for (int j = 0; j < 3; ++j) out.push_back(white[j][k - 1]);
    }
    return;
  }
  const Vector3 inverse_std = options_.noise_std.cwiseInverse();
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (!mask[k]) continue;
    const Vector3 e = (log.nu[k] - result.measurement[k]).cwiseProduct(inverse_std);
    out.push_back(e.x());
    out.push_back(e.y());
    out.push_back(e.z());
  }
}

WaveChannel Identifier::wave_channel(int j, double omega, double lambda, double gain) const {
  // The hull as currently fitted (an inertia mismatch changes the masses the waves act on),
  // raised (table 2.3) and submerged (table 2.2): inertia and low-speed time constant M / D.
  const model::VesselParams hull = apply_to_vessel(engine_.vessel(), wave_hull_effects_);
  WaveChannel channel;
  channel.natural_frequency_rad_s = omega;
  channel.damping = lambda;
  channel.force_gain = gain * std::sqrt(kWaveWhiteIntensity_s);
  channel.drift_intensity = options_.wave_drift_intensity[j];
  // North and east: the rotated u, v noise (table 3.1 gives them the same sigma).
  channel.noise_std = j == 2 ? options_.noise_std.z()
                             : std::sqrt(0.5 * (options_.noise_std.x() * options_.noise_std.x() +
                                                options_.noise_std.y() * options_.noise_std.y()));
  const model::HydroParams* models[2] = {&hull.raised, &hull.submerged};
  for (std::size_t m = 0; m < 2; ++m) {
    const model::HydroParams& h = *models[m];
    const double inertia[3] = {h.m, h.m, h.I_z};
    const double damping[3] = {-h.X_u, -h.Y_v, -h.N_r};
    channel.inertia[m] = inertia[j];
    channel.time_constant_s[m] = inertia[j] / std::max(damping[j], 1e-6);
  }
  return channel;
}

void Identifier::use_wave_model(const WaveDetection* waves) {
  wave_model_ = waves != nullptr && waves->detected;
  if (!wave_model_) return;
  const Log& log = engine_.log();
  for (int j = 0; j < 3; ++j) {
    const double gain = waves->gain[j];
    wave_filters_[static_cast<std::size_t>(j)] =
        WaveInnovationFilter(wave_channel(j, waves->natural_frequency_rad_s, waves->damping, gain),
                             log.period_s, wave_modes_);
  }
}

void Identifier::refine_waves(WaveDetection& waves, const std::vector<Vector3>& residual) const {
  // Maximum likelihood of eq. 3.5-3.7 on the residual (north, east, yaw): the innovations of
  // the wave-plus-drift-plus-noise filter give -2 ln L = sum nu^2 / S + sum ln S per channel
  // (up to a constant). Parameters x = ln [omega_n, lambda, K_north, K_east, K_yaw]: omega_n
  // and lambda shared by the three DOF (table 3.2 form), K_w per DOF.
  constexpr std::size_t kParams = 5;
  using Params = std::array<double, kParams>;
  const Log& log = engine_.log();
  std::array<std::vector<double>, 3> series;
  for (std::size_t j = 0; j < 3; ++j)
    for (const auto& e : residual) series[j].push_back(e[static_cast<int>(j)]);
  std::vector<double> white;
  auto channel_cost = [&](std::size_t j, const Params& x) {
    const WaveInnovationFilter filter(
        wave_channel(static_cast<int>(j), std::exp(x[0]), std::exp(x[1]), std::exp(x[2 + j])),
        log.period_s, wave_modes_);
    filter.whiten(series[j], white);
    return sum_of_squares(white) + filter.log_det_ratio();
  };
  auto cost = [&](const Params& x) {
    return channel_cost(0, x) + channel_cost(1, x) + channel_cost(2, x);
  };
  auto golden = [](const std::function<double(double)>& f, double lo, double hi, int steps) {
    const double ratio = 0.6180339887498949;
    double a = lo, b = hi;
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < steps; ++i) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - ratio * (b - a);
        fc = f(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + ratio * (b - a);
        fd = f(d);
      }
    }
    return fc < fd ? c : d;
  };
  // Start: K_w from the periodogram's velocity gains, through the mean 1 / M^2 over the
  // Stinger states of the log (the variance the periodogram saw).
  const model::VesselParams hull = apply_to_vessel(engine_.vessel(), wave_hull_effects_);
  const double submerged =
      static_cast<double>(std::count(wave_modes_.begin(), wave_modes_.end(), 1)) /
      static_cast<double>(std::max<std::size_t>(1, wave_modes_.size()));
  auto start_gain = [&](double g, double raised_inertia, double submerged_inertia) {
    const double inverse_square = (1.0 - submerged) / (raised_inertia * raised_inertia) +
                                  submerged / (submerged_inertia * submerged_inertia);
    return std::log(std::max(g, 1e-9) / std::sqrt(inverse_square * kWaveWhiteIntensity_s));
  };
  Params x{std::log(waves.natural_frequency_rad_s), std::log(waves.damping),
           start_gain(waves.velocity_gain.x(), hull.raised.m, hull.submerged.m),
           start_gain(waves.velocity_gain.y(), hull.raised.m, hull.submerged.m),
           start_gain(waves.velocity_gain.z(), hull.raised.I_z, hull.submerged.I_z)};
  // Coarse look over lambda (the periodogram's width is rough); for a given peak height the
  // gain scales with sqrt(lambda).
  {
    double best = 1e300;
    Params best_x = x;
    for (double lambda : {0.03, 0.05, 0.07, 0.1, 0.14, 0.2, 0.3}) {
      Params trial = x;
      trial[1] = std::log(lambda);
      for (std::size_t j = 2; j < kParams; ++j) trial[j] += 0.5 * (trial[1] - x[1]);
      const double value = cost(trial);
      if (value < best) {
        best = value;
        best_x = trial;
      }
    }
    x = best_x;
  }
  // Cyclic golden-section searches in log space, with shrinking brackets; a gain only moves
  // its own channel's cost.
  const double brackets[3][2] = {{0.03, 0.5}, {0.015, 0.15}, {0.006, 0.05}};
  for (const auto& bracket : brackets) {
    for (std::size_t i = 0; i < kParams; ++i) {
      auto along = [&](double value) {
        Params trial = x;
        trial[i] = value;
        return i >= 2 ? channel_cost(i - 2, trial) : cost(trial);
      };
      const double width = i == 0 ? bracket[0] : bracket[1];
      x[i] = golden(along, x[i] - width, x[i] + width, 10);
    }
  }
  // Standard deviations from the curvature: cov(x) = 2 H^-1, H the Hessian of -2 ln L.
  const double h[kParams] = {0.002, 0.02, 0.02, 0.02, 0.02};
  Eigen::Matrix<double, 5, 5> hessian = Eigen::Matrix<double, 5, 5>::Zero();
  const double centre = cost(x);
  for (std::size_t i = 0; i < kParams; ++i) {
    for (std::size_t k = i; k < kParams; ++k) {
      auto at = [&](double di, double dk) {
        Params trial = x;
        trial[i] += di;
        trial[k] += dk;
        return cost(trial);
      };
      // Gains of different channels do not interact.
      if (i >= 2 && k >= 2 && i != k) continue;
      double value = 0.0;
      if (i == k) {
        value = (at(h[i], 0.0) - 2.0 * centre + at(-h[i], 0.0)) / (h[i] * h[i]);
      } else {
        value = (at(h[i], h[k]) - at(h[i], -h[k]) - at(-h[i], h[k]) + at(-h[i], -h[k])) /
                (4.0 * h[i] * h[k]);
      }
      hessian(static_cast<int>(i), static_cast<int>(k)) = value;
      hessian(static_cast<int>(k), static_cast<int>(i)) = value;
    }
  }
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(hessian);
  Eigen::Matrix<double, 5, 5> covariance = Eigen::Matrix<double, 5, 5>::Zero();
  if (ldlt.info() == Eigen::Success && ldlt.isPositive())
    covariance = 2.0 * ldlt.solve(Eigen::Matrix<double, 5, 5>::Identity());
  for (std::size_t i = 0; i < kParams; ++i) {
    const double variance = covariance(static_cast<int>(i), static_cast<int>(i));
    waves.log_std[i] = variance > 0.0 ? std::sqrt(variance) : 1.0;  // flat: a wide interval
  }
  waves.natural_frequency_rad_s = std::exp(x[0]);
  waves.damping = std::exp(x[1]);
  waves.gain = Vector3(std::exp(x[2]), std::exp(x[3]), std::exp(x[4]));
}

namespace {
std::vector<Vector3> anchored_residual(const ReplayEngine& engine, const EffectSet& effects,
                                       double step_s) {
  ReplayOptions replay;
  replay.step_s = step_s;
  replay.anchor_pose = true;
  const ReplayResult r = engine.run(effects, replay);
  std::vector<Vector3> out;
  for (std::size_t k = 1; k < engine.log().size(); ++k)
    out.push_back(engine.log().nu[k] - r.measurement[k]);
  return out;
}
}  // namespace

double Identifier::chi2(const EffectSet& effects, const std::vector<char>& mask) const {
  std::vector<double> r;
  residuals(effects, mask, r);
  return sum_of_squares(r);
}

double Identifier::bic(double chi2_value, int parameters) const {
  return chi2_value + parameters * std::log(static_cast<double>(residual_count_));
}

Identifier::SetFit Identifier::fit(const std::vector<EffectKind>& kinds, const EffectSet& start,
                                   const std::vector<char>& mask) const {
  FitProblem problem;
  std::vector<double> p0;
  std::vector<std::size_t> sizes;
  for (EffectKind kind : kinds) {
    const Candidate& c = candidate(kind);
    const auto values = get_internal(start, kind);
    p0.insert(p0.end(), values.begin(), values.end());
    problem.lower.insert(problem.lower.end(), c.lower.begin(), c.lower.end());
    problem.upper.insert(problem.upper.end(), c.upper.begin(), c.upper.end());
    for (double s : c.scale) problem.step.push_back(0.1 * s);
    sizes.push_back(values.size());
  }
  auto unpack = [&kinds, &sizes, &start](const std::vector<double>& p) {
    EffectSet e = start;
    std::size_t offset = 0;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      std::vector<double> slice(p.begin() + static_cast<long>(offset),
                                p.begin() + static_cast<long>(offset + sizes[i]));
      set_internal(e, kinds[i], slice);
      offset += sizes[i];
    }
    return e;
  };
  problem.residuals = [&](const std::vector<double>& p, std::vector<double>& r) {
    residuals(unpack(p), mask, r);
  };
  SetFit out;
  if (p0.empty()) {
    out.effects = start;
    out.chi2 = chi2(start, mask);
    return out;
  }
  FitOptions fit_options;
  fit_options.max_iterations = 25;
  const FitResult result = levenberg_marquardt(problem, p0, fit_options);
  out.effects = unpack(result.params);
  out.chi2 = result.chi2;
  out.parameter_count = static_cast<int>(p0.size());
  out.covariance = result.covariance;
  return out;
}

Identifier::SetFit Identifier::fit_candidate(const std::vector<EffectKind>& chosen, EffectKind kind,
                                             const EffectSet& current,
                                             const std::vector<char>& mask) const {
  std::vector<EffectKind> kinds = chosen;
  kinds.push_back(kind);
  std::vector<EffectSet> starts;
  EffectSet start = current;
  const auto grid = start_grid(kind);
  if (!grid.empty()) {
    double best = chi2(current, mask);
    for (const auto& point : grid) {
      EffectSet trial = current;
      set_internal(trial, kind, point);
      const double value = chi2(trial, mask);
      if (value < best) {
        best = value;
        start = trial;
      }
    }
  }
  starts.push_back(start);
  if (kind == EffectKind::kStingerAsymmetry) {
    // Two variants (section 2.3.1 shows it submerged; a skewed mounting may also act raised).
    EffectSet both = start;
    both.asymmetry_when_raised = true;
    starts.push_back(both);
  }
  if (kind == EffectKind::kCurrent) {
    // Two readings of the logged velocity: over ground (INS) or through the water.
    EffectSet relative = start;
    relative.current_measured_relative = true;
    starts.push_back(relative);
  }
  SetFit best;
  bool have = false;
  for (const EffectSet& s : starts) {
    SetFit f = fit(kinds, s, mask);
    if (!have || f.chi2 < best.chi2) {
      best = f;
      have = true;
    }
  }
  return best;
}

Identification Identifier::run() {
  Identification out;
  out.residual_count = residual_count_;
  const EffectSet base = options_.base;
  use_wave_model(nullptr);
  const double chi2_white = chi2(base, all_);
  double wave_log_det = 0.0;  // sum of ln(S / sigma^2) over the residuals, wave model
  auto detect = [&](const EffectSet& effects) {
    wave_hull_effects_ = effects;
    const std::vector<Vector3> body = anchored_residual(engine_, effects, options_.step_s);
    std::vector<Vector3> residual = body;
    for (std::size_t i = 0; i < residual.size(); ++i)
      residual[i] = surge_sway_to_ned(residual[i], engine_.log().eta[i + 1].z());
    out.waves = detect_waves(residual, options_.noise_std, engine_.log().period_s);
    if (out.waves.detected && options_.detect_waves) {
      // Once the peak is known, the yaw wave's share of u, v is taken out before the fit.
      wave_frequency_rad_s_ = out.waves.natural_frequency_rad_s;
      residual = body;
      remove_yaw_wave_coupling(residual, engine_.log(), wave_frequency_rad_s_);
      for (std::size_t i = 0; i < residual.size(); ++i)
        residual[i] = surge_sway_to_ned(residual[i], engine_.log().eta[i + 1].z());
      refine_waves(out.waves, residual);
      wave_frequency_rad_s_ = out.waves.natural_frequency_rad_s;
    }
    use_wave_model(options_.detect_waves ? &out.waves : nullptr);
    wave_log_det = 0.0;
    if (wave_model_) {
      for (int j = 0; j < 3; ++j)
        wave_log_det += wave_filters_[static_cast<std::size_t>(j)].log_det_ratio();
    }
  };
  detect(base);
  out.chi2_base = chi2(base, all_);
  std::vector<EffectKind> chosen;
  EffectSet current = base;
  double chi2_current = out.chi2_base;
  int parameters = 0;
  // Materiality: an effect must explain a real share of what is left unexplained; a
  // fraction of the excess over the noise floor, never less than the noise floor's own
  // spread (sqrt(2N)), so that a small mis-modelling left over by a right effect is not
  // soaked up by a spurious second one.
  const double floor_spread = std::sqrt(2.0 * static_cast<double>(residual_count_));
  auto material = [&](double delta_chi2, double chi2_now) {
    const double excess =
        std::max(chi2_now - static_cast<double>(residual_count_), 3.0 * floor_spread);
    return delta_chi2 >= 0.2 * excess;
  };
  std::vector<double> chosen_round_bic;

  auto forward = [&]() {
    chosen.clear();
    current = base;
    chi2_current = out.chi2_base;
    parameters = 0;
    out.rounds.clear();
    while (static_cast<int>(chosen.size()) < options_.max_effects) {
      SelectionRound round;
      for (EffectKind kind : options_.library) {
        if (contains(chosen, kind)) continue;
        CandidateTrial trial;
        trial.kind = kind;
        const SetFit f = fit_candidate(chosen, kind, current, all_);
        trial.effects = f.effects;
        trial.delta_bic = bic(chi2_current, parameters) - bic(f.chi2, f.parameter_count);
        round.trials.push_back(trial);
      }
      std::vector<std::size_t> order(round.trials.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&round](std::size_t a, std::size_t b) {
        return round.trials[a].delta_bic > round.trials[b].delta_bic;
      });
      for (std::size_t index : order) {
        CandidateTrial& trial = round.trials[index];
        const int extra = static_cast<int>(candidate(trial.kind).neutral.size());
        const double delta_chi2 =
            trial.delta_bic + extra * std::log(static_cast<double>(residual_count_));
        if (trial.delta_bic <= options_.bic_threshold || !material(delta_chi2, chi2_current)) break;
        // Held-out check: refit the set plus this candidate on the training blocks only and
        // score the held-out blocks against the current set.
        std::vector<EffectKind> kinds = chosen;
        kinds.push_back(trial.kind);
        const SetFit trained = fit(kinds, trial.effects, train_);
        // With waves, the held-out blocks are scored on the residual itself: the wave model's
        // drift states slowly take up a constant offset, so later blocks would not show what
        // a real bias or force explains there.
        const bool wave_model = wave_model_;
        wave_model_ = false;
        trial.delta_chi2_holdout = chi2(current, holdout_) - chi2(trained.effects, holdout_);
        wave_model_ = wave_model;
        if (trial.delta_chi2_holdout <= 0.0 && holdout_count_ > 0) {
          out.notes.push_back(candidate(trial.kind).name +
                              " rejected: it does not improve the held-out blocks");
          continue;
        }
        round.chosen = static_cast<int>(index);
        break;
      }
      out.rounds.push_back(round);
      if (round.chosen < 0) break;
      const CandidateTrial& winner = round.trials[static_cast<std::size_t>(round.chosen)];
      chosen.push_back(winner.kind);
      current = winner.effects;
      parameters += static_cast<int>(candidate(winner.kind).neutral.size());
      chi2_current = chi2(current, all_);
      chosen_round_bic.push_back(winner.delta_bic);
    }
  };
  forward();

  // Re-examine the waves on the residual of the chosen effects: the first look also saw what
  // those effects left (a large deterministic residual can hide the peak, and it biases the
  // wave model's estimate). Waves found only now: repeat the selection under the wave model.
  if (!chosen.empty() && options_.detect_waves) {
    const bool had_waves = wave_model_;
    detect(current);
    if (wave_model_ && !had_waves) {
      out.notes.push_back(
          "waves found in the residual of the first selection; selection repeated with the "
          "wave model");
      out.chi2_base = chi2(base, all_);
      forward();
      if (!chosen.empty()) detect(current);
    }
  }

  // Backward check: every chosen effect must still pay for itself with the others refitted.
  std::vector<double> removal_bic(chosen.size(), 0.0);
  for (bool changed = true; changed && !chosen.empty();) {
    changed = false;
    const SetFit full = fit(chosen, current, all_);
    current = full.effects;
    const double bic_full = bic(full.chi2, full.parameter_count);
    removal_bic.assign(chosen.size(), 0.0);
    std::size_t weakest = 0;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      std::vector<EffectKind> rest = chosen;
      rest.erase(rest.begin() + static_cast<long>(i));
      EffectSet without = current;
      clear_effect(without, chosen[i]);
      const SetFit reduced = fit(rest, without, all_);
      removal_bic[i] = bic(reduced.chi2, reduced.parameter_count) - bic_full;
      if (removal_bic[i] < removal_bic[weakest]) weakest = i;
    }
    if (chosen.size() > 1 && removal_bic[weakest] <= options_.bic_threshold) {
      out.notes.push_back(candidate(chosen[weakest]).name +
                          " dropped by the backward check (removing it costs only " +
                          std::to_string(removal_bic[weakest]) + " BIC)");
      clear_effect(current, chosen[weakest]);
      chosen.erase(chosen.begin() + static_cast<long>(weakest));
      changed = true;
    }
  }

  // The wave drift (eq. 3.6) is a slowly varying force in NED: over a log it wanders like a
  // world force of the size of its excursion, and the two cannot be told apart. With waves
  // found, a world force within the drift's expected excursion (3 sqrt(q T) for the
  // simulator's drift intensity) is attributed to the drift.
  if (wave_model_ && contains(chosen, EffectKind::kWorldForce)) {
    const double bound =
        3.0 * std::sqrt(options_.wave_drift_reference_N2_s * engine_.log().duration_s());
    const double force = std::hypot(current.world_force_north_N, current.world_force_east_N);
    if (force < bound) {
      out.notes.push_back("world_force of " + std::to_string(force) +
                          " N attributed to the wave drift (within its expected excursion of " +
                          std::to_string(bound) + " N)");
      clear_effect(current, EffectKind::kWorldForce);
      chosen.erase(std::find(chosen.begin(), chosen.end(), EffectKind::kWorldForce));
      removal_bic.assign(chosen.size(), 0.0);
      if (chosen.size() > 1) {
        // The others' evidence, recomputed without the world force.
        const SetFit full = fit(chosen, current, all_);
        current = full.effects;
        for (std::size_t i = 0; i < chosen.size(); ++i) {
          std::vector<EffectKind> rest = chosen;
          rest.erase(rest.begin() + static_cast<long>(i));
          EffectSet without = current;
          clear_effect(without, chosen[i]);
          const SetFit reduced = fit(rest, without, all_);
          removal_bic[i] =
              bic(reduced.chi2, reduced.parameter_count) - bic(full.chi2, full.parameter_count);
        }
      }
    }
  }

  // Final fit with covariance for the confidence intervals.
  SetFit final_fit = fit(chosen, current, all_);
  current = final_fit.effects;
  out.fitted = current;
  out.chi2_fitted = chosen.empty() ? out.chi2_base : final_fit.chi2;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const std::size_t size = candidate(chosen[i]).neutral.size();
    std::vector<std::vector<double>> cov(size, std::vector<double>(size, 0.0));
    for (std::size_t a = 0; a < size; ++a)
      for (std::size_t b = 0; b < size; ++b)
        if (offset + a < final_fit.covariance.size())
          cov[a][b] = final_fit.covariance[offset + a][offset + b];
    offset += size;
    FoundEffect found;
    found.kind = chosen[i];
    found.params = public_params(current, chosen[i], cov);
    found.delta_bic = chosen.size() == 1
                          ? bic(out.chi2_base, 0) - bic(final_fit.chi2, final_fit.parameter_count)
                          : removal_bic[i];
    out.effects.push_back(found);
  }

  // Separability: a candidate that, swapped in for a chosen effect, explains the data within
  // the margin cannot be told apart from it on this log.
  const double bic_final = bic(out.chi2_fitted, final_fit.parameter_count);
  std::vector<FoundEffect> alternatives;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    for (EffectKind kind : options_.library) {
      if (contains(chosen, kind)) continue;
      // Screen with the round in which the chosen effect entered.
      bool close = false;
      for (const SelectionRound& round : out.rounds) {
        if (round.chosen < 0) continue;
        const CandidateTrial& winner = round.trials[static_cast<std::size_t>(round.chosen)];
        if (winner.kind != chosen[i]) continue;
        for (const CandidateTrial& t : round.trials)
          if (t.kind == kind &&
              t.delta_bic >= winner.delta_bic - 3.0 * options_.separability_margin)
            close = true;
      }
      if (!close) continue;
      std::vector<EffectKind> swapped = chosen;
      swapped[i] = kind;
      EffectSet start = current;
      clear_effect(start, chosen[i]);
      std::vector<EffectKind> rest = chosen;
      rest.erase(rest.begin() + static_cast<long>(i));
      const SetFit alt = fit_candidate(rest, kind, start, all_);
      const double bic_alt = bic(alt.chi2, alt.parameter_count);
      if (bic_alt - bic_final < options_.separability_margin) {
        std::ostringstream note;
        note << candidate(chosen[i]).name << " <-> " << candidate(kind).name << " (BIC "
             << bic_alt - bic_final << " apart)";
        out.alternatives.push_back(note.str());
        FoundEffect found;
        found.kind = kind;
        found.params = public_params(alt.effects, kind, {});
        found.delta_bic = bic(out.chi2_base, 0) - bic_alt;
        alternatives.push_back(found);
      }
    }
  }
  if (wave_model_) {
    // Waves: the wave-plus-noise likelihood against white noise alone, on the fitted effects.
    const bool keep = wave_model_;
    use_wave_model(nullptr);
    const double white = chi2(current, all_);
    use_wave_model(keep ? &out.waves : nullptr);
    FoundEffect found;
    found.kind = EffectKind::kWaves;
    const WaveDetection& w = out.waves;
    out.fitted.wave_gain_north = w.gain.x();
    out.fitted.wave_gain_east = w.gain.y();
    out.fitted.wave_gain_yaw = w.gain.z();
    out.fitted.wave_natural_frequency = w.natural_frequency_rad_s;
    out.fitted.wave_damping = w.damping;
    // 95 % intervals from the likelihood's curvature, in log space (positive parameters).
    found.params.names = {"gain_north", "gain_east", "gain_yaw", "natural_frequency_rad_s",
                          "damping"};
    found.params.values = {w.gain.x(), w.gain.y(), w.gain.z(), w.natural_frequency_rad_s,
                           w.damping};
    const std::array<double, 5> log_std{w.log_std[2], w.log_std[3], w.log_std[4], w.log_std[0],
                                        w.log_std[1]};
    for (std::size_t i = 0; i < 5; ++i) {
      found.params.ci_low.push_back(found.params.values[i] * std::exp(-1.959964 * log_std[i]));
      found.params.ci_high.push_back(found.params.values[i] * std::exp(1.959964 * log_std[i]));
    }
    found.delta_bic = white - (out.chi2_fitted + wave_log_det) -
                      5.0 * std::log(static_cast<double>(residual_count_));
    out.effects.push_back(found);
    (void)chi2_white;
  }
  if (chosen.empty() && !wave_model_) {
    out.verdict = "no_missing_effect";
  } else if (!alternatives.empty()) {
    out.verdict = "not_separable";
    for (auto& a : alternatives) out.effects.push_back(a);
  } else {
    out.verdict = "effects_found";
  }
  return out;
}

}  // namespace usv::simgap
