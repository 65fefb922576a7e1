#pragma once
// Order statistics. The one quantile of the project: campaign summaries and every benchmark's
// percentiles go through quantile_of_sorted(), so that their p50 / p95 / p99 mean the same.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace usv::core {

/// The q-quantile (q in [0, 1]) of values sorted ascending, by linear interpolation between the
/// order statistics at positions floor and ceil of q * (n - 1); 0 for no values.
inline double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (position - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// The q-quantile of values in any order (sorts a copy).
inline double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return quantile_of_sorted(values, q);
}

}  // namespace usv::core
