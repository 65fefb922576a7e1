#include "usv_report/mission_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace usv::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kCaptureLimitM = 0.20;  // section 2.3: sideways error at contact

// One colour per role, the same in every figure.
const char* const kUsvColour = "#1f5fa8";
const char* const kAuvColour = "#111111";
const char* const kRvColour = "#e07b00";
const char* const kPhaseColour = "#c8102e";
const char* const kStartColour = "#2a9d3a";
const char* const kReferenceColour = "#d95f02";
const char* const kDemandColour = "#6a3d9a";
const char* const kPortColour = "#c8102e";
const char* const kStarboardColour = "#2a9d3a";
const char* const kAttemptColours[] = {"#1f5fa8", "#e07b00", "#6a3d9a",
                                       "#2a9d3a", "#8c564b", "#17becf"};

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

Series time_series(const std::string& title, const TimeSeries& s, const std::string& colour,
                   const std::string& style = "lines") {
  Series out;
  out.title = title;
  out.x = s.t_s;
  out.y = s.value;
  out.colour = colour;
  out.style = style;
  return out;
}

/// Dashed lines at the phase changes in time plots (not at the first phase).
std::vector<ReferenceLine> phase_lines(const MissionSeries& series) {
  std::vector<ReferenceLine> lines;
  for (const PhaseChange& c : series.phase_changes) {
    if (c.from.empty()) continue;
    lines.push_back({c.t_s, c.to, "#9a9a9a"});
  }
  return lines;
}

std::string attempt_colour(std::size_t i) {
  return kAttemptColours[i % (sizeof kAttemptColours / sizeof kAttemptColours[0])];
}

/// The marked phase changes (numbered as in the page's phase table).
Series phase_markers(const MissionSeries& series) {
  Series s;
  s.title = "phase change (number as in the phase table)";
  s.style = "labels";
  s.colour = kPhaseColour;
  s.point_size = 0.7;
  int number = 0;
  for (const PhaseChange& c : series.phase_changes) {
    ++number;
    if (c.from.empty() || !c.has_position) continue;
    s.x.push_back(c.east_m);
    s.y.push_back(c.north_m);
    s.labels.push_back(std::to_string(number));
  }
  return s;
}

/// Path, AUV, RV and phase markers in East (x) / North (y).
Panel path_panel(const MissionSeries& series) {
  Panel p;
  p.y_label = "North [m]";
  p.legend = "outside right top vertical";
  Series usv;
  usv.title = "USV (" + series.usv_path_source + ")";
  usv.colour = kUsvColour;
  usv.line_width = 1.8;
  for (const PathPoint& q : series.usv_path) {
    usv.x.push_back(q.east_m);
    usv.y.push_back(q.north_m);
  }
  p.series.push_back(usv);
  if (!series.usv_path.empty()) {
    Series start;
    start.title = "USV start";
    start.style = "points";
    start.point_type = 9;
    start.point_size = 1.6;
    start.colour = kStartColour;
    start.x = {series.usv_path.front().east_m};
    start.y = {series.usv_path.front().north_m};
    p.series.push_back(start);
  }
  if (!series.auv_path.empty()) {
    const PathPoint& first = series.auv_path.front();
    const PathPoint& last = series.auv_path.back();
    if (std::hypot(last.north_m - first.north_m, last.east_m - first.east_m) > 0.5) {
      Series drift;
      drift.title = "AUV nose track (" + series.auv_path_source + ")";
      drift.colour = kAuvColour;
      drift.dash_type = 3;
      drift.line_width = 1.2;
      for (const PathPoint& q : series.auv_path) {
        drift.x.push_back(q.east_m);
        drift.y.push_back(q.north_m);
      }
      p.series.push_back(drift);
    }
    Series auv;
    auv.title = "AUV nose (end)";
    auv.style = "points";
    auv.point_type = 5;
    auv.point_size = 1.4;
    auv.colour = kAuvColour;
    auv.x = {last.east_m};
    auv.y = {last.north_m};
    p.series.push_back(auv);
  }
  if (!series.rv.empty()) {
    Series line;
    line.title = "RV line (RV point to AUV nose)";
    line.colour = kRvColour;
    line.dash_type = 2;
    line.line_width = 1.4;
    Series points;
    points.title = "RV point (number = attempt)";
    points.style = "labels";
    points.point_type = 13;
    points.point_size = 1.0;
    points.colour = kRvColour;
    for (const RvMarker& rv : series.rv) {
      points.x.push_back(rv.rv_east_m);
      points.y.push_back(rv.rv_north_m);
      points.labels.push_back("RV " + std::to_string(rv.attempt));
      if (!rv.has_nose) continue;
      line.x.insert(line.x.end(), {rv.rv_east_m, rv.nose_east_m, kNaN});
      line.y.insert(line.y.end(), {rv.rv_north_m, rv.nose_north_m, kNaN});
    }
    p.series.push_back(line);
    p.series.push_back(points);
  }
  p.series.push_back(phase_markers(series));
  return p;
}

PlannedFigure path_figure(const MissionSeries& series) {
  PlannedFigure f;
  f.figure.name = "path";
  f.figure.title = "North-East path of the USV with the AUV, RV point and phase changes";
  f.figure.x_label = "East [m]";
  f.figure.equal_scale = true;
  f.figure.width_px = 1000;
  f.figure.height_px = 720;
  f.figure.panels.push_back(path_panel(series));
  // One tic spacing on both axes (equal scale), from the larger extent of what is drawn.
  double north_low = 0, north_high = 0, east_low = 0, east_high = 0;
  bool first = true;
  for (const Series& s : f.figure.panels[0].series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      east_low = first ? s.x[i] : std::min(east_low, s.x[i]);
      east_high = first ? s.x[i] : std::max(east_high, s.x[i]);
      north_low = first ? s.y[i] : std::min(north_low, s.y[i]);
      north_high = first ? s.y[i] : std::max(north_high, s.y[i]);
      first = false;
    }
  }
  f.figure.tic_step = nice_step(std::max(east_high - east_low, north_high - north_low), 10);
  f.caption =
      "North-East path (as thesis figure 5.11). Numbered red dots mark where the mission "
      "changed phase (see the phase table), the diamond the RV point the USV aligned on "
      "before each recovery run, the dashed line the RV line from it to the AUV nose.";
  if (series.usv_path.empty()) f.omitted_because = "no USV positions (sim/truth or nav/state)";
  return f;
}

PlannedFigure recovery_area_figure(const MissionSeries& series) {
  PlannedFigure f = path_figure(series);
  f.figure.name = "path_recovery_area";
  f.figure.title = "Recovery area: the path near the AUV";
  f.caption =
      "The same path cropped to the surroundings of the AUV and its RV points, where the "
      "alignment and the recovery runs happen.";
  if (!f.omitted_because.empty()) return f;
  if (series.auv_path.empty()) {
    f.omitted_because = "no AUV positions (sim/truth or auv/state)";
    return f;
  }
  const PathPoint& nose = series.auv_path.back();
  double half = 15.0;
  for (const RvMarker& rv : series.rv) {
    half =
        std::max(half, std::hypot(rv.rv_north_m - nose.north_m, rv.rv_east_m - nose.east_m) + 8.0);
  }
  f.figure.x_range = std::make_pair(nose.east_m - half, nose.east_m + half);
  f.figure.tic_step = nice_step(2.0 * half, 8);
  f.figure.panels[0].y_range = std::make_pair(nose.north_m - half, nose.north_m + half);
  return f;
}

PlannedFigure heading_figure(const MissionSeries& series) {
  PlannedFigure f;
  f.figure.name = "heading";
  f.figure.title = "Heading error and yaw demand";
  f.figure.x_label = "time [s]";
  f.figure.height_px = 620;
  f.figure.vertical_lines = phase_lines(series);
  Panel error;
  error.y_label = "heading error e_ψ [deg]";
  error.series.push_back(time_series("e_ψ = ψ_ref − ψ (ψ_ref of the phase's law)",
                                     series.heading_error_deg, kUsvColour));
  error.horizontal_lines.push_back({0.0, "", "#555555"});
  Panel yaw;
  yaw.y_label = "yaw demand [%]";
  yaw.y_range = std::make_pair(-105.0, 105.0);
  yaw.series.push_back(time_series("yaw demand (jets)", series.yaw_demand_pct, kDemandColour));
  f.figure.panels = {error, yaw};
  f.caption =
      "Heading error and yaw demand against time (as thesis figure 5.12). The heading "
      "reference is the one the control law of each phase uses: pure pursuit to the target "
      "in transit and approach (eq. 2.4, 2.6), the RV heading in alignment (eq. 2.7), "
      "guidance's ILOS/pure-pursuit heading in the recovery run (eq. 4.4, 5.2). Dashed lines: "
      "phase changes.";
  if (series.heading_error_deg.empty() && series.yaw_demand_pct.empty()) {
    f.omitted_because = "no guidance/reference with nav/state, and no thrust demands";
  }
  return f;
}

PlannedFigure surge_figure(const MissionSeries& series) {
  PlannedFigure f;
  f.figure.name = "surge";
  f.figure.title = "Surge speed and surge demand";
  f.figure.x_label = "time [s]";
  f.figure.height_px = 620;
  f.figure.vertical_lines = phase_lines(series);
  Panel speed;
  speed.y_label = "surge speed u [m/s]";
  speed.series.push_back(time_series("u (nav/state)", series.surge_mps, kUsvColour));
  Series ref = time_series("u_ref (recovery run, confirm)", series.surge_ref_mps, kReferenceColour);
  ref.dash_type = 2;
  ref.line_width = 2.0;
  speed.series.push_back(ref);
  Panel demand;
  demand.y_label = "surge demand [%]";
  demand.y_range = std::make_pair(-105.0, 105.0);
  demand.series.push_back(
      time_series("surge demand (jets)", series.surge_demand_pct, kDemandColour));
  f.figure.panels = {speed, demand};
  f.caption =
      "Surge speed with its reference, and the surge demand (as thesis figure 5.13). The "
      "speed reference exists only where a speed controller runs (recovery run, confirm).";
  if (series.surge_mps.empty() && series.surge_demand_pct.empty()) {
    f.omitted_because = "no nav/state velocities and no thrust demands";
  }
  return f;
}

PlannedFigure velocity_figure(const MissionSeries& series) {
  PlannedFigure f;
  f.figure.name = "velocities";
  f.figure.title = "Velocities in BODY";
  f.figure.x_label = "time [s]";
  f.figure.height_px = 720;
  f.figure.vertical_lines = phase_lines(series);
  Panel u, v, r;
  u.y_label = "surge u [m/s]";
  u.series.push_back(time_series("u", series.surge_mps, kUsvColour));
  v.y_label = "sway v [m/s]";
  v.series.push_back(time_series("v (low-pass, sec. 3.3.4)", series.sway_mps, kUsvColour));
  v.horizontal_lines.push_back({0.0, "", "#555555"});
  r.y_label = "yaw rate r [deg/s]";
  r.series.push_back(time_series("r (low-pass)", series.yaw_rate_degps, kUsvColour));
  r.horizontal_lines.push_back({0.0, "", "#555555"});
  f.figure.panels = {u, v, r};
  f.caption =
      "Surge, sway and yaw rate as nav/state gives them (as thesis figure 5.18): sway with no "
      "sway demand points at currents or at the Stinger's asymmetry.";
  if (series.surge_mps.empty()) f.omitted_because = "no nav/state velocities";
  return f;
}

PlannedFigure sideways_figure(const MissionSeries& series) {
  PlannedFigure f;
  f.figure.name = "sideways_error";
  f.figure.title = "Sideways error against distance to the AUV, per recovery attempt";
  f.figure.x_reversed = true;
  f.figure.height_px = 680;
  Panel full, close;
  const bool truth = !series.attempts.empty() && series.attempts.front().from_truth;
  f.figure.x_label = truth ? "Stinger tip ahead of the AUV nose, along the AUV axis [m]"
                           : "USV ahead of the AUV nose, along the AUV axis [m] (no sim/truth)";
  full.y_label = "sideways error [m] (+ starboard)";
  close.y_label = "close-up [m]";
  close.y_range = std::make_pair(-0.6, 0.6);
  close.legend = "off";
  for (std::size_t i = 0; i < series.attempts.size(); ++i) {
    const AttemptTrack& a = series.attempts[i];
    Series s;
    s.title =
        "attempt " + std::to_string(a.attempt) +
        (a.ended_in.empty() ? std::string(" (recording ends)") : " (then " + a.ended_in + ")");
    s.x = a.distance_m;
    s.y = a.sideways_m;
    s.colour = attempt_colour(i);
    s.line_width = 1.8;
    full.series.push_back(s);
    close.series.push_back(s);
  }
  Series captured, missed;
  captured.title = "contact, captured";
  captured.style = "points";
  captured.point_type = 7;
  captured.point_size = 1.3;
  captured.colour = kStartColour;
  missed = captured;
  missed.title = "contact, not captured";
  missed.point_type = 2;
  missed.colour = kPhaseColour;
  for (const Contact& c : series.contacts) {
    Series& target = c.captured ? captured : missed;
    target.x.push_back(0.0);
    target.y.push_back(c.sideways_m);
  }
  for (Panel* p : {&full, &close}) {
    p->series.push_back(captured);
    p->series.push_back(missed);
    p->horizontal_lines.push_back({kCaptureLimitM, "+0.20 m capture limit (sec. 2.3)", "#c8102e"});
    p->horizontal_lines.push_back({-kCaptureLimitM, "−0.20 m", "#c8102e"});
  }
  // A close-up of the capture window when the runs wander far beyond it.
  double largest = 0.0;
  for (const AttemptTrack& a : series.attempts) {
    for (double s : a.sideways_m) largest = std::max(largest, std::abs(s));
  }
  const bool close_up = largest > 1.0;
  if (close_up) {
    f.figure.panels = {full, close};
  } else {
    f.figure.panels = {full};
    f.figure.height_px = 560;
  }
  f.caption =
      "Sideways offset of the Stinger tip from the AUV axis against its distance ahead of the "
      "AUV nose, for each recovery run (distance shrinks to the right; contact at 0). A "
      "capture needs |sideways error| ≤ 0.20 m at contact (section 2.3)." +
      std::string(close_up ? " Lower panel: the same, close up." : "");
  if (series.attempts.empty()) f.omitted_because = "no recovery run in this recording";
  return f;
}

PlannedFigure stinger_jets_figure(const MissionSeries& series) {
  PlannedFigure f;
  f.figure.name = "stinger_jets";
  f.figure.title = "Stinger state and jet status";
  f.figure.x_label = "time [s]";
  f.figure.height_px = 900;
  f.figure.vertical_lines = phase_lines(series);
  Panel stinger, rpm, angles, gateway;
  stinger.y_label = "Stinger [0 raised, 1 submerged]";
  stinger.y_range = std::make_pair(-0.08, 1.08);
  stinger.legend = "top left";
  stinger.series.push_back(time_series("submerged fraction (stinger/state)",
                                       series.stinger_fraction, kUsvColour, "steps"));
  Series commanded = time_series("lower commanded (stinger/command)",
                                 series.stinger_lower_commanded, kReferenceColour, "steps");
  commanded.dash_type = 2;
  stinger.series.push_back(commanded);
  rpm.y_label = "jet speed [rpm]";
  rpm.legend = "top left";
  // Port drawn wide underneath, starboard thin on top: both stay visible when they agree.
  Series rpm_port = time_series("port", series.jet_rpm_port, kPortColour);
  rpm_port.line_width = 3.5;
  rpm.series.push_back(rpm_port);
  rpm.series.push_back(time_series("starboard", series.jet_rpm_starboard, kStarboardColour));
  angles.y_label = "nozzle, bucket [%]";
  angles.y_range = std::make_pair(-105.0, 105.0);
  angles.legend = "top left";
  Series nozzle_port = time_series("nozzle port", series.jet_nozzle_port_pct, kPortColour);
  nozzle_port.line_width = 3.5;
  angles.series.push_back(nozzle_port);
  angles.series.push_back(
      time_series("nozzle starboard", series.jet_nozzle_starboard_pct, kStarboardColour));
  Series bucket_port = time_series("bucket port", series.jet_bucket_port_pct, kPortColour);
  bucket_port.dash_type = 2;
  bucket_port.line_width = 3.5;
  Series bucket_starboard =
      time_series("bucket starboard", series.jet_bucket_starboard_pct, kStarboardColour);
  bucket_starboard.dash_type = 2;
  angles.series.push_back(bucket_port);
  angles.series.push_back(bucket_starboard);
  gateway.y_label = "jet gateway [1 = yes]";
  gateway.y_range = std::make_pair(-0.1, 1.15);
  gateway.legend = "top left";
  gateway.series.push_back(time_series("armed", series.jet_armed, kStartColour, "steps"));
  Series tripped = time_series("tripped (zero demand)", series.jet_tripped, kPhaseColour, "steps");
  tripped.line_width = 2.2;
  gateway.series.push_back(tripped);
  f.figure.panels = {stinger, rpm, angles, gateway};
  f.caption =
      "Stinger state (position and command) and the jets' status: engine speed, nozzle and "
      "reversing bucket per jet, and whether the jet gateway passes demands on (armed) or "
      "commands zero demand (tripped).";
  if (series.stinger_fraction.empty() && series.jet_rpm_port.empty()) {
    f.omitted_because = "no stinger/state and no jet/status";
  }
  return f;
}

}  // namespace

std::vector<PlannedFigure> mission_figures(const MissionSeries& series) {
  return {path_figure(series),    recovery_area_figure(series), heading_figure(series),
          surge_figure(series),   sideways_figure(series),      stinger_jets_figure(series),
          velocity_figure(series)};
}

std::vector<std::vector<std::string>> summary_rows(const MissionSeries& series) {
  std::vector<std::vector<std::string>> rows;
  const MissionSummary& s = series.summary;
  rows.push_back({"outcome", s.outcome.empty() ? "unknown (no mission/state)" : s.outcome});
  if (!series.contacts.empty() || !series.usv_path_source.empty()) {
    if (series.usv_path_source == "sim/truth") {
      rows.push_back({"AUV captured (simulator)", s.captured ? "yes" : "no"});
    }
  }
  rows.push_back({"recovery attempts", std::to_string(s.attempts)});
  if (series.contacts.empty()) {
    rows.push_back({"sideways error at contact", "no contact recorded"});
  }
  for (const Contact& c : series.contacts) {
    rows.push_back({"sideways error at contact, attempt " + std::to_string(c.attempt),
                    format("%+.3f m", c.sideways_m) +
                        (c.captured ? ", captured" : ", not captured") +
                        format(", closing at %.2f m/s", c.closing_speed_mps)});
  }
  rows.push_back(
      {"mission duration (leaving IDLE to the end phase)",
       s.mission_time_s >= 0.0 ? format("%.1f s", s.mission_time_s) : std::string("did not end")});
  rows.push_back({"recording duration", format("%.1f s", s.duration_s)});
  return rows;
}

MissionReportResult write_mission_report(
    const MissionSeries& series, const MissionReportInput& input, const Gnuplot& gnuplot,
    const std::string& out_dir, const std::function<void(int, int, const std::string&)>& progress) {
  MissionReportResult result;
  std::string name = input.recording_path;
  const auto slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  Page page(input.title.empty() ? "Recovery mission: " + name : input.title,
            "Recording " + input.recording_path + ", " + std::to_string(input.message_count) +
                " messages" +
                (input.recording_complete ? "" : " (file cut short: read up to its last chunk)"));

  page.heading("Summary");
  page.table(Table{"", {"quantity", "value"}, summary_rows(series)});
  if (!series.topics_missing.empty()) {
    std::string list;
    for (const std::string& t : series.topics_missing) list += (list.empty() ? "" : ", ") + t;
    page.paragraph("Topics not in this recording: " + list + ".");
  }

  std::vector<PlannedFigure> figures = mission_figures(series);
  const int total = static_cast<int>(figures.size());
  int done = 0;
  page.heading("Figures");
  for (PlannedFigure& planned : figures) {
    if (progress) progress(done, total, planned.figure.name);
    ++done;
    if (planned.omitted_because.empty() && !has_data(planned.figure)) {
      planned.omitted_because = "the recording has no samples for it";
    }
    if (!planned.omitted_because.empty()) {
      page.omitted(planned.figure.title, planned.omitted_because);
      result.omitted.push_back(planned.figure.name + ": " + planned.omitted_because);
      continue;
    }
    const std::string file = gnuplot.render(planned.figure, out_dir);
    page.figure(file, planned.caption);
    result.figures.push_back(file);
  }
  if (progress) progress(total, total, "index.html");

  page.heading("Phase changes");
  Table phases{"", {"#", "time [s]", "from", "to", "attempt", "reason"}, {}};
  int number = 0;
  for (const PhaseChange& c : series.phase_changes) {
    ++number;
    phases.rows.push_back({std::to_string(number), format("%.1f", c.t_s),
                           c.from.empty() ? "(start)" : c.from, c.to, std::to_string(c.attempt),
                           c.reason});
  }
  if (phases.rows.empty()) {
    page.paragraph("No mission/state in this recording.");
  } else {
    page.table(phases);
  }
  page.paragraph(
      "Each figure's data (.dat) and gnuplot script (.gp) are next to its SVG: run `gnuplot "
      "NAME.gp` in this folder to redraw or restyle it. Times are stack-clock seconds from " +
      format("%.0f s.", series.t0_s));
  page.write(out_dir + "/index.html");
  return result;
}

}  // namespace usv::report
