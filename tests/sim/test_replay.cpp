#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "sim/replay.hpp"

using usv::model::Vector3;
using usv::sim::LogRow;

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";
// A 900 s log from an independent implementation of eq. 2.1-2.3 (Euler at 0.01 s) with only
// the table 3.1 velocity noise: the bare model must reproduce it up to that noise.
const std::string kNullLog = std::string(USV_SOURCE_DIR) + "/tests/data/ex3_null.csv.gz";

// Issue 3: measurement noise (0.01, 0.01, 0.002) plus 20 %.
constexpr double kMaxRmsU = 0.012;
constexpr double kMaxRmsV = 0.012;
constexpr double kMaxRmsR = 0.0025;
constexpr double kMaxFinalPositionError = 2.0;

void expect_within_fidelity(const usv::sim::LogGap& gap) {
  EXPECT_LE(gap.velocity_rms.x(), kMaxRmsU);
  EXPECT_LE(gap.velocity_rms.y(), kMaxRmsV);
  EXPECT_LE(gap.velocity_rms.z(), kMaxRmsR);
  EXPECT_LT(gap.final_position_error_m, kMaxFinalPositionError);
}
}  // namespace

TEST(Replay, BareModelReproducesTheIndependentNullLogWithRk4) {
  const auto log = usv::sim::read_log_csv(kNullLog);
  ASSERT_EQ(log.size(), 9000u);
  const auto simulated =
      usv::sim::replay_log(usv::model::load_vessel(kVesselFile), usv::sim::SimParams{}, log);
  const auto gap = usv::sim::compare_logs(simulated, log);
  expect_within_fidelity(gap);
  std::printf("rk4 gap: u %.5f v %.5f r %.5f final position %.3f m\n", gap.velocity_rms.x(),
              gap.velocity_rms.y(), gap.velocity_rms.z(), gap.final_position_error_m);
}

TEST(Replay, BareModelReproducesTheIndependentNullLogWithEuler) {
  const auto log = usv::sim::read_log_csv(kNullLog);
  usv::sim::SimParams params;
  params.integrator = "euler";
  const auto simulated = usv::sim::replay_log(usv::model::load_vessel(kVesselFile), params, log);
  expect_within_fidelity(usv::sim::compare_logs(simulated, log));
}

TEST(Replay, CommandLineToolWritesTheSimulatedLogInTheSameSchema) {
  const std::string out = std::string(USV_BINARY_DIR) + "/tests/replay_null_sim.csv";
  const std::string command = std::string(USV_BINARY_DIR) + "/bin/usv-replay --model " +
                              kVesselFile + " --log " + kNullLog + " --out " + out + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const auto log = usv::sim::read_log_csv(kNullLog);
  const auto simulated = usv::sim::read_log_csv(out);
  ASSERT_EQ(simulated.size(), log.size());
  for (std::size_t k = 0; k < log.size(); k += 997) {
    EXPECT_DOUBLE_EQ(simulated[k].t_s, log[k].t_s);
    EXPECT_EQ(simulated[k].demand_pct, log[k].demand_pct);
    EXPECT_EQ(simulated[k].stinger, log[k].stinger);
  }
  expect_within_fidelity(usv::sim::compare_logs(simulated, log));
}

TEST(Replay, CommandLineToolRejectsABadEffectsFileNamingTheKey) {
  const std::string effects = std::string(USV_BINARY_DIR) + "/tests/replay_bad_effects.yaml";
  std::ofstream(effects) << "actuator_delay:\n  delay_s: -3\n";
  const std::string command = std::string(USV_BINARY_DIR) + "/bin/usv-replay --model " +
                              kVesselFile + " --log " + kNullLog + " --out /dev/null --effects " +
                              effects + " 2> " + effects + ".err";
  EXPECT_NE(std::system(command.c_str()), 0);
  std::ifstream err(effects + ".err");
  std::string message;
  for (std::string line; std::getline(err, line);) message += line + "\n";
  EXPECT_NE(message.find("delay_s"), std::string::npos) << message;
  EXPECT_NE(message.find("-3"), std::string::npos) << message;
}

TEST(Replay, InitialVelocityComesFromTheNoiseFreePoses) {
  // A vessel moving at 1 m/s surge, heading 90 deg (east), turning at 0.01 rad/s.
  std::vector<LogRow> log(3);
  for (int k = 0; k < 3; ++k) {
    log[k].t_s = 0.1 * k;
    log[k].eta = Vector3(0.0, 0.1 * k, 1.5707963267948966 + 0.001 * k);
    log[k].nu = Vector3(5.0, 5.0, 5.0);  // deliberately wrong "measurements"
  }
  const Vector3 nu = usv::sim::initial_velocity_from_pose(log);
  EXPECT_NEAR(nu.x(), 1.0, 1e-9);
  EXPECT_NEAR(nu.y(), 0.0, 1e-9);
  EXPECT_NEAR(nu.z(), 0.01, 1e-9);
}

TEST(Replay, RejectsALogWhoseIntervalIsNotTheIoPeriod) {
  std::vector<LogRow> log(2);
  log[1].t_s = 0.25;
  EXPECT_THROW(
      usv::sim::replay_log(usv::model::load_vessel(kVesselFile), usv::sim::SimParams{}, log),
      std::runtime_error);
}
