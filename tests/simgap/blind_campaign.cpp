// The larger blind campaign (label `long`): 900 s logs like the sample logs; prints the
// confusion matrix (hidden vs named), parameter accuracy and the gap ratio, and checks the
// issue's targets: >= 95 % of singles and >= 80 % of pairs named right, >= 95 % of nulls
// no_missing_effect, parameters within tolerance, gap after <= 50 % of before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

#include "blind_cases.hpp"

using namespace usv::simgap;

namespace {
int env_int(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}
}  // namespace

TEST(BlindCampaign, MeetsTheIssueTargets) {
  const auto vessel = usv::model::load_vessel(blind::kVesselFile);
  const int nulls = env_int("SIMGAP_BLIND_NULLS", 20);
  const int singles = env_int("SIMGAP_BLIND_SINGLES", 80);
  const int pairs = env_int("SIMGAP_BLIND_PAIRS", 30);
  const double duration = env_int("SIMGAP_BLIND_DURATION_S", 900);
  std::map<std::string, std::map<std::string, int>> confusion;
  int right[3] = {0, 0, 0};
  int total[3] = {0, 0, 0};
  int params_ok = 0;
  int params_strict = 0;
  int params_total = 0;
  int gap_ok = 0;
  int gap_total = 0;
  std::map<std::string, std::vector<double>> errors;
  std::vector<double> gap_ratios;
  int wave_ci_inside = 0, wave_ci_total = 0;
  for (int i = 0; i < nulls + singles + pairs; ++i) {
    const blind::Case c = blind::make_case(2, i, nulls, singles, duration);
    const blind::Outcome out = blind::run_case(vessel, c);
    const int group = static_cast<int>(c.hidden.size());
    ++total[group];
    right[group] += out.right ? 1 : 0;
    confusion[out.truth][out.right ? "right" : out.named]++;
    if (out.right && group > 0) {
      ++params_total;
      params_ok += out.params_ok ? 1 : 0;
      params_strict += out.params_strict ? 1 : 0;
      if (out.deterministic) {
        ++gap_total;
        gap_ok += out.gap_ratio <= 0.5 ? 1 : 0;
        gap_ratios.push_back(out.gap_ratio);
      }
      for (const auto& [name, error] : out.errors) errors[name].push_back(error);
      wave_ci_inside += out.wave_ci_inside;
      wave_ci_total += out.wave_ci_total;
    }
    std::printf("case %3d seed %llu hidden %-40s named %-40s %s%s\n", i,
                static_cast<unsigned long long>(c.seed), out.truth.c_str(), out.named.c_str(),
                out.params_ok ? "" : "params off:", out.param_detail.c_str());
    std::fflush(stdout);
  }
  std::printf("\nConfusion (hidden -> named; 'right' = exactly the hidden set):\n");
  for (const auto& [truth, row] : confusion) {
    std::printf("  %-40s", truth.c_str());
    for (const auto& [named, count] : row) std::printf(" %s:%d", named.c_str(), count);
    std::printf("\n");
  }
  auto pct = [](int a, int b) { return b ? 100.0 * a / b : 100.0; };
  std::printf("\nnulls no_missing_effect %d/%d (%.1f %%)\n", right[0], total[0],
              pct(right[0], total[0]));
  std::printf("singles right            %d/%d (%.1f %%)\n", right[1], total[1],
              pct(right[1], total[1]));
  std::printf("pairs right              %d/%d (%.1f %%)\n", right[2], total[2],
              pct(right[2], total[2]));
  std::printf("params within tolerance  %d/%d (%.1f %%)\n", params_ok, params_total,
              pct(params_ok, params_total));
  std::printf("params all within 10 %%  %d/%d (%.1f %%) (waves' damping and gain included)\n",
              params_strict, params_total, pct(params_strict, params_total));
  std::printf("gap after <= 50 %% before %d/%d (%.1f %%)\n", gap_ok, gap_total,
              pct(gap_ok, gap_total));
  std::printf(
      "\nParameter errors (delay s, directions deg, others relative; median / 90th pct "
      "/ max, cases):\n");
  auto quantile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  for (const auto& [name, list] : errors)
    std::printf("  %-40s %8.4f %8.4f %8.4f  (%zu)\n", name.c_str(), quantile(list, 0.5),
                quantile(list, 0.9), quantile(list, 1.0), list.size());
  std::printf("wave parameters inside their 95 %% CI   %d/%d\n", wave_ci_inside, wave_ci_total);
  std::printf("gap ratio after/before (deterministic): median %.3f, 90th pct %.3f, max %.3f\n",
              quantile(gap_ratios, 0.5), quantile(gap_ratios, 0.9), quantile(gap_ratios, 1.0));
  EXPECT_GE(pct(right[0], total[0]), 95.0);
  EXPECT_GE(pct(right[1], total[1]), 95.0);
  EXPECT_GE(pct(right[2], total[2]), 80.0);
  EXPECT_GE(pct(params_ok, params_total), 95.0);
  EXPECT_GE(pct(gap_ok, gap_total), 95.0);
}
