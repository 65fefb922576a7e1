// The process stack in synchronous mode over loopback DDS (each test on its own domain):
// a full recovery in the normal scenario, and the same mission as the lockstep runner for the
// same seed. Every recording is also checked for demands outside the phase bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "adapter/convert.hpp"
#include "core/angles.hpp"
#include "core/time.hpp"
#include "lockstep_reference.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

const std::string kNormal = kConfig + "scenarios/normal.yaml";

std::string recording_path(const std::string& name) {
  return std::string(USV_BINARY_DIR) + "/tests/" + name + "-" +
         std::to_string(dds::domain_id_for_this_process()) + ".mcap";
}

TEST(StackSync, NormalScenarioFullRecoveryEndsRecovered) {
  const lockstep::RunSetup setup = lockstep_setup(kNormal);
  // A seed the current gains recover in lockstep (the stack must then recover too).
  const std::uint64_t seed = first_recovering_seed(setup, 1, 60);
  ASSERT_NE(seed, 0u) << "no seed in 1..60 recovers in lockstep with the current gains";
  const std::string record = recording_path("sync-normal");
  Process stack(
      stack_command("normal", {"--sync", "--seed", std::to_string(seed), "--record", record}));
  const int code = stack.wait(110s);
  const std::string out = stack.output();
  EXPECT_EQ(code, 0) << out.substr(out.size() > 4000 ? out.size() - 4000 : 0);
  EXPECT_NE(out.find("OUTCOME: RECOVERED"), std::string::npos);
  const Recording recording = read_recording(record);
  EXPECT_TRUE(recording.summary.complete);
  std::size_t checked = 0;
  EXPECT_EQ(demands_outside_bounds(recording, checked), "");
  EXPECT_GT(checked, 1000u);
  // The reference MCAP reader (deploy/setup.sh installs it) reads the same file, indexes and
  // CRCs included.
  const std::string tools = std::string(USV_BINARY_DIR) + "/tools/node_modules";
  ASSERT_EQ(::access((tools + "/@mcap/core/package.json").c_str(), R_OK), 0)
      << "reference reader not installed (deploy/setup.sh)";
  {
    Process node({"/usr/bin/env", "NODE_PATH=" + tools, "node",
                  std::string(USV_SOURCE_DIR) + "/tests/mcap/read_with_reference.js", record});
    EXPECT_EQ(node.wait(60s), 0) << node.output();
    EXPECT_NE(node.output().find("\"indexed\":true"), std::string::npos) << node.output();
    EXPECT_NE(
        node.output().find("\"messages\":" + std::to_string(recording.summary.message_count) + ","),
        std::string::npos)
        << node.output();
  }
  // The simulator truly latched the AUV.
  bool latched = false;
  for (const auto& t : recording.all<msg::SimTruth>("sim/truth")) {
    for (const auto& c : t.contacts()) latched = latched || c.captured();
  }
  EXPECT_TRUE(latched);
}

/// Runs `scenario` (a file in config/scenarios) with `seed` in lockstep and through the stack in
/// synchronous mode, and checks that both fly the same mission: the same phase changes at the
/// same ticks, the same trajectory to round-off, as many plans, no demand outside the bounds.
// `tolerance_m`, `tolerance_deg`: see the trajectory comparison below.
void expect_stack_flies_the_lockstep_mission(const std::string& scenario, std::uint64_t seed,
                                             double tolerance_m = 1e-6,
                                             double tolerance_deg = 1e-5) {
  const lockstep::RunSetup setup = lockstep_setup(kConfig + "scenarios/" + scenario + ".yaml");
  std::vector<LockstepTick> ticks;
  const lockstep::RunResult reference = lockstep_run(setup, seed, ticks);
  const std::string record = recording_path("sync-vs-lockstep-" + scenario);
  Process stack(
      stack_command(scenario, {"--sync", "--seed", std::to_string(seed), "--record", record}));
  const int code = stack.wait(110s);
  ASSERT_GE(code, 0) << "stack did not finish";
  const Recording recording = read_recording(record);

  // Phase sequence, with the tick of each transition.
  std::vector<msg::MissionState> changes;
  for (const auto& m : recording.all<msg::MissionState>("mission/state")) {
    if (changes.empty() || changes.back().phase() != m.phase() ||
        changes.back().attempt() != m.attempt()) {
      changes.push_back(m);
    }
  }
  ASSERT_FALSE(changes.empty());
  std::size_t i = changes.front().phase() == msg::IDLE ? 1 : 0;
  ASSERT_EQ(changes.size() - i, reference.transitions.size());
  for (const auto& t : reference.transitions) {
    const auto& m = changes[i++];
    EXPECT_EQ(mission::phase_name(adapter::from_msg(m.phase())), t.to);
    EXPECT_NEAR(core::to_seconds(m.phase_since_ns()), t.t_s, 1e-6) << t.to;
  }
  // Every plan the lockstep runner made (TRANSIT entries and replans), the planner service
  // made for the same ticks.
  EXPECT_EQ(recording.all<msg::PlannedPath>("plan/path").size(),
            static_cast<std::size_t>(reference.plans));

  // Trajectory: the true pose of each tick against the lockstep's. Not bit-equal: the stack
  // passes positions through geodetic coordinates (GeographicLib, ~1e-9 m round trip) and
  // rebuilds the last AUV fix from the extrapolated estimate, so the chain's inputs differ
  // from lockstep's in the last bits. The closed loop keeps the difference at that level
  // (measured 4e-9 m, 3e-8 deg over a 420 s mission); tolerance 1 um and 1e-5 deg.
  std::map<long, const LockstepTick*> by_tick;
  for (const auto& t : ticks) by_tick[std::lround(t.t_s * 10.0)] = &t;
  double worst_m = 0.0, worst_deg = 0.0;
  std::size_t compared = 0;
  for (const auto& truth : recording.all<msg::SimTruth>("sim/truth")) {
    const auto it = by_tick.find(std::lround(core::to_seconds(truth.stamp_ns()) * 10.0));
    if (it == by_tick.end()) continue;
    worst_m = std::max(worst_m, std::hypot(truth.usv_eta().x_m() - it->second->x_m,
                                           truth.usv_eta().y_m() - it->second->y_m));
    worst_deg =
        std::max(worst_deg, std::abs(core::rad2deg(core::ssa(core::deg2rad(it->second->psi_deg) -
                                                             truth.usv_eta().psi_rad()))));
    ++compared;
  }
  std::printf(
      "%s seed %llu: %d plans, compared %zu ticks: worst position difference %.3g m, "
      "heading %.3g deg\n",
      scenario.c_str(), static_cast<unsigned long long>(seed), reference.plans, compared, worst_m,
      worst_deg);
  EXPECT_GT(compared, ticks.size() * 9 / 10);
  const std::string out = stack.output();
  EXPECT_LT(worst_m, tolerance_m) << out.substr(out.size() > 6000 ? out.size() - 6000 : 0);
  EXPECT_LT(worst_deg, tolerance_deg);
  std::size_t checked = 0;
  EXPECT_EQ(demands_outside_bounds(recording, checked), "");
}

TEST(StackSync, SameSeedGivesTheLockstepMission) {
  expect_stack_flies_the_lockstep_mission("normal", 3);
}

// With the OMPL planner the lockstep runner replans when the AUV drifts or turns or the USV
// is off the path; guidance's replan policy and the planner service must do the same: the
// same plans for the same ticks, the same phase changes at the same ticks. The AUV drifts in
// this scenario (in normal_ompl the USV keeps to its path and the AUV stays put: no seed in
// 1..300 replans there). The trajectory is compared to 0.1 m, not 1 um: the stack's AUV fixes
// pass through geodetic coordinates (last-bit differences, see above), and for a drifting AUV
// these reach the planner's inputs; the tree search turns a last-bit change of its goal into
// a path a few um different (measured 4.5e-6 m 0.7 s after the first replan), which the
// closed loop carries to a few cm (measured 0.027 m, 0.11 deg).
TEST(StackSync, OmplPlannerReplansAsInLockstep) {
  const lockstep::RunSetup setup = lockstep_setup(kConfig + "scenarios/drifting_ompl.yaml");
  // A seed whose mission replans at least once (more plans than TRANSIT entries).
  std::uint64_t seed = 0;
  for (std::uint64_t candidate = 1; candidate <= 30 && seed == 0; ++candidate) {
    const lockstep::RunResult r = lockstep::run_mission(setup, candidate);
    int transit_entries = 0;
    for (const auto& t : r.transitions) transit_entries += t.to == "TRANSIT" ? 1 : 0;
    if (r.plans > transit_entries) seed = candidate;
  }
  ASSERT_NE(seed, 0u) << "no seed in 1..30 replans in lockstep";
  expect_stack_flies_the_lockstep_mission("drifting_ompl", seed, 0.1, 0.5);
}

}  // namespace
}  // namespace usv::test
