// usv-report: the test-day report of one recording: an index.html with the figures engineers
// look at (the thesis's figures 5.11-5.13 and 5.18, the sideways error of each recovery
// attempt, Stinger and jets), drawn by gnuplot. Figures whose topics the recording lacks are
// left out with a note.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "adapter/recording.hpp"
#include "cli/args.hpp"
#include "report/page.hpp"
#include "report/plot.hpp"
#include "usv_report/mission_report.hpp"
#include "usv_report/mission_series.hpp"

int main(int argc, char** argv) {
  std::string out_dir, gnuplot_path, title;
  bool quiet = false;
  usv::cli::ArgParser args("usv-report RECORDING",
                           "Writes the report of one recording (MCAP from usv-recorder or "
                           "usv-stack --record): DIR/index.html with gnuplot figures (SVG), "
                           "their data and scripts.");
  args.option("--out", out_dir, "output directory (created if needed)", "DIR", true);
  args.option("--gnuplot", gnuplot_path, "gnuplot executable (default: gnuplot on PATH)", "FILE");
  args.option("--title", title, "page title (default: from the file name)", "TEXT");
  args.flag("--quiet", quiet, "no progress line");
  args.epilog(
      "Example:\n"
      "  usv-report recordings/mission-normal-seed1.mcap --out report/\n"
      "  then open report/index.html\n"
      "Exit codes: 0 written, 1 error (not MCAP, gnuplot missing or failing), 2 bad command "
      "line.");

  // The recording is the one positional argument; everything else goes to the parser.
  std::string recording_path;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool takes_value = (a == "--out" || a == "--gnuplot" || a == "--title");
    if (a.rfind("-", 0) == 0 || a.empty()) {
      rest.push_back(argv[i]);
      if (takes_value && i + 1 < argc) rest.push_back(argv[++i]);
    } else if (recording_path.empty()) {
      recording_path = a;
    } else {
      std::cerr << "usv-report: one recording at a time (got '" << recording_path << "' and '" << a
                << "')\n";
      return 2;
    }
  }
  args.parse_or_exit(static_cast<int>(rest.size()), rest.data());
  if (recording_path.empty()) {
    std::cerr << "usv-report: which recording? (usv-report RECORDING --out DIR)\n" << args.usage();
    return 2;
  }

  try {
    const usv::report::Gnuplot gnuplot = usv::report::Gnuplot::find(gnuplot_path);
    if (!quiet) std::fprintf(stderr, "usv-report: reading %s\n", recording_path.c_str());
    const usv::adapter::Recording recording = usv::adapter::read_recording(recording_path);
    if (recording.summary.message_count == 0 && recording.messages.empty()) {
      std::cerr << "usv-report: " << recording_path << " holds no messages"
                << (recording.summary.problem.empty() ? "" : " (" + recording.summary.problem + ")")
                << "\n";
      return 1;
    }
    usv::report::make_directories(out_dir);
    const usv::report::MissionSeries series =
        usv::report::compute_series(usv::report::load_mission_log(recording));
    std::uint64_t messages = 0;
    for (const auto& [topic, list] : recording.messages) messages += list.size();
    usv::report::MissionReportInput input{recording_path, messages, recording.summary.complete,
                                          title};
    auto progress = [quiet](int done, int total, const std::string& what) {
      if (quiet) return;
      std::fprintf(stderr, "\r[%d/%d] %-24s", done, total, what.c_str());
      if (done == total) std::fprintf(stderr, "\n");
    };
    const usv::report::MissionReportResult result =
        usv::report::write_mission_report(series, input, gnuplot, out_dir, progress);
    for (const std::string& note : result.omitted) {
      std::fprintf(stderr, "usv-report: figure omitted: %s\n", note.c_str());
    }
    std::printf("%s/index.html: %zu figures, outcome %s, %d attempt(s)\n", out_dir.c_str(),
                result.figures.size(),
                series.summary.outcome.empty() ? "unknown" : series.summary.outcome.c_str(),
                series.summary.attempts);
    return 0;
  } catch (const usv::report::PlotError& e) {
    std::cerr << "\nusv-report: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "usv-report: " << e.what() << "\n";
    return 1;
  }
}
