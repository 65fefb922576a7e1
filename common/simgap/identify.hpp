#pragma once
// Naming the missing effect(s) (issue step 3) and fitting them (step 4).
//
// The fit works on the output-error residual of the velocities: the log's demands and
// Stinger column are replayed through the model with the candidate effects, the pose
// anchored to the logged (noise-free) pose, and the simulated velocity measurement is
// compared with the logged one, each state divided by its measurement noise (table 3.1, the
// known floor). With the right model that residual is the white noise of eq. 3.4, its
// chi-square about one per sample, and
//   BIC = chi2 + k ln N            (Gaussian likelihood with the known noise, k parameters)
// decides: effects are added greedily while the best candidate lowers the BIC by more than
// a threshold and also improves held-out data (alternate time blocks: fit on the even ones,
// score the odd ones); each chosen effect is then checked backwards (removing it must cost
// more than the threshold). When another candidate explains the data within a margin of a
// chosen one, the log cannot tell them apart: the verdict is not_separable, naming both.
#include <array>
#include <string>
#include <vector>

#include "simgap/effects.hpp"
#include "simgap/fit.hpp"
#include "simgap/replay.hpp"
#include "simgap/waves.hpp"

namespace usv::simgap {

struct IdentifyOptions {
  Vector3 noise_std{0.01, 0.01, 0.002};  // table 3.1 sigma_w: m/s, m/s, rad/s
  double bic_threshold = 10.0;           // minimum BIC drop to accept an effect
  double separability_margin = 10.0;     // an alternative within this BIC is not told apart
  int max_effects = 3;
  double holdout_block_s = 60.0;  // alternate blocks: even fit, odd held out
  std::vector<EffectKind> library{EffectKind::kActuatorDelay,    EffectKind::kActuatorLag,
                                  EffectKind::kWorldForce,       EffectKind::kCurrent,
                                  EffectKind::kStingerAsymmetry, EffectKind::kInertiaMismatch,
                                  EffectKind::kVelocityBias};
  double step_s = 0.01;
  /// Look for waves (a narrow-band peak in the residual) and, when found, judge the
  /// deterministic candidates by the innovations of the wave-plus-noise Kalman filter.
  bool detect_waves = true;
  /// Intensity of the wave drift's white noise (eq. 3.6) assumed in the wave model (the
  /// thesis gives none): ten times the simulator's choice, so that a drift of a few tens of
  /// N over a test day is not taken for a world force [N^2/s, N^2/s, N^2 m^2/s].
  Vector3 wave_drift_intensity{5.0, 5.0, 0.2};
  /// The drift intensity a world force is compared against (the simulator's) [N^2/s].
  double wave_drift_reference_N2_s = 0.5;
  /// The model's effects as given (e.g. an effects file under test); candidates are added
  /// on top of them.
  EffectSet base;
};

/// One candidate tried in one greedy round.
struct CandidateTrial {
  EffectKind kind;
  double delta_bic = 0.0;           // BIC(current set) - BIC(set + candidate), all data
  double delta_chi2_holdout = 0.0;  // chi2 drop on held-out blocks with the training fit
  EffectSet effects;                // the joint fit of the set plus this candidate
};

struct SelectionRound {
  std::vector<CandidateTrial> trials;
  int chosen = -1;  // index into trials, -1 when none passed
};

struct FoundEffect {
  EffectKind kind;
  PublicParams params;
  double delta_bic = 0.0;  // BIC without this effect minus BIC with it (others refitted)
};

struct Identification {
  std::string verdict;  // "effects_found", "no_missing_effect", "not_separable"
  std::vector<FoundEffect> effects;
  std::vector<std::string> alternatives;  // for not_separable: "a <-> b" pairs
  EffectSet fitted;                       // the accepted effects with their fitted values
  double chi2_base = 0.0;
  double chi2_fitted = 0.0;
  std::size_t residual_count = 0;
  std::vector<SelectionRound> rounds;
  std::vector<std::string> notes;  // backward-check and separability decisions, for the report
  WaveDetection waves;             // the wave peak test (detected or not)
};

class Identifier {
 public:
  Identifier(const ReplayEngine& engine, const IdentifyOptions& options);

  Identification run();

  /// Joint fit of the effects in `kinds` starting from `start` (other effects fixed), on the
  /// samples where `mask` is 1. Returns the fitted set and its chi-square on that mask.
  struct SetFit {
    EffectSet effects;
    double chi2 = 0.0;
    int parameter_count = 0;
    std::vector<std::vector<double>> covariance;
  };
  SetFit fit(const std::vector<EffectKind>& kinds, const EffectSet& start,
             const std::vector<char>& mask) const;
  /// Chi-square of an effect set on a mask.
  double chi2(const EffectSet& effects, const std::vector<char>& mask) const;
  /// Whitened anchored residuals on a mask (appended in sample order, u v r per sample).
  void residuals(const EffectSet& effects, const std::vector<char>& mask,
                 std::vector<double>& out) const;

  const std::vector<char>& all_samples() const { return all_; }
  const std::vector<char>& training_samples() const { return train_; }
  const std::vector<char>& holdout_samples() const { return holdout_; }
  /// Switch the wave-plus-noise whitening on (from a detection) or off (nullptr).
  void use_wave_model(const WaveDetection* waves);

 private:
  SetFit fit_candidate(const std::vector<EffectKind>& chosen, EffectKind candidate,
                       const EffectSet& current, const std::vector<char>& mask) const;
  double bic(double chi2_value, int parameters) const;
  WaveChannel wave_channel(int state, double omega, double lambda, double gain) const;
  void refine_waves(WaveDetection& waves, const std::vector<Vector3>& residual) const;

  const ReplayEngine& engine_;
  IdentifyOptions options_;
  std::vector<char> all_;
  std::vector<char> train_;
  std::vector<char> holdout_;
  std::size_t residual_count_ = 0;
  std::size_t holdout_count_ = 0;
  bool wave_model_ = false;
  EffectSet wave_hull_effects_;  // effects whose hull the wave model uses
  std::array<WaveInnovationFilter, 3> wave_filters_;
  std::vector<char> wave_modes_;
  double wave_frequency_rad_s_ = 0.0;  // the wave band of the yaw-coupling correction  // Stinger
                                       // state over the period after each residual sample
};

}  // namespace usv::simgap
