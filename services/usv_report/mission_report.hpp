#pragma once
// The mission report: the figures of one recording (as the thesis's figures 5.11-5.18) and the
// page that shows them with a summary table.
#include <functional>
#include <string>
#include <vector>

#include "report/page.hpp"
#include "report/plot.hpp"
#include "usv_report/mission_series.hpp"

namespace usv::report {

/// A figure of the report, or why it cannot be drawn from this recording.
struct PlannedFigure {
  Figure figure;
  std::string caption;
  std::string omitted_because;  // "" = draw it
};

/// Every figure of the mission report, in page order.
std::vector<PlannedFigure> mission_figures(const MissionSeries& series);

/// The summary rows (quantity, value) of the page.
std::vector<std::vector<std::string>> summary_rows(const MissionSeries& series);

struct MissionReportInput {
  std::string recording_path;
  std::uint64_t message_count = 0;
  bool recording_complete = true;  // the file has its summary (a clean stop)
  std::string title;               // "" = from the file name
};

struct MissionReportResult {
  std::vector<std::string> figures;  // SVG files written (relative to the output directory)
  std::vector<std::string> omitted;  // figure names left out, with the reason
};

/// Draws every figure into `out_dir` and writes out_dir/index.html. `progress(done, total,
/// what)` is called before each figure. Throws PlotError when gnuplot fails.
MissionReportResult write_mission_report(
    const MissionSeries& series, const MissionReportInput& input, const Gnuplot& gnuplot,
    const std::string& out_dir,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace usv::report
