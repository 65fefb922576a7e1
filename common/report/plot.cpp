#include "report/plot.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace usv::report {
namespace {

bool finite_point(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

bool series_has_data(const Series& s) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (finite_point(s.x[i], s.y[i])) return true;
  }
  return false;
}

/// A text for a double-quoted gnuplot string in enhanced mode: the characters that enhanced
/// text would take as markup are escaped, so labels print as written.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\\\\\";
        break;
      case '_':
      case '^':
      case '{':
      case '}':
      case '@':
      case '&':
      case '~':
        out += "\\\\";
        out += c;
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

/// A file name for a gnuplot script (single quotes: no escapes at all).
std::string file_quoted(const std::string& name) {
  std::string out = "'";
  for (char c : name) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

/// A gnuplot range; a bound that is not finite is left to autoscaling.
std::string range(const std::pair<double, double>& r) {
  auto bound = [](double v) { return std::isfinite(v) ? number(v) : std::string("*"); };
  return "[" + bound(r.first) + ":" + bound(r.second) + "]";
}

/// The plot clause of one series (index = its block in the data file).
std::string plot_clause(const Series& s, int index, const Figure& figure) {
  std::ostringstream out;
  out << "data index " << index;
  const bool labels = s.style == "labels";
  out << (labels ? " using 1:2:3" : " using 1:2");
  if (labels) {
    // Text colour before the point style; the point's colour inside it.
    const std::string colour = s.colour.empty() ? "#000000" : s.colour;
    out << " with labels tc rgb '" << colour << "' point pt " << s.point_type << " ps "
        << number(s.point_size * 1.6) << " lc rgb '" << colour
        << "' offset char 0.6,0.6 left font \",10\" noenhanced";
  } else {
    out << " with " << s.style;
    if (s.style == "boxes") {
      out << (figure.boxes_filled ? " fs solid 0.75 border lc rgb '#333333'" : " fs empty");
    }
    if (s.style != "points") out << " lw " << number(s.line_width) << " dt " << s.dash_type;
    if (s.style == "points" || s.style == "linespoints") {
      out << " pt " << s.point_type << " ps " << number(s.point_size);
    }
    if (!s.colour.empty()) out << " lc rgb '" << s.colour << "'";
  }
  if (s.right_axis) out << " axes x1y2";
  out << (s.title.empty() ? " notitle" : " title " + quoted(s.title));
  return out.str();
}

}  // namespace

double nice_step(double span, int tics) {
  if (!(span > 0.0) || tics < 1) return 1.0;
  const double raw = span / tics;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

bool has_data(const Figure& figure) {
  for (const Panel& p : figure.panels) {
    for (const Series& s : p.series) {
      if (series_has_data(s)) return true;
    }
  }
  return false;
}

std::string data_text(const Figure& figure) {
  std::ostringstream out;
  out << "# " << figure.title << "\n";
  for (const Panel& panel : figure.panels) {
    for (const Series& s : panel.series) {
      if (!series_has_data(s)) continue;
      out << "# " << (s.title.empty() ? "(series)" : s.title) << "\n";
      const std::size_t n = std::min(s.x.size(), s.y.size());
      bool broken = true;  // no blank line at the start of a block
      for (std::size_t i = 0; i < n; ++i) {
        if (!finite_point(s.x[i], s.y[i])) {
          if (!broken) out << "\n";  // a blank line breaks the line in gnuplot
          broken = true;
          continue;
        }
        out << number(s.x[i]) << ' ' << number(s.y[i]);
        if (s.style == "labels") {
          std::string text = i < s.labels.size() ? s.labels[i] : "";
          for (char& c : text) {
            if (c == '"') c = '\'';
          }
          out << " \"" << text << "\"";
        }
        out << "\n";
        broken = false;
      }
      out << "\n\n";  // two blank lines end a block (gnuplot index)
    }
  }
  return out.str();
}

std::string script_text(const Figure& figure, const std::string& data_file,
                        const std::string& svg_file) {
  std::ostringstream gp;
  gp << "# gnuplot script written by the USV report; run `gnuplot " << figure.name << ".gp`\n";
  gp << "set terminal svg size " << figure.width_px << "," << figure.height_px
     << " dynamic enhanced font 'Helvetica,13' background rgb '#ffffff'\n";
  gp << "set output " << file_quoted(svg_file) << "\n";
  gp << "set encoding utf8\n";
  gp << "data = " << file_quoted(data_file) << "\n";
  gp << "set grid xtics ytics lc rgb '#d8d8d8' lw 1 dt 1\n";
  gp << "set border lc rgb '#404040'\n";
  gp << "set key opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1 font ',11'\n";
  gp << "set style textbox opaque noborder\n";
  if (figure.x_range) gp << "set xrange " << range(*figure.x_range) << "\n";
  if (figure.x_reversed) gp << "set xrange [*:*] reverse\n";
  if (figure.x_reversed && figure.x_range) {
    gp << "set xrange " << range(*figure.x_range) << " reverse\n";
  }
  if (figure.equal_scale) gp << "set size ratio -1\n";
  if (figure.tic_step > 0.0) {
    gp << "set xtics " << number(figure.tic_step) << "\nset ytics " << number(figure.tic_step)
       << "\n";
  }
  if (figure.box_width > 0.0) gp << "set boxwidth " << number(figure.box_width) << " absolute\n";

  const std::size_t panels = figure.panels.size();
  bool any_y2 = false;
  for (const Panel& p : figure.panels) {
    for (const Series& s : p.series) any_y2 = any_y2 || s.right_axis;
  }
  const bool stacked = panels > 1;
  if (stacked) {
    gp << "set multiplot title " << quoted(figure.title) << " font ',15'\n";
    gp << "set lmargin at screen 0.09\n";
    gp << "set rmargin at screen " << (any_y2 ? "0.90" : "0.97") << "\n";
  } else {
    gp << "set title " << quoted(figure.title) << " font ',15'\n";
  }

  int index = 0;
  int arrow_tag = 1;
  for (const ReferenceLine& v : figure.vertical_lines) {
    gp << "set arrow " << arrow_tag++ << " from " << number(v.value) << ", graph 0 to "
       << number(v.value) << ", graph 1 nohead back lc rgb '" << v.colour << "' lw 1 dt 2\n";
  }
  // In a stack the phase names stand above the top panel (rotated, about 90 px long).
  bool labelled = false;
  for (const ReferenceLine& v : figure.vertical_lines) labelled = labelled || !v.label.empty();
  const double label_room = stacked && labelled ? 95.0 / std::max(figure.height_px, 200) : 0.0;
  const double top = 0.92 - label_room, bottom = 0.09;
  const double height = panels > 0 ? (top - bottom) / static_cast<double>(panels) : 0.0;
  for (std::size_t p = 0; p < panels; ++p) {
    const Panel& panel = figure.panels[p];
    if (stacked) {
      gp << "set tmargin at screen " << number(top - height * static_cast<double>(p)) << "\n";
      gp << "set bmargin at screen " << number(top - height * static_cast<double>(p + 1) + 0.035)
         << "\n";
    }
    // Text of the vertical lines in the top panel only.
    if (p == 0) {
      int label_tag = 1;
      for (const ReferenceLine& v : figure.vertical_lines) {
        if (v.label.empty()) continue;
        gp << "set label " << label_tag++ << " " << quoted(v.label) << " at " << number(v.value)
           << (stacked ? ", graph 1 rotate by 90 left offset char 0.2,0.4"
                       : ", graph 0.98 rotate by 90 right offset char -0.4,0")
           << " font ',9' tc rgb '#404040' front\n";
      }
    } else {
      gp << "unset label\n";
    }
    if (p + 1 == panels || !stacked) {
      gp << "set xlabel " << quoted(figure.x_label) << "\n";
      gp << "set format x '%g'\n";
    } else {
      gp << "unset xlabel\n";
      gp << "set format x ''\n";
    }
    gp << "set ylabel " << quoted(panel.y_label) << "\n";
    gp << (panel.y_range ? "set yrange " + range(*panel.y_range) : std::string("set yrange [*:*]"))
       << "\n";
    gp << (panel.logscale_y ? "set logscale y\n" : "unset logscale y\n");
    bool has_y2 = false;
    for (const Series& s : panel.series) has_y2 = has_y2 || s.right_axis;
    if (has_y2) {
      gp << "set ytics nomirror\nset y2tics\nset y2label " << quoted(panel.y2_label) << "\n";
      gp << (panel.y2_range ? "set y2range " + range(*panel.y2_range)
                            : std::string("set y2range [*:*]"))
         << "\n";
    } else {
      gp << "set ytics mirror\nunset y2tics\nunset y2label\n";
    }
    gp << (panel.legend == "off" ? std::string("set key off") : "set key on " + panel.legend)
       << "\n";
    std::vector<std::string> clauses;
    for (const Series& s : panel.series) {
      if (!series_has_data(s)) continue;
      clauses.push_back(plot_clause(s, index++, figure));
    }
    int line_tag = 100;
    for (const ReferenceLine& h : panel.horizontal_lines) {
      gp << "set arrow " << line_tag << " from graph 0, first " << number(h.value)
         << " to graph 1, first " << number(h.value) << " nohead back lc rgb '" << h.colour
         << "' lw 1.2 dt 4\n";
      if (!h.label.empty()) {
        gp << "set label " << line_tag << " " << quoted(h.label) << " at graph 0.01, first "
           << number(h.value) << " left offset 0,0.6 font ',9' tc rgb '" << h.colour << "' front\n";
      }
      ++line_tag;
    }
    if (clauses.empty()) {
      gp << "set label 99 'no data' at graph 0.5, graph 0.5 center\n";
      gp << "plot [0:1] [0:1] 2 notitle\n";
      gp << "unset label 99\n";
    } else {
      gp << "plot ";
      for (std::size_t i = 0; i < clauses.size(); ++i) {
        gp << (i == 0 ? "" : ", \\\n     ") << clauses[i];
      }
      gp << "\n";
    }
    for (int tag = 100; tag < line_tag; ++tag)
      gp << "unset arrow " << tag << "\nunset label " << tag << "\n";
  }
  if (stacked) gp << "unset multiplot\n";
  gp << "set output\n";
  return gp.str();
}

Gnuplot Gnuplot::find(const std::string& explicit_path) {
  const std::string install_hint =
      "install it (Debian package gnuplot-nox, listed in deploy/packages.txt) or give "
      "--gnuplot PATH";
  if (!explicit_path.empty()) {
    if (::access(explicit_path.c_str(), X_OK) != 0) {
      throw PlotError("gnuplot not found at " + explicit_path + ": " + install_hint);
    }
    return Gnuplot(explicit_path);
  }
  const char* path_env = std::getenv("PATH");
  std::stringstream dirs(path_env ? path_env : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return Gnuplot(candidate);
  }
  throw PlotError("gnuplot not found on PATH: " + install_hint);
}

std::string Gnuplot::render(const Figure& figure, const std::string& dir) const {
  const std::string data_file = figure.name + ".dat";
  const std::string script_file = figure.name + ".gp";
  const std::string svg_file = figure.name + ".svg";
  const std::string log_file = dir + "/" + figure.name + ".log";
  {
    std::ofstream data(dir + "/" + data_file);
    data << data_text(figure);
    std::ofstream script(dir + "/" + script_file);
    script << script_text(figure, data_file, svg_file);
    if (!data || !script) throw PlotError("cannot write the figure files in " + dir);
  }
  ::unlink((dir + "/" + svg_file).c_str());
  const pid_t pid = ::fork();
  if (pid < 0) throw PlotError(std::string("cannot start gnuplot: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: run in the output directory with no input, its messages into the log file.
    const int null_in = ::open("/dev/null", O_RDONLY);
    const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (null_in < 0 || log < 0 || ::chdir(dir.c_str()) != 0) ::_exit(126);
    ::dup2(null_in, STDIN_FILENO);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    std::string program = path_;
    std::string script = script_file;
    char* argv[] = {program.data(), script.data(), nullptr};
    ::execv(argv[0], argv);
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ifstream log_in(log_file);
  std::stringstream messages;
  messages << log_in.rdbuf();
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  struct stat info {};
  const bool written = ::stat((dir + "/" + svg_file).c_str(), &info) == 0 && info.st_size > 0;
  if (!ok || !written) {
    throw PlotError("gnuplot (" + path_ + ") failed on " + dir + "/" + script_file +
                    (WIFEXITED(status) ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                                       : std::string(" (killed)")) +
                    ": " + messages.str());
  }
  if (messages.str().empty()) ::unlink(log_file.c_str());
  return svg_file;
}

}  // namespace usv::report
