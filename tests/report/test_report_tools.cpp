// usv-report on a real recording of the process stack (calm scenario, synchronous mode), the
// page in headless Chromium, the tool's errors, and the campaign report of usv-campaign.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "mcap/mcap.hpp"
#include "png_stats.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

const std::string kTools = std::string(USV_BINARY_DIR) + "/tools/node_modules";
const std::string kChromium = "/usr/bin/chromium";

std::string work_dir(const std::string& name) {
  std::string pattern = std::string(USV_BINARY_DIR) + "/tests/" + name + "-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

off_t file_size(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 ? info.st_size : -1;
}

/// The src of every <img> of a page.
std::vector<std::string> images_of(const std::string& html) {
  std::vector<std::string> out;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

struct PageCheck {
  int exit_code = -1;
  std::string output;
};

/// Opens `page` in headless Chromium through tests/report/check_page.js.
PageCheck check_page(const std::string& page, const std::string& screenshot) {
  const std::string profile = work_dir("chromium-profile");  // a fresh --user-data-dir
  Process node({"/usr/bin/env", "NODE_PATH=" + kTools, "node",
                std::string(USV_SOURCE_DIR) + "/tests/report/check_page.js", page, screenshot,
                profile, kChromium});
  PageCheck check;
  check.exit_code = node.wait(120s);
  node.wait_for_output("}", 10s);  // the JSON line, once the pipe has drained
  check.output = node.output();
  return check;
}

bool browser_available() {
  return ::access(kChromium.c_str(), X_OK) == 0 &&
         ::access((kTools + "/playwright-core/package.json").c_str(), R_OK) == 0;
}

const char* const kBrowserMissing =
    "needs /usr/bin/chromium (deploy/packages.txt) and playwright-core in build/tools "
    "(deploy/setup.sh)";

// One stack run and its report, shared by the tests of this suite.
class ReportOfAStackRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = work_dir("report-calm");
    recording_ = dir_ + "/calm.mcap";
    Process stack(stack_command("calm", {"--sync", "--seed", "1", "--record", recording_}));
    stack_code_ = stack.wait(120s);
    stack.wait_for_output("OUTCOME", 10s);
    stack_output_ = stack.output();
    Process report({kBin + "usv-report", recording_, "--out", dir_ + "/report"});
    report_code_ = report.wait(120s);
    report.wait_for_output("index.html", 10s);
    report_output_ = report.output();
  }
  static std::string dir_, recording_, stack_output_, report_output_;
  static int stack_code_, report_code_;
};
std::string ReportOfAStackRun::dir_, ReportOfAStackRun::recording_,
    ReportOfAStackRun::stack_output_, ReportOfAStackRun::report_output_;
int ReportOfAStackRun::stack_code_ = -1, ReportOfAStackRun::report_code_ = -1;

TEST_F(ReportOfAStackRun, WritesEveryFigureAndThePageReferencesEachOne) {
  ASSERT_EQ(stack_code_, 0) << stack_output_.substr(
      stack_output_.size() > 3000 ? stack_output_.size() - 3000 : 0);
  ASSERT_EQ(report_code_, 0) << report_output_;
  const std::string html = read(dir_ + "/report/index.html");
  ASSERT_FALSE(html.empty());
  // A full calm recovery has every topic: no figure may be left out.
  EXPECT_EQ(html.find("class=\"omitted\""), std::string::npos) << report_output_;
  const std::vector<std::string> expected = {
      "path.svg",           "path_recovery_area.svg", "heading.svg",   "surge.svg",
      "sideways_error.svg", "stinger_jets.svg",       "velocities.svg"};
  const std::vector<std::string> images = images_of(html);
  EXPECT_EQ(images, expected);
  for (const std::string& svg : expected) {
    const std::string path = dir_ + "/report/" + svg;
    EXPECT_GT(file_size(path), 2000) << svg;
    EXPECT_NE(read(path).find("</svg>"), std::string::npos) << svg;
  }
  // The summary says what happened, as the stack did.
  EXPECT_NE(stack_output_.find("RECOVERED"), std::string::npos);
  EXPECT_NE(html.find("<td>RECOVERED</td>"), std::string::npos);
  EXPECT_NE(html.find("sideways error at contact, attempt 1"), std::string::npos);
  EXPECT_NE(html.find("RECOVERY_RUN"), std::string::npos);
  // Axis labels with units are in the figures.
  const std::string path_svg = read(dir_ + "/report/path.svg");
  EXPECT_NE(path_svg.find("East [m]"), std::string::npos);
  EXPECT_NE(path_svg.find("North [m]"), std::string::npos);
  EXPECT_NE(read(dir_ + "/report/heading.svg").find("yaw demand [%]"), std::string::npos);
}

TEST_F(ReportOfAStackRun, PageLoadsInHeadlessChromiumWithoutErrorsAndIsNotBlank) {
  ASSERT_EQ(report_code_, 0) << report_output_;
  ASSERT_TRUE(browser_available()) << kBrowserMissing;
  const std::string screenshot = dir_ + "/screenshot.png";
  const PageCheck check = check_page(dir_ + "/report/index.html", screenshot);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("\"errors\":[]"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("\"images\":7"), std::string::npos) << check.output;
  const PngStats png = png_stats(screenshot);
  EXPECT_GE(png.width, 1000u);
  EXPECT_GT(png.height, 3000u);  // a full page of figures, not a viewport of nothing
  EXPECT_GT(png.distinct_colours, 100u);
  EXPECT_GT(png.non_background_fraction, 0.05);
}

TEST(PageCheck, CatchesAScriptErrorAndAMissingFigure) {
  ASSERT_TRUE(browser_available()) << kBrowserMissing;
  const std::string dir = work_dir("broken-page");
  {
    std::ofstream page(dir + "/index.html");
    page << "<!DOCTYPE html><html><head><link rel=\"icon\" href=\"data:,\"></head><body>"
            "<img src=\"missing.svg\"><script>undefined_function();</script></body></html>";
  }
  const PageCheck check = check_page(dir + "/index.html", dir + "/shot.png");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("undefined_function"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("missing.svg"), std::string::npos) << check.output;
}

TEST(UsvReport, RefusesAFileThatIsNotMcap) {
  const std::string dir = work_dir("not-mcap");
  {
    std::ofstream f(dir + "/notes.txt");
    f << "these are not the messages you are looking for\n";
  }
  Process report({kBin + "usv-report", dir + "/notes.txt", "--out", dir + "/out"});
  EXPECT_EQ(report.wait(30s), 1);
  // The output pipe may still be draining after the exit.
  EXPECT_TRUE(report.wait_for_output("MCAP", 5s)) << report.output();
}

TEST(UsvReport, SaysHowToGetGnuplotWhenItIsMissing) {
  const std::string dir = work_dir("no-gnuplot");
  Process report({kBin + "usv-report", dir + "/any.mcap", "--out", dir + "/out", "--gnuplot",
                  dir + "/no-such-gnuplot"});
  EXPECT_EQ(report.wait(30s), 1);
  EXPECT_TRUE(report.wait_for_output("gnuplot-nox", 5s)) << report.output();
}

TEST(UsvReport, ARecordingWithoutMissionTopicsGetsItsFiguresOmittedWithANote) {
  // Only navigation: a path and the speeds can be drawn, the rest is explained.
  const std::string dir = work_dir("nav-only");
  mcap::Writer writer;
  writer.open(dir + "/nav.mcap");
  const std::uint16_t schema = writer.add_schema("usv::msg::NavState", "omgidl", "");
  const std::uint16_t channel = writer.add_channel(schema, "nav/state", "cdr", {});
  idl::TypeSupport<msg::NavState>::PubSubType type;
  for (int k = 0; k < 50; ++k) {
    msg::NavState n;
    n.stamp_ns(k * 100'000'000LL);
    n.seq(static_cast<std::uint64_t>(k + 1));
    n.x_m(0.2 * k);
    n.y_m(0.05 * k * k * 0.1);
    n.u_mps(2.0);
    n.position_valid(true);
    n.heading_valid(true);
    n.velocity_valid(true);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&n)());
    ASSERT_TRUE(type.serialize(&n, &payload));
    mcap::Message m;
    m.channel_id = channel;
    m.log_time_ns = m.publish_time_ns = static_cast<std::uint64_t>(n.stamp_ns());
    m.data.assign(reinterpret_cast<const char*>(payload.data), payload.length);
    writer.write(m);
  }
  writer.close();
  Process report({kBin + "usv-report", dir + "/nav.mcap", "--out", dir + "/out", "--quiet"});
  ASSERT_EQ(report.wait(60s), 0) << report.output();
  const std::string html = read(dir + "/out/index.html");
  EXPECT_NE(html.find("class=\"omitted\""), std::string::npos);
  EXPECT_NE(html.find("no recovery run in this recording"), std::string::npos);
  EXPECT_NE(html.find("Topics not in this recording"), std::string::npos);
  const std::vector<std::string> images = images_of(html);
  EXPECT_NE(std::find(images.begin(), images.end(), "path.svg"), images.end());
  EXPECT_EQ(std::find(images.begin(), images.end(), "sideways_error.svg"), images.end());
  for (const std::string& svg : images) EXPECT_GT(file_size(dir + "/out/" + svg), 1000) << svg;
}

TEST(CampaignReport, TenRunsGiveTheSuccessTableHistogramAndOverlaidPaths) {
  const std::string dir = work_dir("campaign");
  Process campaign({kBin + "usv-campaign", "--scenario", kConfig + "scenarios/calm.yaml", "--runs",
                    "10", "--seed", "1", "--jobs", "2", "--json", dir + "/calm.json", "--report",
                    dir + "/report", "--quiet"});
  ASSERT_EQ(campaign.wait(300s), 0) << campaign.output();
  const std::string html = read(dir + "/report/index.html");
  ASSERT_FALSE(html.empty()) << campaign.output();
  const std::vector<std::string> images = images_of(html);
  EXPECT_EQ(images, (std::vector<std::string>{"sideways_histogram.svg", "paths_overlay.svg",
                                              "paths_overlay_near.svg"}));
  for (const std::string& svg : images) EXPECT_GT(file_size(dir + "/report/" + svg), 2000) << svg;
  EXPECT_NE(html.find("recovered [95 % CI]"), std::string::npos);
  EXPECT_NE(html.find("<td>calm</td>"), std::string::npos);
  // Ten runs, all of them overlaid (fewer than --report-paths): ten path blocks.
  const std::string data = read(dir + "/report/paths_overlay.dat");
  std::size_t blocks = 0;
  for (std::size_t at = data.find("\n\n\n"); at != std::string::npos;
       at = data.find("\n\n\n", at + 3)) {
    ++blocks;
  }
  EXPECT_GE(blocks, 10u);  // 10 paths, then starts and markers

  // The JSON keeps the paths, so a merge makes the same report (the paths and the histogram;
  // the merge does not know the preset's RV distance, so it draws no RV point).
  Process merged({kBin + "usv-campaign", "--merge", dir + "/calm.json", "--report", dir + "/merged",
                  "--quiet"});
  ASSERT_EQ(merged.wait(60s), 0) << merged.output();
  const std::string merged_data = read(dir + "/merged/paths_overlay.dat");
  const std::string paths_only = data.substr(0, data.find("# start"));
  EXPECT_EQ(merged_data.substr(0, merged_data.find("# start")), paths_only);
  EXPECT_GT(paths_only.size(), 1000u);
  EXPECT_EQ(read(dir + "/merged/sideways_histogram.dat"),
            read(dir + "/report/sideways_histogram.dat"));
}

}  // namespace
}  // namespace usv::test
