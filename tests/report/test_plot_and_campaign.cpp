// The gnuplot figure files, the page, and the campaign report's series.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "lockstep/campaign.hpp"
#include "report/campaign_report.hpp"
#include "report/page.hpp"
#include "report/plot.hpp"

namespace usv::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string temp_dir(const std::string& name) {
  std::string pattern = ::testing::TempDir() + name + "-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Figure two_lines() {
  Figure f;
  f.name = "two_lines";
  f.title = "a_b title";
  f.x_label = "time [s]";
  Panel p;
  p.y_label = "speed [m/s]";
  Series a;
  a.title = "with a gap";
  a.x = {0, 1, 2, 3};
  a.y = {0, 1, kNaN, 3};
  Series empty;
  empty.title = "no data";
  p.series = {a, empty};
  f.panels = {p};
  return f;
}

TEST(PlotData, NanBreaksTheLineAndEmptySeriesAreLeftOut) {
  const std::string data = data_text(two_lines());
  EXPECT_NE(data.find("1 1\n\n3 3\n"), std::string::npos) << data;
  EXPECT_EQ(data.find("no data"), std::string::npos);
  const std::string script = script_text(two_lines(), "two_lines.dat", "two_lines.svg");
  // Only the series with data is plotted, from block 0.
  EXPECT_NE(script.find("index 0"), std::string::npos);
  EXPECT_EQ(script.find("index 1"), std::string::npos);
  // Enhanced-text markup characters print as written.
  EXPECT_NE(script.find("a\\\\_b title"), std::string::npos) << script;
  EXPECT_NE(script.find("set output 'two_lines.svg'"), std::string::npos);
}

TEST(PlotData, AFigureWithOnlyEmptySeriesHasNoData) {
  Figure f = two_lines();
  f.panels[0].series.erase(f.panels[0].series.begin());
  EXPECT_FALSE(has_data(f));
  EXPECT_TRUE(has_data(two_lines()));
}

TEST(Gnuplot, AMissingExecutableSaysHowToInstallIt) {
  try {
    Gnuplot::find("/nonexistent/gnuplot");
    FAIL() << "no error";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
  }
}

TEST(Gnuplot, RendersAStackedFigureToANonEmptySvgWithItsScriptAndData) {
  const std::string dir = temp_dir("plot");
  Figure f = two_lines();
  f.panels.push_back(f.panels[0]);
  f.panels[1].series[0].right_axis = true;
  f.panels[1].y2_label = "demand [%]";
  f.vertical_lines = {{1.5, "ALIGN", "#999999"}};
  const std::string svg = Gnuplot::find().render(f, dir);
  EXPECT_EQ(svg, "two_lines.svg");
  const std::string text = read(dir + "/" + svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("ALIGN"), std::string::npos);
  EXPECT_NE(text.find("speed [m/s]"), std::string::npos);
  struct stat info {};
  EXPECT_EQ(::stat((dir + "/two_lines.gp").c_str(), &info), 0);
  EXPECT_EQ(::stat((dir + "/two_lines.dat").c_str(), &info), 0);
}

TEST(Gnuplot, AFailingScriptReportsGnuplotsOwnMessage) {
  const std::string dir = temp_dir("plot-bad");
  Figure f = two_lines();
  f.panels[0].series[0].style = "no_such_style";
  try {
    Gnuplot::find().render(f, dir);
    FAIL() << "no error";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("two_lines.gp"), std::string::npos) << e.what();
  }
}

TEST(Page, EscapesTextAndListsItsFigures) {
  Page page("A <b> & c");
  page.figure("x.svg", "caption \"q\"");
  page.omitted("y", "no <data>");
  const std::string html = page.html();
  EXPECT_NE(html.find("A &lt;b&gt; &amp; c"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"x.svg\""), std::string::npos);
  EXPECT_NE(html.find("no &lt;data&gt;"), std::string::npos);
  EXPECT_EQ(page.figures(), std::vector<std::string>{"x.svg"});
}

lockstep::RunResult run_with_contacts(std::uint64_t seed, std::vector<double> sideways,
                                      std::vector<bool> latched) {
  lockstep::RunResult r;
  r.seed = seed;
  for (std::size_t i = 0; i < sideways.size(); ++i) {
    lockstep::ContactRecord c;
    c.sideways_error_m = sideways[i];
    c.latched = latched[i];
    c.outcome = latched[i] ? "latched" : "miss";
    c.attempt = static_cast<int>(i) + 1;
    r.contacts.push_back(c);
  }
  r.recovered = !latched.empty() && latched.back();
  r.attempts = static_cast<int>(sideways.size());
  return r;
}

TEST(SidewaysHistogram, CountsEveryContactInItsBinSplitByLatch) {
  const std::vector<lockstep::RunResult> runs = {
      run_with_contacts(1, {0.015, -0.35}, {true, false}),
      run_with_contacts(2, {0.011}, {true}),
      run_with_contacts(3, {0.25}, {false}),
  };
  const Histogram h = sideways_histogram(runs);
  // Data span -0.35..0.25 is inside the +-0.3 m minimum view widened to -0.35: 0.02 m bins.
  EXPECT_DOUBLE_EQ(h.width_m, 0.02);
  int latched = 0, not_latched = 0;
  for (std::size_t i = 0; i < h.bins(); ++i) {
    latched += h.latched[i];
    not_latched += h.not_latched[i];
  }
  EXPECT_EQ(latched, 2);
  EXPECT_EQ(not_latched, 2);
  // Both latched contacts (0.011, 0.015) fall in the bin [0.00, 0.02).
  const auto bin = static_cast<std::size_t>(std::floor((0.011 - h.low_m) / h.width_m));
  EXPECT_EQ(h.latched[bin], 2);
  EXPECT_NEAR(h.centre(bin), 0.01, 1e-9);
  EXPECT_LE(h.low_m, -0.35);
  EXPECT_GE(h.low_m + h.width_m * h.bins(), 0.3);
}

TEST(SidewaysHistogram, WideSpreadsGetWiderBinsNotMoreOfThem) {
  const std::vector<lockstep::RunResult> runs = {run_with_contacts(1, {-3.0, 4.0}, {false, false})};
  const Histogram h = sideways_histogram(runs, 40);
  EXPECT_LE(h.bins(), 40u);
  EXPECT_DOUBLE_EQ(h.width_m, 0.2);
}

TEST(RelativePaths, AreInTheAuvFrameWhateverTheAuvHeading) {
  lockstep::RunResult r;
  r.seed = 9;
  r.recovered = true;
  // AUV nose at (100, 50) heading east; the USV 20 m east of it (ahead), then 3 m south
  // (starboard of an AUV heading east).
  r.path = {lockstep::PathSample{0.0, 100.0, 70.0, 100.0, 50.0, M_PI / 2},
            lockstep::PathSample{1.0, 97.0, 50.0, 100.0, 50.0, M_PI / 2}};
  lockstep::RunResult no_path;
  const auto paths = relative_paths({no_path, r}, 10);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].seed, 9u);
  EXPECT_NEAR(paths[0].along_m[0], 20.0, 1e-9);
  EXPECT_NEAR(paths[0].across_m[0], 0.0, 1e-9);
  EXPECT_NEAR(paths[0].along_m[1], 0.0, 1e-9);
  EXPECT_NEAR(paths[0].across_m[1], 3.0, 1e-9);
}

TEST(KeepsPath, SpreadsAboutCountRunsEvenlyAndIsBounded) {
  int kept = 0;
  std::set<int> indices;
  for (int i = 0; i < 1000; ++i) {
    if (lockstep::keeps_path(i, 1000, 50)) {
      ++kept;
      indices.insert(i);
    }
  }
  EXPECT_EQ(kept, 50);
  EXPECT_EQ(*indices.begin(), 0);
  EXPECT_GE(*indices.rbegin(), 900);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(lockstep::keeps_path(i, 10, 50));
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(lockstep::keeps_path(i, 10, 0));
}

TEST(CampaignJson, PathsSurviveTheRoundTrip) {
  lockstep::CampaignSpec spec{"calm", "table_5_2", 1, 1, ""};
  lockstep::RunResult r = run_with_contacts(1, {0.05}, {true});
  r.final_phase = "RECOVERED";
  r.path = {lockstep::PathSample{0.0, 1.5, 2.5, 0.0, 0.0, 0.25},
            lockstep::PathSample{1.0, 1.0, 2.0, 0.0, 0.0, 0.25}};
  const std::string dir = temp_dir("json");
  {
    std::ofstream out(dir + "/c.json");
    out << lockstep::campaign_json(spec, {r}, 3);
  }
  lockstep::CampaignSpec read_spec;
  int max_attempts = 0;
  const auto runs = lockstep::read_campaign_json(dir + "/c.json", read_spec, max_attempts);
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_EQ(runs[0].path.size(), 2u);
  EXPECT_DOUBLE_EQ(runs[0].path[1].y_m, 2.0);
  EXPECT_DOUBLE_EQ(runs[0].path[0].auv_psi_rad, 0.25);
}

}  // namespace
}  // namespace usv::report
