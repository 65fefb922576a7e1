#include "report/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "report/page.hpp"

namespace usv::report {
namespace {

constexpr double kCaptureLimitM = 0.20;  // section 2.3
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kRecoveredColour = "#1f5fa8";
const char* const kFailedColour = "#c8102e";
const char* const kLatchedColour = "#2a9d3a";

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string proportion(const lockstep::Proportion& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%d/%d = %.1f %% [%.1f, %.1f]", p.count, p.total,
                100.0 * p.rate, 100.0 * p.low, 100.0 * p.high);
  return buffer;
}

}  // namespace

Histogram sideways_histogram(const std::vector<lockstep::RunResult>& runs, int max_bins) {
  double low = -0.3, high = 0.3;
  for (const lockstep::RunResult& r : runs) {
    for (const lockstep::ContactRecord& c : r.contacts) {
      if (!std::isfinite(c.sideways_error_m)) continue;
      low = std::min(low, c.sideways_error_m);
      high = std::max(high, c.sideways_error_m);
    }
  }
  Histogram h;
  // Bins of width w from floor(low / w) w up to and including `high`.
  auto bins_for = [low, high](double w) {
    const double start = std::floor(low / w) * w;
    return static_cast<std::size_t>(std::floor((high - start) / w + 1e-9)) + 1;
  };
  const double widths[] = {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
  h.width_m = widths[sizeof widths / sizeof widths[0] - 1];
  for (double w : widths) {
    if (bins_for(w) <= static_cast<std::size_t>(std::max(max_bins, 1))) {
      h.width_m = w;
      break;
    }
  }
  h.low_m = std::floor(low / h.width_m) * h.width_m;
  const std::size_t bins = bins_for(h.width_m);
  h.latched.assign(bins, 0);
  h.not_latched.assign(bins, 0);
  for (const lockstep::RunResult& r : runs) {
    for (const lockstep::ContactRecord& c : r.contacts) {
      if (!std::isfinite(c.sideways_error_m)) continue;
      const double position = std::floor((c.sideways_error_m - h.low_m) / h.width_m);
      const auto i =
          static_cast<std::size_t>(std::clamp(position, 0.0, static_cast<double>(bins - 1)));
      ++(c.latched ? h.latched : h.not_latched)[i];
    }
  }
  return h;
}

std::vector<RelativePath> relative_paths(const std::vector<lockstep::RunResult>& runs,
                                         std::size_t max_paths) {
  std::vector<RelativePath> out;
  for (const lockstep::RunResult& r : runs) {
    if (r.path.empty()) continue;
    if (out.size() >= max_paths) break;
    RelativePath p;
    p.seed = r.seed;
    p.recovered = r.recovered;
    for (const lockstep::PathSample& s : r.path) {
      const double dx = s.x_m - s.auv_x_m;
      const double dy = s.y_m - s.auv_y_m;
      const double c = std::cos(s.auv_psi_rad), sn = std::sin(s.auv_psi_rad);
      p.along_m.push_back(c * dx + sn * dy);
      p.across_m.push_back(-sn * dx + c * dy);
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::string> success_header() {
  return {
      "scenario",      "preset",     "runs",           "recovered [95 % CI]",   "at first attempt",
      "mean attempts", "safe stops", "false confirms", "median time to recover"};
}

std::vector<std::string> success_row(const CampaignData& campaign) {
  const lockstep::Aggregate a = lockstep::aggregate(campaign.runs, campaign.max_attempts);
  return {campaign.spec.scenario,
          campaign.spec.preset,
          std::to_string(a.runs),
          proportion(a.recovered),
          a.recovered_within.empty() ? "-" : proportion(a.recovered_within.front()),
          format("%.2f", a.attempts.mean),
          std::to_string(a.safe_stops),
          std::to_string(a.false_confirms),
          a.time_recovered_s.count > 0 ? format("%.0f s", a.time_recovered_s.median) : "-"};
}

std::vector<std::string> write_campaign_report(
    const CampaignData& campaign, const Gnuplot& gnuplot, const std::string& out_dir,
    const std::function<void(int, int, const std::string&)>& progress) {
  const lockstep::Aggregate a = lockstep::aggregate(campaign.runs, campaign.max_attempts);
  std::vector<std::string> files;
  char seeds[128];
  std::snprintf(seeds, sizeof seeds, "seeds %llu..%llu",
                static_cast<unsigned long long>(campaign.spec.base_seed),
                static_cast<unsigned long long>(campaign.spec.base_seed + campaign.spec.runs - 1));
  Page page("Campaign: " + campaign.spec.scenario + " / " + campaign.spec.preset,
            std::to_string(campaign.runs.size()) + " runs in lockstep, " + seeds +
                (campaign.spec.overrides.empty() ? "" : ", overrides " + campaign.spec.overrides));

  page.heading("Success");
  page.table(Table{"", success_header(), {success_row(campaign)}});
  Table within{"Recovered within k attempts", {"k", "recovered [95 % CI]"}, {}};
  for (std::size_t k = 0; k < a.recovered_within.size(); ++k) {
    within.rows.push_back({std::to_string(k + 1), proportion(a.recovered_within[k])});
  }
  page.table(within);
  page.table(Table{
      "Contacts",
      {"contacts", "latched", "miss", "collision", "|sideways| at latch, median",
       "|sideways| at latch, p95", "|sideways| all contacts, median"},
      {{std::to_string(a.contacts), std::to_string(a.latched), std::to_string(a.misses),
        std::to_string(a.collisions), format("%.3f m", a.sideways_latched_m.median),
        format("%.3f m", a.sideways_latched_m.p95), format("%.3f m", a.sideways_all_m.median)}}});
  if (!a.abort_reasons.empty()) {
    Table reasons{
        "Why attempts were aborted (transitions to RETURN or SAFE_STOP)", {"count", "reason"}, {}};
    for (const auto& [reason, count] : a.abort_reasons) {
      reasons.rows.push_back({std::to_string(count), reason});
    }
    page.table(reasons);
  }

  page.heading("Figures");
  const int total = 3;
  // Histogram of the sideways error at contact, latched stacked on the rest.
  if (progress) progress(0, total, "sideways_histogram");
  const Histogram h = sideways_histogram(campaign.runs);
  Figure histogram;
  histogram.name = "sideways_histogram";
  histogram.title = "Sideways error at contact (" + std::to_string(a.contacts) + " contacts)";
  histogram.x_label = "sideways error of the Stinger tip at contact [m] (+ starboard)";
  histogram.boxes_filled = true;
  histogram.box_width = h.width_m * 0.9;
  histogram.vertical_lines = {{-kCaptureLimitM, "−0.20 m", "#c8102e"},
                              {kCaptureLimitM, "+0.20 m capture limit", "#c8102e"}};
  Panel counts;
  counts.y_label = "contacts per " + format("%.2f m", h.width_m) + " bin";
  counts.legend = "top left";
  Series all, latched;
  all.title = "not captured (miss or collision)";
  all.style = "boxes";
  all.colour = kFailedColour;
  latched.title = "latched (captured)";
  latched.style = "boxes";
  latched.colour = kLatchedColour;
  for (std::size_t i = 0; i < h.bins(); ++i) {
    all.x.push_back(h.centre(i));
    all.y.push_back(h.latched[i] + h.not_latched[i]);
    latched.x.push_back(h.centre(i));
    latched.y.push_back(h.latched[i]);
  }
  counts.series = {all, latched};
  counts.y_range = std::make_pair(0.0, kNaN);  // from 0 up to gnuplot's choice
  histogram.panels = {counts};
  if (a.contacts == 0) {
    page.omitted(histogram.title, "no run reached contact");
  } else {
    const std::string file = gnuplot.render(histogram, out_dir);
    page.figure(file,
                "Histogram of the signed sideways error at every contact of every run; green: "
                "the AUV latched, red: it did not. A capture needs |error| ≤ 0.20 m "
                "(section 2.3).");
    files.push_back(file);
  }

  // Overlaid paths in the AUV's frame.
  if (progress) progress(1, total, "paths_overlay");
  constexpr std::size_t kMaxPaths = 100;
  const std::vector<RelativePath> paths = relative_paths(campaign.runs, kMaxPaths);
  Figure overlay;
  overlay.name = "paths_overlay";
  overlay.title = "Paths of " + std::to_string(paths.size()) + " runs in the AUV's frame";
  overlay.x_label = "across the AUV axis [m] (+ starboard of the AUV)";
  overlay.equal_scale = true;
  overlay.width_px = 960;
  overlay.height_px = 760;
  Panel frame;
  frame.y_label = "along the AUV axis [m] (+ ahead of the nose)";
  frame.legend = "outside right top vertical";
  bool titled_ok = false, titled_failed = false;
  for (const RelativePath& p : paths) {
    Series s;
    s.x = p.across_m;
    s.y = p.along_m;
    s.line_width = 0.8;
    s.colour = p.recovered ? kRecoveredColour : kFailedColour;
    if (p.recovered && !titled_ok) {
      s.title = "recovered";
      titled_ok = true;
    } else if (!p.recovered && !titled_failed) {
      s.title = "not recovered";
      titled_failed = true;
    }
    frame.series.push_back(std::move(s));
  }
  Series starts;
  starts.title = "start";
  starts.style = "points";
  starts.point_type = 9;
  starts.point_size = 0.9;
  starts.colour = kLatchedColour;
  for (const RelativePath& p : paths) {
    if (p.along_m.empty()) continue;
    starts.x.push_back(p.across_m.front());
    starts.y.push_back(p.along_m.front());
  }
  frame.series.push_back(starts);
  Series auv;
  auv.title = "AUV nose (heading up)";
  auv.style = "points";
  auv.point_type = 5;
  auv.point_size = 1.4;
  auv.colour = "#111111";
  auv.x = {0.0};
  auv.y = {0.0};
  frame.series.push_back(auv);
  if (campaign.rv_distance_m > 0.0) {
    Series rv;
    rv.title = "RV point";
    rv.style = "points";
    rv.point_type = 13;
    rv.point_size = 1.6;
    rv.colour = "#e07b00";
    rv.x = {0.0};
    rv.y = {campaign.rv_distance_m};
    frame.series.push_back(rv);
  }
  overlay.panels = {frame};
  if (paths.empty()) {
    page.omitted(overlay.title, "the campaign kept no paths (usv-campaign --report keeps them)");
  } else {
    overlay.tic_step = 0.0;
    const std::string file = gnuplot.render(overlay, out_dir);
    page.figure(file,
                "The USV's true path relative to the AUV (AUV nose at the origin, its heading "
                "up), for an evenly spread sample of the runs (one point a second); blue: "
                "recovered, red: not recovered. Each run is replayable alone from its seed.");
    files.push_back(file);
    // The same, near the AUV: approach, alignment and the recovery runs.
    Figure near = overlay;
    near.name = "paths_overlay_near";
    near.title = "Paths near the AUV (" + std::to_string(paths.size()) + " runs)";
    const double half = std::max(30.0, 1.5 * campaign.rv_distance_m);
    near.x_range = std::make_pair(-half, half);
    near.panels[0].y_range =
        std::make_pair(0.5 * campaign.rv_distance_m - half, 0.5 * campaign.rv_distance_m + half);
    near.tic_step = nice_step(2.0 * half, 8);
    const std::string near_file = gnuplot.render(near, out_dir);
    page.figure(near_file,
                "The same paths cropped to the AUV's surroundings: the approach of the RV point, "
                "the alignment and the recovery runs along the AUV axis.");
    files.push_back(near_file);
  }
  if (progress) progress(total, total, "index.html");

  // The runs that failed, for replaying them.
  Table failed{"Runs not recovered (replay with usv-campaign --runs 1 --seed S --trace FILE)",
               {"seed", "final phase", "attempts", "time [s]"},
               {}};
  for (const lockstep::RunResult& r : campaign.runs) {
    if (r.recovered) continue;
    if (failed.rows.size() >= 50) break;
    failed.rows.push_back({std::to_string(r.seed), r.final_phase, std::to_string(r.attempts),
                           format("%.0f", r.time_s)});
  }
  if (!failed.rows.empty()) page.table(failed);
  page.paragraph(
      "Each figure's data (.dat) and gnuplot script (.gp) are next to its SVG: run `gnuplot "
      "NAME.gp` in this folder to redraw or restyle it.");
  page.write(out_dir + "/index.html");
  return files;
}

}  // namespace usv::report
