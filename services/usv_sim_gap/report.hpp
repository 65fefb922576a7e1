#pragma once
// The report page of usv-sim-gap: residuals with the flagged windows, before/after overlays,
// the statistics that decided. Figures are drawn by gnuplot from data files next to it.
#include <string>

#include "simgap/analysis.hpp"
#include "simgap/base_fit.hpp"
#include "simgap/identify.hpp"

namespace usv::sim_gap_tool {

struct ReportInputs {
  std::string log_path;
  std::string model_path;
  std::string model_out;
  std::string effects_out;
  const simgap::Log* log = nullptr;
  const simgap::ResidualAnalysis* before = nullptr;
  const simgap::ResidualAnalysis* after = nullptr;
  const simgap::Identification* identification = nullptr;
  const simgap::BaseFitResult* base_fit = nullptr;  // null without --fit-base
  double seconds = 0.0;
};

/// Writes DIR/report.html and DIR/figures/*. Returns "" or a warning (e.g. gnuplot failed).
std::string write_report(const std::string& out_dir, const ReportInputs& inputs);

}  // namespace usv::sim_gap_tool
