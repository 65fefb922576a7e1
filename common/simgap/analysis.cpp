#include "simgap/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/angles.hpp"

namespace usv::simgap {

namespace {

double chi2_survival(double q, int dof) {
  // Wilson-Hilferty: (Q/k)^(1/3) is close to normal with mean 1 - 2/(9k), var 2/(9k).
  const double k = static_cast<double>(dof);
  const double z = (std::cbrt(q / k) - (1.0 - 2.0 / (9.0 * k))) / std::sqrt(2.0 / (9.0 * k));
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

std::vector<std::string> regime_labels(const Log& log, const AnalysisOptions& o) {
  std::vector<std::string> labels(log.size());
  double last_change = -1e9;
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (k > 0 && (log.demand[k] - log.demand[k - 1]).cwiseAbs().maxCoeff() > 1e-6)
      last_change = log.t_s[k];
    if (k > 0 && log.stinger[k] != log.stinger[k - 1]) last_change = log.t_s[k];
    std::string label = log.stinger[k] ? "submerged" : "raised";
    const double x = log.demand[k].x();
    label += x > 1.0 ? " forward" : (x < -1.0 ? " reversing" : " idle");
    label += std::abs(log.nu[k].z()) > o.turning_rate ? " turning" : " straight";
    label += log.t_s[k] - last_change < o.transient_s ? " transient" : " steady";
    labels[k] = label;
  }
  return labels;
}

// The dominant word of each regime dimension over [a, b).
std::string dominant_regime(const std::vector<std::string>& labels, std::size_t a, std::size_t b) {
  std::array<std::map<std::string, int>, 4> counts;
  for (std::size_t k = a; k < b; ++k) {
    std::size_t start = 0;
    for (int d = 0; d < 4; ++d) {
      const std::size_t end = labels[k].find(' ', start);
      counts[d]
            [labels[k].substr(start, end == std::string::npos ? std::string::npos : end - start)]++;
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  std::string out;
  for (int d = 0; d < 4; ++d) {
    std::string best;
    int best_count = -1;
    for (const auto& [word, count] : counts[d])
      if (count > best_count) {
        best = word;
        best_count = count;
      }
    if (!best.empty()) out += (out.empty() ? "" : " ") + best;
  }
  return out;
}

}  // namespace

Whiteness whiteness(const std::vector<double>& x, int lags) {
  Whiteness w;
  w.lags = lags;
  const std::size_t n = x.size();
  if (n <= static_cast<std::size_t>(lags) + 2) return w;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  double c0 = 0.0;
  for (double v : x) c0 += (v - mean) * (v - mean);
  if (c0 <= 0.0) return w;
  double q = 0.0;
  for (int lag = 1; lag <= lags; ++lag) {
    double c = 0.0;
    for (std::size_t k = static_cast<std::size_t>(lag); k < n; ++k)
      c += (x[k] - mean) * (x[k - static_cast<std::size_t>(lag)] - mean);
    const double rho = c / c0;
    if (lag == 1) w.lag1 = rho;
    q += rho * rho / static_cast<double>(n - static_cast<std::size_t>(lag));
  }
  const double nd = static_cast<double>(n);
  w.ljung_box = nd * (nd + 2.0) * q;
  w.p_value = chi2_survival(w.ljung_box, lags);
  return w;
}

ResidualAnalysis analyse(const ReplayEngine& engine, const EffectSet& effects,
                         const AnalysisOptions& o) {
  const Log& log = engine.log();
  const std::size_t n = log.size();
  ResidualAnalysis a;
  a.t_s = log.t_s;
  ReplayOptions free_run;
  free_run.step_s = o.step_s;
  ReplayOptions anchored = free_run;
  anchored.anchor_pose = true;
  ReplayOptions k_step = free_run;
  k_step.reinit_every = std::max(1, o.k_step);
  const ReplayResult r_free = engine.run(effects, free_run);
  const ReplayResult r_anchor = engine.run(effects, anchored);
  const ReplayResult r_k = engine.run(effects, k_step);
  a.open_loop.resize(n);
  a.anchored.resize(n);
  a.k_step.resize(n);
  a.position_error.resize(n);
  a.simulated_open_loop = r_free.measurement;
  a.simulated_eta = r_free.eta;
  double su[3] = {0, 0, 0};
  double spos = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    a.open_loop[k] = log.nu[k] - r_free.measurement[k];
    a.anchored[k] = log.nu[k] - r_anchor.measurement[k];
    a.k_step[k] = log.nu[k] - r_k.measurement[k];
    a.position_error[k] =
        std::hypot(log.eta[k].x() - r_free.eta[k].x(), log.eta[k].y() - r_free.eta[k].y());
    for (int j = 0; j < 3; ++j) su[j] += a.open_loop[k][j] * a.open_loop[k][j];
    spos += a.position_error[k] * a.position_error[k];
  }
  const double nd = static_cast<double>(std::max<std::size_t>(n, 1));
  a.gap = Gap{std::sqrt(su[0] / nd), std::sqrt(su[1] / nd), std::sqrt(su[2] / nd),
              std::sqrt(spos / nd)};
  for (int j = 0; j < 3; ++j) {
    double s = 0.0;
    for (std::size_t k = 1; k < n; ++k) s += std::pow(a.anchored[k][j] / o.noise_std[j], 2);
    a.chi2_per_sample[static_cast<std::size_t>(j)] = s / std::max(1.0, nd - 1.0);
  }

  // Regimes.
  a.regime = regime_labels(log, o);
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t k = 1; k < n; ++k) {
    std::size_t start = 0;
    // Each sample counts in every one of its regime words (raised, reversing, ...).
    while (true) {
      const std::size_t end = a.regime[k].find(' ', start);
      members[a.regime[k].substr(start, end == std::string::npos ? std::string::npos : end - start)]
          .push_back(k);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  for (const char* name : {"raised", "submerged", "forward", "reversing", "idle", "turning",
                           "straight", "steady", "transient"}) {
    auto it = members.find(name);
    if (it == members.end() || it->second.empty()) continue;
    RegimeStats stats;
    stats.regime = name;
    stats.samples = it->second.size();
    for (int j = 0; j < 3; ++j) {
      double m1 = 0, m2 = 0, o1 = 0, o2 = 0;
      for (std::size_t k : it->second) {
        m1 += a.k_step[k][j];
        m2 += a.k_step[k][j] * a.k_step[k][j];
        o1 += a.anchored[k][j];
        o2 += a.anchored[k][j] * a.anchored[k][j];
      }
      const double c = static_cast<double>(it->second.size());
      stats.k_step[static_cast<std::size_t>(j)] = {m1 / c, std::sqrt(m2 / c)};
      stats.open_loop[static_cast<std::size_t>(j)] = {o1 / c, std::sqrt(o2 / c)};
    }
    a.regimes.push_back(stats);
  }

  // Windows: chi2 per sample of the anchored residual against the noise floor.
  const auto window =
      static_cast<std::size_t>(std::max(1.0, std::round(o.window_s / log.period_s)));
  for (int j = 0; j < 3; ++j) {
    bool open = false;
    FlaggedWindow current;
    double chi2_sum = 0.0;
    std::size_t chi2_count = 0;
    std::size_t open_from = 0;
    for (std::size_t w0 = 1; w0 < n; w0 += window) {
      const std::size_t w1 = std::min(n, w0 + window);
      double s = 0.0;
      for (std::size_t k = w0; k < w1; ++k) s += std::pow(a.anchored[k][j] / o.noise_std[j], 2);
      const double count = static_cast<double>(w1 - w0);
      const bool flagged = s / count > 1.0 + o.flag_sigma * std::sqrt(2.0 / count);
      // A flagged run is cut where the Stinger state changes, so that each window names one
      // model (raised or submerged).
      if (open && flagged && log.stinger[w0] != log.stinger[open_from]) {
        current.chi2_per_sample = chi2_sum / static_cast<double>(chi2_count);
        current.regime = dominant_regime(a.regime, open_from, w0);
        a.windows.push_back(current);
        open = false;
      }
      if (flagged && !open) {
        open = true;
        open_from = w0;
        current = FlaggedWindow{};
        current.state = kStateNames[static_cast<std::size_t>(j)];
        current.t0 = log.t_s[w0 - 1];
        chi2_sum = 0.0;
        chi2_count = 0;
      }
      if (flagged) {
        chi2_sum += s;
        chi2_count += w1 - w0;
        current.t1 = log.t_s[w1 - 1];
      }
      if (open && (!flagged || w1 == n)) {
        current.chi2_per_sample = chi2_sum / static_cast<double>(chi2_count);
        const std::size_t close_at = flagged ? w1 : w0;
        current.regime = dominant_regime(a.regime, open_from, close_at);
        a.windows.push_back(current);
        open = false;
      }
    }
  }
  std::sort(a.windows.begin(), a.windows.end(),
            [](const FlaggedWindow& x, const FlaggedWindow& y) { return x.t0 < y.t0; });

  // Whiteness of the normalised anchored residual and cross-correlation with the demands.
  for (int j = 0; j < 3; ++j) {
    std::vector<double> series;
    series.reserve(n);
    for (std::size_t k = 1; k < n; ++k) series.push_back(a.anchored[k][j] / o.noise_std[j]);
    a.whiteness[static_cast<std::size_t>(j)] = whiteness(series, 20);
    double mean_e = 0.0;
    for (double v : series) mean_e += v;
    mean_e /= static_cast<double>(series.size());
    double var_e = 0.0;
    for (double v : series) var_e += (v - mean_e) * (v - mean_e);
    for (int d = 0; d < 3; ++d) {
      std::vector<double> demand;
      demand.reserve(n);
      for (std::size_t k = 1; k < n; ++k) demand.push_back(log.demand[k][d]);
      double mean_d = 0.0;
      for (double v : demand) mean_d += v;
      mean_d /= static_cast<double>(demand.size());
      double var_d = 0.0;
      for (double v : demand) var_d += (v - mean_d) * (v - mean_d);
      CrossCorrelation best;
      if (var_d > 0.0 && var_e > 0.0) {
        for (int lag = 0; lag <= o.max_lag; ++lag) {
          double c = 0.0;
          for (std::size_t k = static_cast<std::size_t>(lag); k < series.size(); ++k)
            c += (series[k] - mean_e) * (demand[k - static_cast<std::size_t>(lag)] - mean_d);
          const double rho = c / std::sqrt(var_e * var_d);
          if (std::abs(rho) > std::abs(best.peak)) best = {rho, lag * log.period_s};
        }
      }
      a.cross[static_cast<std::size_t>(j)][static_cast<std::size_t>(d)] = best;
    }
  }
  return a;
}

}  // namespace usv::simgap
