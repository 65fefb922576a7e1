#pragma once
// Figures for the reports, drawn by gnuplot (a well-kept plotting tool, not hand-made
// graphics). A Figure describes what to plot; render() writes its data file and gnuplot
// script next to the SVG it makes, so an engineer can re-run or restyle any figure by hand
// (`gnuplot fig.gp`). gnuplot runs as a child process; nothing here links against it.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace usv::report {

/// A figure could not be made (gnuplot missing or failing).
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One curve, set of points, bars or labelled points of a panel.
struct Series {
  std::string title;            // legend entry; "" = not in the legend
  std::vector<double> x, y;     // a NaN in x or y breaks a line there
  std::string style = "lines";  // gnuplot "with": lines, points, linespoints, steps, boxes
  std::string colour;           // "#rrggbb"; "" = gnuplot's default sequence
  double line_width = 1.5;
  int point_type = 7;  // filled circle
  double point_size = 0.6;
  int dash_type = 1;                // 1 solid, 2 dashed, 3 dotted
  bool right_axis = false;          // plotted against the y2 axis of its panel
  std::vector<std::string> labels;  // text at each point (same length as x); style "labels"
};

/// A line across a panel at a constant value, with its text.
struct ReferenceLine {
  double value = 0.0;
  std::string label;
  std::string colour = "#777777";
};

/// One plot area. Panels of a figure are stacked and share the x axis.
struct Panel {
  std::string y_label, y2_label;
  std::vector<Series> series;
  std::vector<ReferenceLine> horizontal_lines;
  std::optional<std::pair<double, double>> y_range, y2_range;  // a NaN bound: autoscale
  std::string legend = "top right";                            // gnuplot key position, or "off"
  bool logscale_y = false;
};

/// A figure: one SVG file made of one or more stacked panels.
struct Figure {
  std::string name;  // file stem: <name>.svg, <name>.dat, <name>.gp
  std::string title;
  std::string x_label;
  std::vector<Panel> panels;
  // Drawn in every panel; their text inside a single panel, above the top one of a stack.
  std::vector<ReferenceLine> vertical_lines;
  std::optional<std::pair<double, double>> x_range;
  bool equal_scale = false;  // same length per pixel on both axes (paths)
  double tic_step = 0.0;     // > 0: the same tic spacing on x and y (paths)
  bool x_reversed = false;   // x grows to the left
  bool boxes_filled = false;
  double box_width = 0.0;  // for style "boxes"; 0 = gnuplot's choice
  int width_px = 960;
  int height_px = 540;
};

/// A round tic spacing (1, 2 or 5 times a power of ten) giving about `tics` tics over `span`.
double nice_step(double span, int tics = 8);

/// True when the figure has at least one point to draw.
bool has_data(const Figure& figure);

/// The gnuplot data file of a figure: one block (gnuplot "index") per series, in panel order.
std::string data_text(const Figure& figure);

/// The gnuplot script that draws `figure` from `data_file` into the SVG `svg_file` (both
/// names relative to the script's directory, where gnuplot is run).
std::string script_text(const Figure& figure, const std::string& data_file,
                        const std::string& svg_file);

/// Finds and runs gnuplot.
class Gnuplot {
 public:
  /// `explicit_path` if given (must be executable), else `gnuplot` on $PATH. Throws
  /// PlotError saying how to install it when there is none.
  static Gnuplot find(const std::string& explicit_path = "");
  /// Writes <dir>/<name>.dat and .gp, runs gnuplot in `dir`, checks that the SVG exists and is
  /// not empty. Returns the SVG's file name (relative to dir). Throws PlotError with gnuplot's
  /// own messages on failure.
  std::string render(const Figure& figure, const std::string& dir) const;
  const std::string& path() const { return path_; }

 private:
  explicit Gnuplot(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace usv::report
