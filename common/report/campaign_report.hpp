#pragma once
// The campaign report: success table, histogram of the sideways error at contact and the
// overlaid paths of a sample of runs, from lockstep campaign results.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lockstep/campaign.hpp"
#include "lockstep/runner.hpp"
#include "report/plot.hpp"

namespace usv::report {

struct CampaignData {
  lockstep::CampaignSpec spec;
  int max_attempts = 1;
  std::vector<lockstep::RunResult> runs;
  double rv_distance_m = 0.0;  // the preset's RV distance, drawn when > 0
};

/// Counts of the signed sideways error at contact (every contact of every run), split by
/// whether the AUV latched. Bin i covers [low_m + i width_m, low_m + (i + 1) width_m).
struct Histogram {
  double low_m = 0.0;
  double width_m = 0.0;
  std::vector<int> latched;
  std::vector<int> not_latched;
  std::size_t bins() const { return latched.size(); }
  double centre(std::size_t i) const { return low_m + (static_cast<double>(i) + 0.5) * width_m; }
};
/// Bins of a "nice" width (0.01, 0.02, 0.05 m ...) giving at most `max_bins` bins over the
/// data and at least over +-0.3 m, so the +-0.20 m capture limit is always in view.
Histogram sideways_histogram(const std::vector<lockstep::RunResult>& runs, int max_bins = 40);

/// A run's path in the AUV's frame at each sample: along the AUV axis (ahead of the nose
/// positive) and across it (starboard positive), so runs with different AUV poses overlay.
struct RelativePath {
  std::uint64_t seed = 0;
  bool recovered = false;
  std::vector<double> along_m;
  std::vector<double> across_m;
};
/// The paths of the runs that kept one (at most `max_paths`, in run order).
std::vector<RelativePath> relative_paths(const std::vector<lockstep::RunResult>& runs,
                                         std::size_t max_paths);

/// The success table: one row per campaign (scenario, preset).
std::vector<std::string> success_header();
std::vector<std::string> success_row(const CampaignData& campaign);

/// Writes the figures and out_dir/index.html; returns the SVG files. Throws PlotError.
std::vector<std::string> write_campaign_report(
    const CampaignData& campaign, const Gnuplot& gnuplot, const std::string& out_dir,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace usv::report
