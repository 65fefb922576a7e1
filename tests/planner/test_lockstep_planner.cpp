// The planner in the lockstep mission (the campaign's "ompl_planner" switch): a calm mission
// whose initial-phase path comes from the OMPL planner recovers the AUV, and the run is
// reproducible from its seed.
#include <gtest/gtest.h>

#include "control/preset.hpp"
#include "lockstep/runner.hpp"
#include "lockstep/scenario.hpp"

namespace {

using namespace usv;

lockstep::RunSetup calm_setup(bool ompl) {
  const lockstep::Scenario scenario =
      lockstep::load_scenario(USV_SOURCE_DIR "/config/scenarios/calm.yaml",
                              ompl ? "{ompl_planner: true}" : "{ompl_planner: false}");
  const control::ControlPreset preset =
      control::load_preset(scenario.presets_dir, scenario.params.preset);
  return lockstep::make_setup(scenario, preset);
}

TEST(LockstepPlanner, CalmMissionOnThePlannedPathRecoversReproducibly) {
  const lockstep::RunSetup setup = calm_setup(true);
  ASSERT_NE(setup.planner, nullptr);
  for (std::uint64_t seed : {3u, 11u}) {
    const lockstep::RunResult first = lockstep::run_mission(setup, seed);
    const lockstep::RunResult again = lockstep::run_mission(setup, seed);
    EXPECT_TRUE(first.recovered) << seed;
    EXPECT_EQ(first.attempts, 1) << seed;
    EXPECT_EQ(first.time_s, again.time_s) << seed;
    ASSERT_EQ(first.transitions.size(), again.transitions.size());
  }
}

TEST(LockstepPlanner, ZonesAloneStayTheDefault) { EXPECT_EQ(calm_setup(false).planner, nullptr); }

}  // namespace
