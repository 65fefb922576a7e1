#include "simgap/identify.hpp"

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
    for (int j = 0; j < 3; ++j) {
      series[j].resize(log.size() - 1);
      for (std::size_t k = 1; k < log.size(); ++k)
        series[j][k - 1] = log.nu[k][j] - result.measurement[k][j];
      wave_filters_[static_cast<std::size_t>(j)].whiten(series[j], white[j]);
    }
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
  // Hull inertia and low-speed time constant per state, weighted by the time spent in each
  // Stinger state (the drift responds through them).
  const Log& log = engine_.log();
  const double submerged =
      static_cast<double>(std::count(log.stinger.begin(), log.stinger.end(), 1)) /
      static_cast<double>(std::max<std::size_t>(1, log.size()));
  // The hull as currently fitted (an inertia mismatch changes the masses the waves act on).
  const model::VesselParams hull = apply_to_vessel(engine_.vessel(), wave_hull_effects_);
  const auto& r = hull.raised;
  const auto& s = hull.submerged;
  auto mix = [submerged](double a, double b) { return (1.0 - submerged) * a + submerged * b; };
  const double inertia[3] = {mix(r.m, s.m), mix(r.m, s.m), mix(r.I_z, s.I_z)};
  const double damping[3] = {-mix(r.X_u, s.X_u), -mix(r.Y_v, s.Y_v), -mix(r.N_r, s.N_r)};
  WaveChannel channel;
  channel.natural_frequency_rad_s = omega;
  channel.damping = lambda;
  channel.velocity_gain = gain;
  channel.drift_intensity = options_.wave_drift_intensity[j];
  channel.inertia = inertia[j];
  channel.time_constant_s = inertia[j] / std::max(damping[j], 1e-6);
  channel.noise_std = options_.noise_std[j];
  return channel;
}

void Identifier::use_wave_model(const WaveDetection* waves) {
  wave_model_ = waves != nullptr && waves->detected;
  if (!wave_model_) return;
  const Log& log = engine_.log();
  for (int j = 0; j < 3; ++j) {
    wave_filters_[static_cast<std::size_t>(j)] = WaveInnovationFilter(
        wave_channel(j, waves->natural_frequency_rad_s, waves->damping, waves->velocity_gain[j]),
        log.period_s, log.size() - 1);
  }
}

void Identifier::refine_waves(WaveDetection& waves, const std::vector<Vector3>& residual) const {
  // Maximum likelihood on a grid around the periodogram's estimate: the innovations'
  // -2 ln L = sum nu^2 / S + sum ln S per state; omega and lambda shared, G per state.
  const Log& log = engine_.log();
  std::array<std::vector<double>, 3> series;
  for (int j = 0; j < 3; ++j)
    for (const auto& e : residual) series[static_cast<std::size_t>(j)].push_back(e[j]);
  double best_total = 1e300;
  WaveDetection best = waves;
  std::vector<double> white;
  const double w0 = waves.natural_frequency_rad_s;
  for (double omega : {w0 - 0.03, w0, w0 + 0.03}) {
    for (double lambda : {0.03, 0.05, 0.07, 0.1, 0.14, 0.2, 0.3}) {
      double total = 0.0;
      Vector3 gains = Vector3::Zero();
      for (int j = 0; j < 3; ++j) {
        // The periodogram's gain scales with sqrt(lambda) for a given peak height.
        const double g0 = waves.velocity_gain[j] * std::sqrt(lambda / waves.damping);
        double best_j = 1e300;
        for (double scale : {0.5, 0.75, 1.0, 1.4, 2.0}) {
          const WaveInnovationFilter filter(wave_channel(j, omega, lambda, g0 * scale),
                                            log.period_s, residual.size());
          filter.whiten(series[static_cast<std::size_t>(j)], white);
          const double value = sum_of_squares(white) + filter.log_det_ratio();
          if (value < best_j) {
            best_j = value;
            gains[j] = g0 * scale;
          }
        }
        total += best_j;
      }
      if (total < best_total) {
        best_total = total;
        best.natural_frequency_rad_s = omega;
        best.damping = lambda;
        best.velocity_gain = gains;
      }
    }
  }
  // Refinement: golden-section searches, per-state gains inside each (omega, lambda)
  // evaluation, then lambda and omega in turn (the grid is coarse).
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
  auto profile = [&](double omega, double lambda, Vector3& gains) {
    double total = 0.0;
    for (int j = 0; j < 3; ++j) {
      auto cost = [&](double log_gain) {
        const WaveInnovationFilter filter(wave_channel(j, omega, lambda, std::exp(log_gain)),
                                          log.period_s, residual.size());
        filter.whiten(series[static_cast<std::size_t>(j)], white);
        return sum_of_squares(white) + filter.log_det_ratio();
      };
      const double centre =
          std::log(std::max(best.velocity_gain[j], 1e-9) * std::sqrt(lambda / best.damping));
      const double g = golden(cost, centre - 0.4, centre + 0.4, 10);
      gains[j] = std::exp(g);
      total += cost(g);
    }
    return total;
  };
  for (int pass = 0; pass < 2; ++pass) {
    Vector3 gains;
    const double omega = best.natural_frequency_rad_s;
    const double log_lambda = golden([&](double l) { return profile(omega, std::exp(l), gains); },
                                     std::log(best.damping) - 0.5, std::log(best.damping) + 0.5, 8);
    best.damping = std::exp(log_lambda);
    const double omega_best = golden([&](double w) { return profile(w, best.damping, gains); },
                                     omega - 0.03, omega + 0.03, 6);
    best.natural_frequency_rad_s = omega_best;
    profile(best.natural_frequency_rad_s, best.damping, gains);
    best.velocity_gain = gains;
  }
  waves = best;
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
    const std::vector<Vector3> residual = anchored_residual(engine_, effects, options_.step_s);
    out.waves = detect_waves(residual, options_.noise_std, engine_.log().period_s);
    if (out.waves.detected && options_.detect_waves) refine_waves(out.waves, residual);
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
    const double mass = engine_.vessel().raised.m * current.m_scale;
    const double gain = 0.5 * (wave_force_gain(w.velocity_gain.x(), mass) +
                               wave_force_gain(w.velocity_gain.y(), mass));
    out.fitted.wave_gain = gain;
    out.fitted.wave_natural_frequency = w.natural_frequency_rad_s;
    out.fitted.wave_damping = w.damping;
    // Intervals: the frequency to the periodogram's resolution and half the peak's half-width,
    // the gain and damping from the spread of the per-state estimates (rough).
    const double spread = std::abs(wave_force_gain(w.velocity_gain.x(), mass) -
                                   wave_force_gain(w.velocity_gain.y(), mass));
    found.params.names = {"gain", "natural_frequency_rad_s", "damping"};
    found.params.values = {gain, w.natural_frequency_rad_s, w.damping};
    const double half_width = w.damping * w.natural_frequency_rad_s;
    found.params.ci_low = {std::max(0.0, gain - 2.0 * spread),
                           w.natural_frequency_rad_s - half_width, 0.5 * w.damping};
    found.params.ci_high = {gain + 2.0 * spread, w.natural_frequency_rad_s + half_width,
                            2.0 * w.damping};
    found.delta_bic = white - (out.chi2_fitted + wave_log_det) -
                      3.0 * std::log(static_cast<double>(residual_count_));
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
