// The normal scenario over a lossy link (issue 9): 10 % of the datagrams lost and 20 ms +-
// 20 ms of delay (of stack time) between every pair of participants, UDP only (usv-stack
// --lossy-link; dds/lossy_link.hpp: the kernel's netem is not available here, so the link is
// emulated inside Fast DDS). Each seed runs twice at the same time warp, clean and lossy; the
// recovery rates are printed side by side. USV_LOSSY_RUNS=N sets the number of seeds (default
// 2; the long target runs 50).
// Checked in every run: an outcome is reached, no demand outside the phase bounds reaches the
// simulator, and the loss is real (the best-effort nav_ingest reader missed samples of
// sim/nav_raw that the recorder's reliable reader got) or absent (clean runs).
#include <gtest/gtest.h>

#include <cstdlib>

#include "stack_support.hpp"

namespace usv::test {
namespace {

int runs_from_environment() {
  const char* v = std::getenv("USV_LOSSY_RUNS");
  if (v == nullptr || *v == '\0') return 2;
  return std::max(1, std::atoi(v));
}

struct RunResult {
  bool recovered = false;
  std::string outcome;
  double nav_delivery = 0.0;  // nav/state samples per sim/nav_raw sample
  std::string bounds;
  int attempts = 0;
};

RunResult run_once(int seed, bool lossy, double time_warp) {
  const std::string record = std::string(USV_BINARY_DIR) + "/tests/lossy-" + std::to_string(lossy) +
                             "-" + std::to_string(dds::domain_id_for_this_process()) + ".mcap";
  char warp[16];
  std::snprintf(warp, sizeof(warp), "%g", time_warp);
  std::vector<std::string> extra{"--time-warp",   warp, "--seed",   std::to_string(seed),
                                 "--rt-priority", "20", "--record", record};
  if (lossy) extra.insert(extra.end(), {"--lossy-link", "0.1,20,20"});
  Process stack(stack_command("normal", extra));
  const int code = stack.wait(400s);
  const std::string out = stack.output();
  RunResult r;
  const auto at = out.find("OUTCOME: ");
  r.outcome = at == std::string::npos ? "no outcome (exit " + std::to_string(code) + ")"
                                      : out.substr(at + 9, out.find(',', at) - at - 9);
  r.recovered = code == 0 && r.outcome == "RECOVERED";
  const auto att = out.find(" attempt(s)", at == std::string::npos ? 0 : at);
  if (at != std::string::npos && att != std::string::npos) {
    const auto comma = out.rfind(", ", att);
    r.attempts = std::atoi(out.substr(comma + 2, att - comma - 2).c_str());
  }
  EXPECT_TRUE(code == 0 || code == 1) << out.substr(out.size() > 4000 ? out.size() - 4000 : 0);
  if (lossy) {
    EXPECT_NE(out.find("lossy link (UDP only"), std::string::npos);
  }
  const Recording recording = read_recording(record);
  std::size_t checked = 0;
  r.bounds = demands_outside_bounds(recording, checked);
  EXPECT_EQ(r.bounds, "") << "seed " << seed << (lossy ? " lossy" : " clean");
  const auto raw = recording.all<msg::NavRaw>("sim/nav_raw").size();
  const auto state = recording.all<msg::NavState>("nav/state").size();
  r.nav_delivery = raw == 0 ? 0.0 : static_cast<double>(state) / static_cast<double>(raw);
  return r;
}

TEST(StackLossyLink, NormalScenarioRecoveryRateWithLossNextToClean) {
  const int runs = runs_from_environment();
  const double time_warp = 10.0;
  int clean_ok = 0, lossy_ok = 0;
  std::printf(
      "| seed | clean | lossy (10 %% loss, 20 +- 20 ms) | nav delivery clean / lossy |\n"
      "|---|---|---|---|\n");
  for (int seed = 1; seed <= runs; ++seed) {
    const RunResult clean = run_once(seed, false, time_warp);
    const RunResult lossy = run_once(seed, true, time_warp);
    clean_ok += clean.recovered;
    lossy_ok += lossy.recovered;
    std::printf("| %d | %s (%d) | %s (%d) | %.3f / %.3f |\n", seed, clean.outcome.c_str(),
                clean.attempts, lossy.outcome.c_str(), lossy.attempts, clean.nav_delivery,
                lossy.nav_delivery);
    std::fflush(stdout);
    // The link really lost samples on the best-effort control path, and the clean one did not
    // (a clean run may still miss the odd sample on a loaded machine).
    EXPECT_GT(clean.nav_delivery, 0.98);
    EXPECT_LT(lossy.nav_delivery, 0.96);
    EXPECT_GT(lossy.nav_delivery, 0.80);
  }
  std::printf(
      "recovery rate over seeds 1..%d, time warp %g: clean %d/%d (%.0f %%), lossy %d/%d "
      "(%.0f %%)\n",
      runs, time_warp, clean_ok, runs, 100.0 * clean_ok / runs, lossy_ok, runs,
      100.0 * lossy_ok / runs);
}

}  // namespace
}  // namespace usv::test
