// The three sample logs give the answers of their keys, through the library and through the
// command-line tool (files written, JSON verdict, re-run gap).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/replay.hpp"
#include "sim/simulator.hpp"
#include "simgap/generator.hpp"
#include "simgap/identify.hpp"
#include "simgap/output.hpp"

using namespace usv::simgap;
namespace fs = std::filesystem;

namespace {
const std::string kSource = USV_SOURCE_DIR;
const std::string kVesselFile = kSource + "/config/vessel/odin_stinger.yaml";
const std::string kTool = std::string(USV_BINARY_DIR) + "/bin/usv-sim-gap";

Identification identify_sample(const std::string& name) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const ReplayEngine engine(vessel, read_log(kSource + "/tests/data/" + name));
  Identifier identifier(engine, IdentifyOptions{});
  return identifier.run();
}

double param(const FoundEffect& e, const std::string& name) {
  for (std::size_t i = 0; i < e.params.names.size(); ++i)
    if (e.params.names[i] == name) return e.params.values[i];
  ADD_FAILURE() << "no parameter " << name;
  return NAN;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_tool(const std::string& arguments, const std::string& out_dir) {
  fs::create_directories(out_dir);
  const std::string command =
      kTool + " " + arguments + " > " + out_dir + "/stdout.txt 2> " + out_dir + "/stderr.txt";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(Samples, DelaySampleNamesTheDelayWithin100ms) {
  const Identification id = identify_sample("ex1_delay.csv.gz");
  EXPECT_EQ(id.verdict, "effects_found");
  ASSERT_EQ(id.effects.size(), 1u);
  EXPECT_EQ(candidate(id.effects[0].kind).name, "actuator_delay");
  EXPECT_NEAR(param(id.effects[0], "delay_s"), 0.5, 0.1);
}

TEST(Samples, WorldForceSampleNamesForceAndDirection) {
  const Identification id = identify_sample("ex2_world_force.csv.gz");
  EXPECT_EQ(id.verdict, "effects_found");
  ASSERT_EQ(id.effects.size(), 1u);
  EXPECT_EQ(candidate(id.effects[0].kind).name, "world_force");
  EXPECT_NEAR(param(id.effects[0], "force_N"), 150.0, 15.0);
  EXPECT_NEAR(param(id.effects[0], "direction_deg"), 60.0, 10.0);
}

TEST(Samples, NullSampleHasNoMissingEffect) {
  const Identification id = identify_sample("ex3_null.csv.gz");
  EXPECT_EQ(id.verdict, "no_missing_effect");
  EXPECT_TRUE(id.effects.empty());
}

TEST(Tool, WorldForceSampleWritesVerdictModelEffectsAndReport) {
  const std::string out = std::string(USV_BINARY_DIR) + "/simgap_tool_ex2";
  fs::remove_all(out);
  ASSERT_EQ(run_tool("--model " + kVesselFile + " --log " + kSource +
                         "/tests/data/ex2_world_force.csv.gz --out " + out + " --json " + out +
                         "/verdict.json",
                     out),
            0)
      << read(out + "/stderr.txt");
  const std::string json = read(out + "/verdict.json");
  EXPECT_NE(json.find("\"verdict\": \"effects_found\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\": \"world_force\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"model_out\": \"" + out + "/model_out.yaml\""), std::string::npos);
  // The written files load: the vessel file as a vessel, the effects file as effects.
  EXPECT_NO_THROW(usv::model::load_vessel(out + "/model_out.yaml"));
  const EffectSet effects = load_effects_file(out + "/effects_out.yaml");
  EXPECT_NEAR(std::hypot(effects.world_force_north_N, effects.world_force_east_N), 150.0, 15.0);
  EXPECT_TRUE(fs::exists(out + "/report.html"));
  EXPECT_TRUE(fs::exists(out + "/figures/residual_u.png"));
  // Progress lines on stderr.
  EXPECT_NE(read(out + "/stderr.txt").find("[6/6] done"), std::string::npos);
}

TEST(Tool, GapShrinksToLessThanHalfOnTheDelaySample) {
  const std::string out = std::string(USV_BINARY_DIR) + "/simgap_tool_ex1";
  fs::remove_all(out);
  ASSERT_EQ(run_tool("--model " + kVesselFile + " --log " + kSource +
                         "/tests/data/ex1_delay.csv.gz --out " + out + " --no-report --quiet",
                     out),
            0);
  const std::string json = read(out + "/verdict.json");
  auto number_after = [&json](const std::string& block, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ", json.find("\"" + block + "\""));
    return std::stod(json.substr(at + key.size() + 4));
  };
  for (const char* key : {"u", "r", "pos_m"})
    EXPECT_LE(number_after("gap_after", key), 0.5 * number_after("gap_before", key)) << key;
}

TEST(Tool, BadLogNamesLineAndColumnAndExitsOne) {
  const std::string out = std::string(USV_BINARY_DIR) + "/simgap_tool_bad";
  fs::create_directories(out);
  {
    std::ofstream bad(out + "/bad.csv");
    bad << "t,x,y,psi,u,v,r,tau_x,tau_y,tau_n,stinger\n";
    for (int k = 0; k < 30; ++k)
      bad << 0.1 * k << ",0,0,0,0,0,0,0,0," << (k == 7 ? "abc" : "0") << ",0\n";
  }
  EXPECT_EQ(run_tool("--model " + kVesselFile + " --log " + out + "/bad.csv --out " + out, out), 1);
  const std::string error = read(out + "/stderr.txt");
  EXPECT_NE(error.find("bad.csv:9: column 'tau_n': not a number: 'abc'"), std::string::npos)
      << error;
}

TEST(Tool, HelpListsTheOptionsAndMissingArgumentsExitTwo) {
  const std::string out = std::string(USV_BINARY_DIR) + "/simgap_tool_help";
  EXPECT_EQ(run_tool("--help", out), 0);
  const std::string help = read(out + "/stdout.txt");
  for (const char* option : {"--model", "--log", "--out", "--json", "--fit-base"})
    EXPECT_NE(help.find(option), std::string::npos) << option;
  EXPECT_EQ(run_tool("--model " + kVesselFile, out), 2);
}

TEST(Tool, WrittenFilesLoadInTheSimulatorAndReproduceTheDelaySample) {
  // The effects file follows the simulator's groups and conventions: its replay of the log
  // with the written files stays on the logged track (the bare model drifts metres away).
  const std::string out = std::string(USV_BINARY_DIR) + "/simgap_tool_ex1_sim";
  fs::remove_all(out);
  const std::string log = kSource + "/tests/data/ex1_delay.csv.gz";
  ASSERT_EQ(run_tool("--model " + kVesselFile + " --log " + log + " --out " + out +
                         " --no-report --quiet",
                     out),
            0);
  const auto vessel = usv::model::load_vessel(out + "/model_out.yaml");
  usv::sim::SimParams params = usv::sim::load_sim_params(out + "/effects_out.yaml");
  params.measurement_noise.enabled = false;  // compare the deterministic part
  const auto rows = usv::sim::read_log_csv(log);
  const auto gap = usv::sim::compare_logs(usv::sim::replay_log(vessel, params, rows), rows);
  const auto bare = usv::sim::compare_logs(
      usv::sim::replay_log(usv::model::load_vessel(kVesselFile), usv::sim::SimParams{}, rows),
      rows);
  EXPECT_GT(bare.max_position_error_m, 5.0);
  EXPECT_LT(gap.max_position_error_m, 0.5);
  EXPECT_LT(gap.velocity_rms.x(), 0.012);
}

// Every effect the workflow can name is written in a form the simulator loads, with the
// values the simulator uses.
TEST(SimGapOutput, EffectsFileOfEveryCandidateLoadsInTheSimulator) {
  usv::simgap::EffectSet effects;
  effects.delay_s = 0.5;
  effects.lag_time_constant_s = 0.35;
  effects.world_force_north_N = 100.0;
  effects.world_force_east_N = 0.0;
  effects.current_north_ms = 0.0;
  effects.current_east_ms = 0.25;
  effects.current_measured_relative = true;
  effects.velocity_bias = usv::model::Vector3(0.02, -0.01, 0.003);
  effects.yaw_moment_per_neg_surge = -1.5;
  effects.asymmetry_when_raised = true;
  effects.iz_scale = 1.4;
  effects.m_scale = 0.9;
  effects.wave_gain_north = 700.0;
  effects.wave_gain_east = 650.0;
  effects.wave_gain_yaw = 400.0;
  effects.wave_natural_frequency = 1.2;
  effects.wave_damping = 0.08;
  const std::string path = testing::TempDir() + "/every_candidate_effects.yaml";
  usv::simgap::write_text(
      path, usv::simgap::effects_yaml(effects, usv::model::Vector3(0.01, 0.01, 0.002)));
  const usv::sim::SimParams params = usv::sim::load_sim_params(path);
  EXPECT_TRUE(params.actuator_delay.enabled);
  EXPECT_NEAR(params.actuator_delay.delay_s, 0.4, 1e-9);  // N + 1 ticks in effect = 0.5 s
  EXPECT_TRUE(params.actuator_lag.enabled);
  EXPECT_NEAR(params.actuator_lag.time_constant_s, 0.35, 1e-9);
  EXPECT_TRUE(params.world_force.enabled);
  EXPECT_NEAR(params.world_force.force_N, 100.0, 1e-9);
  EXPECT_TRUE(params.current.enabled);
  EXPECT_TRUE(params.current.measured_relative);
  EXPECT_NEAR(params.current.speed_ms, 0.25, 1e-9);
  EXPECT_NEAR(params.current.direction_deg, 90.0, 1e-6);
  EXPECT_TRUE(params.velocity_bias.enabled);
  EXPECT_NEAR(params.velocity_bias.u_ms, 0.02, 1e-12);
  EXPECT_NEAR(params.velocity_bias.v_ms, -0.01, 1e-12);
  EXPECT_NEAR(params.velocity_bias.r_rads, 0.003, 1e-12);
  EXPECT_TRUE(params.stinger_asymmetry.enabled);
  EXPECT_TRUE(params.stinger_asymmetry.when_raised);
  EXPECT_NEAR(params.stinger_asymmetry.yaw_moment_per_neg_surge, -1.5, 1e-12);
  EXPECT_TRUE(params.inertia_mismatch.enabled);
  EXPECT_NEAR(params.inertia_mismatch.iz_scale, 1.4, 1e-12);
  EXPECT_NEAR(params.inertia_mismatch.m_scale, 0.9, 1e-12);
  EXPECT_TRUE(params.waves.enabled);
  EXPECT_EQ(params.waves.gain, (std::vector<double>{700.0, 650.0, 400.0}));
  EXPECT_NEAR(params.waves.natural_frequency[2], 1.2, 1e-12);
  EXPECT_NEAR(params.waves.damping[0], 0.08, 1e-12);
  // And back: what the simulator holds is what was written.
  const usv::simgap::EffectSet back = usv::simgap::effects_from_sim(params);
  EXPECT_NEAR(back.delay_s, 0.5, 1e-12);
  EXPECT_NEAR(back.yaw_moment_per_neg_surge, -1.5, 1e-12);
  EXPECT_TRUE(back.asymmetry_when_raised);
  EXPECT_NEAR(back.iz_scale, 1.4, 1e-12);
  EXPECT_NEAR(back.wave_gain_yaw, 400.0, 1e-12);
  EXPECT_TRUE(back.current_measured_relative);
}

// The blind generator's logs come from the simulator with the effects file's settings: the
// inertia mismatch and Stinger asymmetry found in a log made that way are the simulator's.
TEST(SimGapOutput, GeneratorRunsTheSimulatorWithTheWrittenEffects) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  usv::simgap::GeneratorOptions options;
  options.duration_s = 120.0;
  usv::core::RandomStream random(11, 1);
  const usv::simgap::Log schedule = usv::simgap::demand_schedule(options, random);
  usv::simgap::EffectSet effects;
  effects.iz_scale = 1.5;
  const usv::sim::SimParams params = usv::simgap::hidden_effects_params(effects, options);
  EXPECT_TRUE(params.inertia_mismatch.enabled);
  EXPECT_TRUE(params.measurement_noise.enabled);
  EXPECT_EQ(params.integrator, "rk4");
  const usv::simgap::Log log = usv::simgap::simulate_log(vessel, schedule, params, 5);
  // The same run by hand through the simulator.
  usv::sim::Simulator sim(vessel, params, 5);
  sim.reset(usv::model::Vector3::Zero(), usv::model::Vector3::Zero(),
            usv::core::Pose2D{1e5, 1e5, 0.0});
  for (std::size_t k = 0; k + 1 < log.size(); ++k) {
    sim.set_stinger(log.stinger[k] ? usv::sim::StingerState::kSubmerged
                                   : usv::sim::StingerState::kRaised);
    sim.step(log.demand[k], usv::sim::StingerCommand::kNone);
  }
  EXPECT_NEAR((sim.navigation().eta - log.eta.back()).norm(), 0.0, 1e-9);
  // Without the mismatch the track differs.
  const usv::simgap::Log bare = usv::simgap::simulate_log(
      vessel, schedule, usv::simgap::hidden_effects_params({}, options), 5);
  EXPECT_GT(std::abs(bare.eta.back().z() - log.eta.back().z()), 0.01);
}
