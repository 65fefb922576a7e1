#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "simgap/output.hpp"

namespace usv::sim_gap_tool {

namespace fs = std::filesystem;
using simgap::kStateNames;

namespace {

std::string fmt(double v, const char* format = "%.4g") {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// Data file: t, measured u v r, before: sim u v r, residual u v r, k-step residual u v r,
// after: the same, then positions (measured x y, before x y, after x y), position errors.
void write_data(const std::string& path, const ReportInputs& in) {
  std::ofstream out(path);
  const auto& log = *in.log;
  const auto& b = *in.before;
  const auto& a = *in.after;
  out << "# t u v r  sim_b(u v r) res_b(u v r) kres_b(u v r)  sim_a(u v r) res_a(u v r) "
         "kres_a(u v r)  x y  xb yb  xa ya  pos_err_b pos_err_a\n";
  for (std::size_t k = 0; k < log.size(); ++k) {
    out << log.t_s[k];
    for (int j = 0; j < 3; ++j) out << ' ' << log.nu[k][j];
    for (const auto* r : {&b, &a}) {
      for (int j = 0; j < 3; ++j) out << ' ' << r->simulated_open_loop[k][j];
      for (int j = 0; j < 3; ++j) out << ' ' << r->anchored[k][j];
      for (int j = 0; j < 3; ++j) out << ' ' << r->k_step[k][j];
    }
    out << ' ' << log.eta[k].x() << ' ' << log.eta[k].y() << ' ' << b.simulated_eta[k].x() << ' '
        << b.simulated_eta[k].y() << ' ' << a.simulated_eta[k].x() << ' ' << a.simulated_eta[k].y()
        << ' ' << b.position_error[k] << ' ' << a.position_error[k] << '\n';
  }
}

std::string window_objects(const std::vector<simgap::FlaggedWindow>& windows,
                           const std::string& state) {
  std::string s;
  int id = 1;
  for (const auto& w : windows) {
    if (w.state != state) continue;
    s += "set object " + std::to_string(id++) + " rect from " + fmt(w.t0) + ", graph 0 to " +
         fmt(w.t1) + ", graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind\n";
  }
  return s;
}

}  // namespace

std::string write_report(const std::string& out_dir, const ReportInputs& in) {
  const fs::path figures = fs::path(out_dir) / "figures";
  fs::create_directories(figures);
  const std::string data = (figures / "series.dat").string();
  write_data(data, in);
  const auto& before = *in.before;
  const auto& after = *in.after;
  const auto& id = *in.identification;

  // Column numbers in series.dat (1-based).
  auto col_meas = [](int j) { return 2 + j; };
  auto col_sim = [](int set, int j) { return 5 + 9 * set + j; };
  auto col_res = [](int set, int j) { return 8 + 9 * set + j; };
  auto col_kres = [](int set, int j) { return 11 + 9 * set + j; };
  const char* units[3] = {"m/s", "m/s", "rad/s"};

  std::ostringstream gp;
  gp << "set terminal pngcairo size 1100,300 font 'sans,9'\nset grid\nset key outside right\n"
     << "set xlabel 't [s]'\n";
  for (int j = 0; j < 3; ++j) {
    const std::string state = kStateNames[static_cast<std::size_t>(j)];
    gp << "unset object\n" << window_objects(before.windows, state);
    gp << "set output '" << (figures / ("residual_" + state + ".png")).string() << "'\n"
       << "set ylabel '" << state << " residual [" << units[j] << "]'\n"
       << "set title 'Open-loop residual of " << state
       << " (pose anchored), flagged windows shaded'\n"
       << "plot '" << data << "' u 1:" << col_res(0, j)
       << " w l lc rgb '#c03030' t 'before', '' u 1:" << col_res(1, j)
       << " w l lc rgb '#3050c0' t 'after'\n";
    gp << "set output '" << (figures / ("kstep_" + state + ".png")).string() << "'\n"
       << "set title 'k-step residual of " << state << " (re-initialised every "
       << "k samples)'\nplot '" << data << "' u 1:" << col_kres(0, j)
       << " w l lc rgb '#c03030' t 'before', '' u 1:" << col_kres(1, j)
       << " w l lc rgb '#3050c0' t 'after'\n";
    gp << "unset object\nset output '" << (figures / ("overlay_" + state + ".png")).string()
       << "'\nset ylabel '" << state << " [" << units[j] << "]'\n"
       << "set title 'Measured vs simulated " << state << " (open loop)'\nplot '" << data
       << "' u 1:" << col_meas(j) << " w l lc rgb '#909090' t 'measured', '' u 1:" << col_sim(0, j)
       << " w l lc rgb '#c03030' t 'sim before', '' u 1:" << col_sim(1, j)
       << " w l lc rgb '#3050c0' t 'sim after'\n";
  }
  gp << "set terminal pngcairo size 700,600 font 'sans,9'\nset size ratio -1\n"
     << "set output '" << (figures / "track.png").string() << "'\n"
     << "set xlabel 'y east [m]'\nset ylabel 'x north [m]'\nset title 'Track, open loop'\n"
     << "plot '" << data << "' u 24:23 w l lc rgb '#909090' t 'measured', '' u 26:25 w l lc "
     << "rgb '#c03030' t 'sim before', '' u 28:27 w l lc rgb '#3050c0' t 'sim after'\n"
     << "set size noratio\nset terminal pngcairo size 1100,300 font 'sans,9'\n"
     << "set output '" << (figures / "position_error.png").string() << "'\n"
     << "set xlabel 't [s]'\nset ylabel 'error [m]'\nset title 'Open-loop position error'\n"
     << "plot '" << data << "' u 1:29 w l lc rgb '#c03030' t 'before', '' u 1:30 w l lc rgb "
     << "'#3050c0' t 'after'\n";
  const bool have_spectrum = !id.waves.frequency_rad_s.empty();
  if (have_spectrum) {
    std::ofstream spectrum((figures / "spectrum.dat").string());
    for (std::size_t i = 0; i < id.waves.frequency_rad_s.size(); ++i)
      spectrum << id.waves.frequency_rad_s[i] << ' ' << id.waves.mean_power[i] << '\n';
    gp << "set terminal pngcairo size 800,300 font 'sans,9'\nset logscale y\n"
       << "set output '" << (figures / "spectrum.png").string() << "'\n"
       << "set xlabel 'omega [rad/s]'\nset ylabel 'periodogram / white floor'\n"
       << "set title 'Residual periodogram (mean of u, v, r, whitened by table 3.1); waves "
       << "peak test'\nplot '" << (figures / "spectrum.dat").string()
       << "' u 1:2 w l lc rgb '#c03030' t 'residual, bare model', 1 w l lc rgb '#909090' t "
       << "'white floor'\nunset logscale y\n";
  }
  const std::string script = (figures / "plots.gp").string();
  simgap::write_text(script, gp.str());
  std::string warning;
  const std::string command =
      "gnuplot '" + script + "' > '" + (figures / "gnuplot.log").string() + "' 2>&1";
  if (std::system(command.c_str()) != 0)
    warning = "gnuplot failed (figures missing): see " + (figures / "gnuplot.log").string();

  // The page.
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>usv-sim-gap: "
    << html_escape(in.log_path) << "</title>\n<style>body{font-family:sans-serif;max-width:1150px;"
    << "margin:auto}table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #bbb;"
    << "padding:2px 6px;text-align:right}th{background:#eee}td.l{text-align:left}"
    << ".v{font-size:1.3em;font-weight:bold}</style></head><body>\n";
  h << "<h1>Sim vs measured: " << html_escape(in.log_path) << "</h1>\n<p>Model "
    << html_escape(in.model_path) << "; " << in.log->size() << " samples, "
    << fmt(in.log->duration_s(), "%.1f") << " s. Analysed in " << fmt(in.seconds, "%.2f")
    << " s.</p>\n";
  h << "<p class='v'>Verdict: " << id.verdict << "</p>\n<table><tr><th>effect</th><th>params "
    << "(95 % interval)</th><th>&Delta;BIC</th></tr>\n";
  for (const auto& e : id.effects) {
    h << "<tr><td class='l'>" << simgap::candidate(e.kind).name << "</td><td class='l'>";
    for (std::size_t p = 0; p < e.params.names.size(); ++p)
      h << e.params.names[p] << " = " << fmt(e.params.values[p]) << " [" << fmt(e.params.ci_low[p])
        << ", " << fmt(e.params.ci_high[p]) << "]<br>";
    h << "</td><td>" << fmt(e.delta_bic, "%.1f") << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const auto& a : id.alternatives)
    h << "<p>Not separable on this log: " << html_escape(a) << "</p>\n";
  h << "<p>Written: <code>" << html_escape(in.model_out) << "</code> (vessel) and <code>"
    << html_escape(in.effects_out) << "</code> (effects); the gap after is from re-running "
    << "them as loaded from disk.</p>\n";

  h << "<h2>Gap (RMS of the open-loop residual)</h2>\n<table><tr><th></th><th>u [m/s]</th>"
    << "<th>v [m/s]</th><th>r [rad/s]</th><th>position [m]</th></tr>\n";
  for (int s = 0; s < 2; ++s) {
    const simgap::Gap& g = s ? after.gap : before.gap;
    h << "<tr><td class='l'>" << (s ? "after" : "before") << "</td><td>" << fmt(g.u) << "</td><td>"
      << fmt(g.v) << "</td><td>" << fmt(g.r) << "</td><td>" << fmt(g.pos_m) << "</td></tr>\n";
  }
  h << "</table>\n<p>Noise floor (table 3.1): 0.01 m/s, 0.01 m/s, 0.002 rad/s.</p>\n";

  h << "<h2>Deciding statistics</h2>\n<p>Chi-square of the output-error residual (whitened by "
    << "the noise of table 3.1): bare model " << fmt(id.chi2_base, "%.1f") << ", with the "
    << "effects " << fmt(id.chi2_fitted, "%.1f") << ", for N = " << id.residual_count
    << " residuals (about N when the model explains the data). BIC = chi2 + k ln N.</p>\n";
  int round_number = 1;
  for (const auto& round : id.rounds) {
    h << "<table><tr><th colspan=3>greedy round " << round_number++ << "</th></tr><tr><th>"
      << "candidate</th><th>&Delta;BIC</th><th>held-out &Delta;chi2</th></tr>\n";
    for (std::size_t i = 0; i < round.trials.size(); ++i) {
      const auto& t = round.trials[i];
      const bool chosen = static_cast<int>(i) == round.chosen;
      h << "<tr" << (chosen ? " style='background:#dfd'" : "") << "><td class='l'>"
        << simgap::candidate(t.kind).name << "</td><td>" << fmt(t.delta_bic, "%.1f") << "</td><td>"
        << (t.delta_chi2_holdout != 0.0 ? fmt(t.delta_chi2_holdout, "%.1f") : "") << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  for (const auto& n : id.notes) h << "<p>" << html_escape(n) << "</p>\n";
  h << "<p>Waves test: the residual periodogram's peak is " << fmt(id.waves.peak_ratio, "%.1f")
    << " times the white floor";
  if (id.waves.detected) {
    h << ": waves found at omega_n = " << fmt(id.waves.natural_frequency_rad_s, "%.2f")
      << " rad/s, lambda = " << fmt(id.waves.damping, "%.3f")
      << ", K_w = " << fmt(id.waves.gain.x(), "%.0f") << " N north, "
      << fmt(id.waves.gain.y(), "%.0f") << " N east, " << fmt(id.waves.gain.z(), "%.0f")
      << " N m yaw, by maximum likelihood"
      << "; the deterministic candidates were judged on the innovations of the wave-plus-"
      << "noise Kalman filter (a random effect: the open-loop gap cannot shrink for it)";
  } else {
    h << ": no waves";
  }
  h << ".</p>\n";
  if (have_spectrum) h << "<img src='figures/spectrum.png'><br>\n";

  for (int s = 0; s < 2; ++s) {
    const simgap::ResidualAnalysis& a = s ? after : before;
    h << "<h3>Residual statistics " << (s ? "after" : "before") << "</h3>\n<table><tr><th>"
      << "state</th><th>chi2/sample</th><th>lag-1 autocorr.</th><th>Ljung-Box Q(20)</th><th>"
      << "p</th>";
    for (const char* d : simgap::kDemandNames) h << "<th>xcorr " << d << " (lag s)</th>";
    h << "</tr>\n";
    for (std::size_t j = 0; j < 3; ++j) {
      h << "<tr><td class='l'>" << kStateNames[j] << "</td><td>"
        << fmt(a.chi2_per_sample[j], "%.3f") << "</td><td>" << fmt(a.whiteness[j].lag1, "%.3f")
        << "</td><td>" << fmt(a.whiteness[j].ljung_box, "%.1f") << "</td><td>"
        << fmt(a.whiteness[j].p_value, "%.3g") << "</td>";
      for (std::size_t d = 0; d < 3; ++d)
        h << "<td>" << fmt(a.cross[j][d].peak, "%.3f") << " (" << fmt(a.cross[j][d].lag_s, "%.1f")
          << ")</td>";
      h << "</tr>\n";
    }
    h << "</table>\n<table><tr><th>regime</th><th>samples</th>";
    for (const char* st : kStateNames) h << "<th>" << st << " mean / RMS (k-step)</th>";
    for (const char* st : kStateNames) h << "<th>" << st << " mean / RMS (open loop)</th>";
    h << "</tr>\n";
    for (const auto& r : a.regimes) {
      h << "<tr><td class='l'>" << r.regime << "</td><td>" << r.samples << "</td>";
      for (std::size_t j = 0; j < 3; ++j)
        h << "<td>" << fmt(r.k_step[j].mean, "%.2e") << " / " << fmt(r.k_step[j].rms, "%.2e")
          << "</td>";
      for (std::size_t j = 0; j < 3; ++j)
        h << "<td>" << fmt(r.open_loop[j].mean, "%.2e") << " / " << fmt(r.open_loop[j].rms, "%.2e")
          << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  h << "<h2>Flagged windows (before)</h2>\n<table><tr><th>state</th><th>t0 [s]</th><th>t1 [s]"
    << "</th><th>chi2/sample</th><th>regime</th></tr>\n";
  for (const auto& w : before.windows)
    h << "<tr><td class='l'>" << w.state << "</td><td>" << fmt(w.t0, "%.1f") << "</td><td>"
      << fmt(w.t1, "%.1f") << "</td><td>" << fmt(w.chi2_per_sample, "%.2f") << "</td><td class='l'>"
      << w.regime << "</td></tr>\n";
  h << "</table>\n<h2>Figures</h2>\n";
  for (const char* st : kStateNames) {
    const std::string s = st;
    h << "<img src='figures/residual_" << s << ".png'><br>\n<img src='figures/kstep_" << s
      << ".png'><br>\n<img src='figures/overlay_" << s << ".png'><br>\n";
  }
  h << "<img src='figures/position_error.png'><br>\n<img src='figures/track.png'><br>\n";
  if (in.base_fit) {
    const auto& b = *in.base_fit;
    h << "<h2>Base model re-fit (appendix A)</h2>\n<p>chi2 " << fmt(b.chi2_before, "%.1f") << " -> "
      << fmt(b.chi2_after, "%.1f") << " over " << b.residual_count << " residuals, " << b.iterations
      << " iterations.</p>\n<table><tr><th>coefficient</th><th>value</th><th>"
      << "std. error</th></tr>\n";
    for (std::size_t i = 0; i < b.names.size(); ++i)
      h << "<tr><td class='l'>" << b.names[i] << "</td><td>" << fmt(b.values[i]) << "</td><td>"
        << fmt(b.std_error[i], "%.2g") << "</td></tr>\n";
    h << "</table>\n";
  }
  if (!warning.empty()) h << "<p><b>" << html_escape(warning) << "</b></p>\n";
  h << "</body></html>\n";
  simgap::write_text((fs::path(out_dir) / "report.html").string(), h.str());
  return warning;
}

}  // namespace usv::sim_gap_tool
