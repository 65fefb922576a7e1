#pragma once
// Localising the disagreement (issue steps 1 and 2): residuals per state, open loop and
// k-step re-initialised, their statistics by regime and by time window, whiteness and
// cross-correlation with each demand.
#include <array>
#include <string>
#include <vector>

#include "simgap/effects.hpp"
#include "simgap/replay.hpp"

namespace usv::simgap {

inline const std::array<const char*, 3> kStateNames{"u", "v", "r"};
inline const std::array<const char*, 3> kDemandNames{"tau_x", "tau_y", "tau_n"};

struct AnalysisOptions {
  Vector3 noise_std{0.01, 0.01, 0.002};  // table 3.1: the known floor
  int k_step = 30;                       // re-initialise every k samples (3 s at 10 Hz)
  double window_s = 30.0;                // localisation windows
  double flag_sigma = 4.0;               // a window is flagged when chi2/n exceeds
                                         // 1 + flag_sigma sqrt(2/n)
  double transient_s = 10.0;             // "transient" for this long after a demand change
  double turning_rate = 0.03;            // |r| above this [rad/s] is "turning"
  int max_lag = 50;                      // cross-correlation lags [samples]
  double step_s = 0.01;
};

/// Gap between simulation and measurement: RMS of the open-loop residual.
struct Gap {
  double u = 0.0;      // m/s
  double v = 0.0;      // m/s
  double r = 0.0;      // rad/s
  double pos_m = 0.0;  // RMS of the horizontal position error
};

struct StateStats {
  double mean = 0.0;
  double rms = 0.0;
};

struct RegimeStats {
  std::string regime;
  std::size_t samples = 0;
  std::array<StateStats, 3> k_step{};     // k-step residual
  std::array<StateStats, 3> open_loop{};  // output-error residual (pose anchored)
};

struct FlaggedWindow {
  std::string state;
  double t0 = 0.0;
  double t1 = 0.0;
  std::string regime;  // dominant regime, e.g. "submerged reversing turning transient"
  double chi2_per_sample = 0.0;
};

struct Whiteness {
  double lag1 = 0.0;       // autocorrelation at lag 1
  double ljung_box = 0.0;  // Q over `lags` lags
  int lags = 20;
  double p_value = 1.0;  // of Q under whiteness (chi-square, `lags` dof)
};

struct CrossCorrelation {
  double peak = 0.0;   // largest |normalised cross-correlation|, demand leading
  double lag_s = 0.0;  // at this lag
};

struct ResidualAnalysis {
  std::vector<double> t_s;
  std::vector<Vector3> open_loop;            // measured - simulated, free open loop
  std::vector<Vector3> anchored;             // measured - simulated, pose anchored (fit residual)
  std::vector<Vector3> k_step;               // measured - k-step prediction
  std::vector<double> position_error;        // open loop, horizontal [m]
  std::vector<Vector3> simulated_open_loop;  // simulated velocity measurement (open loop)
  std::vector<Vector3> simulated_eta;        // simulated pose (open loop)
  std::vector<std::string> regime;           // per sample
  Gap gap;
  std::array<double, 3> chi2_per_sample{};  // anchored residual / noise floor
  std::vector<RegimeStats> regimes;
  std::vector<FlaggedWindow> windows;
  std::array<Whiteness, 3> whiteness{};
  std::array<std::array<CrossCorrelation, 3>, 3> cross{};  // [state][demand]
};

ResidualAnalysis analyse(const ReplayEngine& engine, const EffectSet& effects,
                         const AnalysisOptions& options = {});

/// Ljung-Box statistic of a series over `lags` lags, and its p-value.
Whiteness whiteness(const std::vector<double>& series, int lags);

}  // namespace usv::simgap
