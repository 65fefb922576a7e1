#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "control/preset.hpp"
#include "lockstep/campaign.hpp"
#include "lockstep/json.hpp"
#include "lockstep/scenario.hpp"

using namespace usv;

namespace {
const std::string kScenarios = std::string(USV_SOURCE_DIR) + "/config/scenarios/";

lockstep::RunSetup setup_for(const std::string& name, const std::string& preset = "") {
  const auto scenario = lockstep::load_scenario(kScenarios + name + ".yaml");
  return lockstep::make_setup(
      scenario,
      control::load_preset(scenario.presets_dir, preset.empty() ? scenario.params.preset : preset));
}
}  // namespace

TEST(Wilson, IntervalMatchesTheClosedForm) {
  const auto p = lockstep::wilson95(95, 100);
  EXPECT_NEAR(p.rate, 0.95, 1e-12);
  EXPECT_NEAR(p.low, 0.8883, 5e-4);  // textbook value for 95/100
  EXPECT_NEAR(p.high, 0.9785, 5e-4);
  const auto all = lockstep::wilson95(20, 20);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 0.8389, 5e-4);
}

TEST(Lockstep, ARunIsReproducibleFromItsSeed) {
  const auto setup = setup_for("normal");
  const auto a = lockstep::run_mission(setup, 42);
  const auto b = lockstep::run_mission(setup, 42);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.attempts, b.attempts);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].sideways_error_m, b.contacts[i].sideways_error_m);
  }
  const auto c = lockstep::run_mission(setup, 43);
  EXPECT_NE(a.start_distance_m, c.start_distance_m);
}

TEST(Campaign, ResultsDoNotDependOnJobsAndShardsMergeExactly) {
  const auto setup = setup_for("calm");
  const lockstep::CampaignSpec spec{"calm", "table_5_2", 100, 6, ""};
  const auto one_job = lockstep::run_campaign(setup, spec, 1, 0, 1);
  const auto two_jobs = lockstep::run_campaign(setup, spec, 2, 0, 1);
  const std::string whole = lockstep::campaign_json(spec, one_job, 3);
  EXPECT_EQ(whole, lockstep::campaign_json(spec, two_jobs, 3));
  auto shard0 = lockstep::run_campaign(setup, spec, 1, 0, 2);
  const auto shard1 = lockstep::run_campaign(setup, spec, 1, 1, 2);
  shard0.insert(shard0.end(), shard1.begin(), shard1.end());
  std::sort(shard0.begin(), shard0.end(), [](auto& a, auto& b) { return a.seed < b.seed; });
  EXPECT_EQ(whole, lockstep::campaign_json(spec, shard0, 3));
}

TEST(Campaign, JsonRoundTripsThroughTheMergeReader) {
  const auto setup = setup_for("calm");
  const lockstep::CampaignSpec spec{"calm", "table_5_2", 7, 3, ""};
  const auto runs = lockstep::run_campaign(setup, spec, 1, 0, 1);
  const std::string text = lockstep::campaign_json(spec, runs, 3);
  const std::string path = std::string(USV_BINARY_DIR) + "/tests/campaign_roundtrip.json";
  {
    std::ofstream out(path);
    out << text;
  }
  lockstep::CampaignSpec read_spec;
  int max_attempts = 0;
  const auto read = lockstep::read_campaign_json(path, read_spec, max_attempts);
  EXPECT_EQ(text, lockstep::campaign_json(read_spec, read, max_attempts));
}

TEST(Campaign, CalmTwentyRunsAllRecover) {
  const auto setup = setup_for("calm");
  const lockstep::CampaignSpec spec{"calm", "table_5_2", 1, 20, ""};
  const auto runs = lockstep::run_campaign(setup, spec, 2, 0, 1);
  const auto a = lockstep::aggregate(runs, 3);
  EXPECT_EQ(a.recovered.count, 20);
  EXPECT_EQ(a.false_confirms, 0);
  for (const auto& r : runs) {
    ASSERT_FALSE(r.contacts.empty());
    EXPECT_TRUE(r.contacts.back().latched);
    EXPECT_LE(std::abs(r.contacts.back().sideways_error_m), 0.2);
  }
}

TEST(Campaign, NormalFiftyRunsRecoverAtLeast95Percent) {
  const auto setup = setup_for("normal");
  const lockstep::CampaignSpec spec{"normal", setup.preset.name, 1, 50, ""};
  const auto runs = lockstep::run_campaign(setup, spec, 2, 0, 1);
  const auto a = lockstep::aggregate(runs, setup.scenario.params.mission.max_attempts);
  EXPECT_GE(a.recovered.count, 48) << lockstep::summary_text(spec, a);
  EXPECT_EQ(a.false_confirms, 0);
}
