#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>

#include "core/angles.hpp"
#include "core/random.hpp"
#include "simgap/analysis.hpp"
#include "simgap/base_fit.hpp"
#include "simgap/fit.hpp"
#include "simgap/generator.hpp"
#include "simgap/identify.hpp"
#include "simgap/log.hpp"
#include "simgap/output.hpp"
#include "simgap/replay.hpp"

using namespace usv::simgap;
using usv::model::Vector3;

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";
const std::string kNullLog = std::string(USV_SOURCE_DIR) + "/tests/data/ex3_null.csv.gz";
const std::string kHeader = "t,x,y,psi,u,v,r,tau_x,tau_y,tau_n,stinger\n";

std::string rows(int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s += std::to_string(0.1 * k) + ",0,0,0,0,0,0,10,0,0,0\n";
  return s;
}

std::string error_of(const std::string& text) {
  try {
    parse_log_csv(text, "day.csv");
  } catch (const LogError& e) {
    return e.what();
  }
  return "";
}

Log generated(const EffectSet& effects, double duration_s, std::uint64_t seed) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  GeneratorOptions options;
  options.duration_s = duration_s;
  usv::core::RandomStream random(seed, 1);
  const Log schedule = demand_schedule(options, random);
  return simulate_log(vessel, schedule, effects, options, seed);
}
}  // namespace

TEST(LogReader, ReadsTheSampleLogWithItsPeriod) {
  const Log log = read_log(kNullLog);
  EXPECT_EQ(log.size(), 9000u);
  EXPECT_NEAR(log.period_s, 0.1, 1e-9);
  EXPECT_EQ(log.stinger[1799], 0);
  EXPECT_EQ(log.stinger[1800], 1);  // t = 180 s
}

TEST(LogReader, BadNumberNamesLineAndColumn) {
  std::string text = kHeader + rows(30);
  text.replace(text.find("10,0,0,0\n", kHeader.size() + 60), 2, "1x");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("day.csv:"), std::string::npos) << error;
  EXPECT_NE(error.find("column 'tau_x'"), std::string::npos) << error;
  EXPECT_NE(error.find("'1x'"), std::string::npos) << error;
  EXPECT_NE(error.find(":4:"), std::string::npos) << error;  // header is line 1
}

TEST(LogReader, WrongHeaderStingerValueAndGapsAreRefused) {
  EXPECT_NE(error_of("t,x,y,psi,u,v,q,tau_x,tau_y,tau_n,stinger\n" + rows(30)).find("column 'q'"),
            std::string::npos);
  std::string bad_stinger = kHeader + rows(30);
  bad_stinger.replace(bad_stinger.rfind(",0\n"), 3, ",2\n");
  EXPECT_NE(error_of(bad_stinger).find("column 'stinger'"), std::string::npos);
  std::string gap = kHeader + rows(30) + "9.0,0,0,0,0,0,0,10,0,0,0\n";
  EXPECT_NE(error_of(gap).find("non-uniform"), std::string::npos);
  std::string short_row = kHeader + rows(30) + "3.1,0,0\n";
  EXPECT_NE(error_of(short_row).find("column 'psi'"), std::string::npos);
}

TEST(LogReader, RecordingIsRefusedWithAClearMessage) {
  std::string mcap = "\x89MCAP0\r\n";
  mcap += std::string(10, '\0');
  const std::string error = error_of(mcap);
  EXPECT_NE(error.find("MCAP"), std::string::npos) << error;
}

TEST(Replay, ReproducesTheNullSampleAtTheNoiseFloor) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const ReplayEngine engine(vessel, read_log(kNullLog));
  const ResidualAnalysis a = analyse(engine, EffectSet{});
  for (int j = 0; j < 3; ++j) {
    EXPECT_GT(a.chi2_per_sample[static_cast<std::size_t>(j)], 0.9);
    EXPECT_LT(a.chi2_per_sample[static_cast<std::size_t>(j)], 1.1);
    EXPECT_GT(a.whiteness[static_cast<std::size_t>(j)].p_value, 1e-3);
  }
  // The pose is noise-free: open loop over 900 s stays on the logged track.
  EXPECT_LT(a.gap.pos_m, 0.01);
  EXPECT_TRUE(a.windows.empty());
}

TEST(Replay, DelayIsContinuousBetweenSubsteps) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const Log log = generated(EffectSet{}, 60.0, 3);
  const ReplayEngine engine(vessel, log);
  ReplayOptions options;
  auto surge_at = [&](double delay) {
    EffectSet e;
    e.delay_s = delay;
    return engine.run(e, options).measurement[300].x();
  };
  const double a = surge_at(0.30);
  const double mid = surge_at(0.305);
  const double b = surge_at(0.31);
  EXPECT_NE(a, b);
  EXPECT_NEAR(mid, 0.5 * (a + b), 0.1 * std::abs(b - a) + 1e-12);
}

TEST(Effects, WorldForcePushesTowardItsDirectionInBody) {
  EffectSet e;
  e.world_force_north_N = 100.0;  // pushes toward north
  const Vector3 heading_north = world_force_body(e, 1.0, 0.0);
  EXPECT_NEAR(heading_north.x(), 100.0, 1e-9);
  // Heading east (psi = 90 deg): north is to port, i.e. negative BODY y.
  const Vector3 heading_east = world_force_body(e, 0.0, 1.0);
  EXPECT_NEAR(heading_east.y(), -100.0, 1e-9);
  EXPECT_NEAR(heading_east.x(), 0.0, 1e-9);
}

TEST(Effects, CurrentCarriesTheIdleVesselAndShowsInTheMeasurement) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  Log log;
  for (int k = 0; k <= 600; ++k)
    log.push(0.1 * k, Vector3::Zero(), Vector3::Zero(), Vector3::Zero(), 0);
  const ReplayEngine engine(vessel, log);
  EffectSet e;
  e.current_east_ms = 0.3;  // flows toward east
  const ReplayResult r = engine.run(e, ReplayOptions{});
  // Starting at rest over ground, the water accelerates the hull (C and D act on the
  // relative velocity) until it drifts with the water: ground velocity, measured in BODY y.
  EXPECT_NEAR(r.measurement.back().y(), 0.3, 1e-4);
  EXPECT_NEAR((r.eta.back().y() - r.eta[r.eta.size() - 11].y()) / 1.0, 0.3, 1e-3);
  EXPECT_LT(std::abs(r.measurement[1].y()), 0.01);
  EXPECT_NEAR(r.measurement.back().x(), 0.0, 1e-9);
}

TEST(Effects, StingerAsymmetryFoldsIntoK7NegOnlyWhenReversing) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  EffectSet e;
  e.yaw_moment_per_neg_surge = 2.0;
  const auto folded = apply_to_vessel(vessel, e);
  const usv::model::HydroModel before(vessel.submerged);
  const usv::model::HydroModel after(folded.submerged);
  const Vector3 reversing(-50.0, 0.0, 10.0);
  EXPECT_NEAR(after.thrust(reversing).z() - before.thrust(reversing).z(), 2.0 * 50.0, 1e-9);
  const Vector3 forward(50.0, 0.0, 10.0);
  EXPECT_NEAR(after.thrust(forward).z(), before.thrust(forward).z(), 1e-12);
  EXPECT_EQ(folded.raised.k7_neg, vessel.raised.k7_neg);  // submerged only unless flagged
}

TEST(Fit, LevenbergMarquardtRecoversAnExponentialWithItsUncertainty) {
  usv::core::RandomStream random(4, 1);
  std::vector<double> t, y;
  for (int i = 0; i < 200; ++i) {
    t.push_back(0.05 * i);
    y.push_back(2.0 * std::exp(-0.7 * t.back()) + 0.01 * random.normal());
  }
  FitProblem problem;
  problem.residuals = [&](const std::vector<double>& p, std::vector<double>& r) {
    r.resize(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) r[i] = (y[i] - p[0] * std::exp(-p[1] * t[i])) / 0.01;
  };
  problem.lower = {0.0, 0.0};
  problem.upper = {10.0, 10.0};
  problem.step = {1e-4, 1e-4};
  const FitResult fit = levenberg_marquardt(problem, {1.0, 0.2});
  EXPECT_NEAR(fit.params[0], 2.0, 0.02);
  EXPECT_NEAR(fit.params[1], 0.7, 0.02);
  EXPECT_NEAR(fit.chi2 / 200.0, 1.0, 0.25);
  const double sd = std::sqrt(fit.covariance[1][1]);
  EXPECT_GT(sd, 1e-4);
  EXPECT_LT(sd, 1e-2);
}

TEST(Output, EffectsFileLoadsBackToTheSameEffects) {
  EffectSet e;
  e.delay_s = 0.45;
  e.lag_time_constant_s = 0.8;
  e.world_force_north_N = 100.0 * std::cos(usv::core::deg2rad(60.0));
  e.world_force_east_N = 100.0 * std::sin(usv::core::deg2rad(60.0));
  e.current_north_ms = -0.2;
  e.velocity_bias = Vector3(0.02, -0.01, 0.003);
  const std::string path = std::string(USV_BINARY_DIR) + "/simgap_effects_roundtrip.yaml";
  write_text(path, effects_yaml(e, Vector3(0.01, 0.01, 0.002)));
  const EffectSet back = load_effects_file(path);
  // The simulator's queue holds whole io periods (section 3.1.2): 0.45 s is within half a
  // period of what it holds.
  EXPECT_NEAR(back.delay_s, 0.45, 0.05 + 1e-9);
  EXPECT_NEAR(back.lag_time_constant_s, 0.8, 1e-6);
  EXPECT_NEAR(back.world_force_north_N, e.world_force_north_N, 1e-3);
  EXPECT_NEAR(back.world_force_east_N, e.world_force_east_N, 1e-3);
  EXPECT_NEAR(back.current_north_ms, -0.2, 1e-6);
  EXPECT_NEAR(back.current_east_ms, 0.0, 1e-6);
  EXPECT_NEAR(back.velocity_bias.z(), 0.003, 1e-9);
}

TEST(Output, VesselFileLoadsBackWithTheFoldedCoefficients) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  EffectSet e;
  e.iz_scale = 1.3;
  e.yaw_moment_per_neg_surge = 0.5;
  const auto folded = apply_to_vessel(vessel, e);
  const std::string path = std::string(USV_BINARY_DIR) + "/simgap_vessel_roundtrip.yaml";
  write_text(path, vessel_yaml(folded, "test"));
  const auto back = usv::model::load_vessel(path);
  EXPECT_DOUBLE_EQ(back.submerged.I_z, vessel.submerged.I_z * 1.3);
  EXPECT_DOUBLE_EQ(back.submerged.k7_neg, vessel.submerged.k7_neg - 0.5);
  EXPECT_DOUBLE_EQ(back.raised.k0, vessel.raised.k0);
}

TEST(Output, VerdictJsonHasExactlyTheIssueShape) {
  Identification id;
  id.verdict = "effects_found";
  FoundEffect found;
  found.kind = EffectKind::kWorldForce;
  EffectSet e;
  e.world_force_north_N = 100.0;
  found.params = public_params(e, EffectKind::kWorldForce, {{4.0, 0.0}, {0.0, 4.0}});
  found.delta_bic = 1234.0;
  id.effects.push_back(found);
  std::vector<FlaggedWindow> windows{{"u", 10.0, 40.0, "raised forward straight steady", 3.0}};
  const std::string json = verdict_json(id, windows, Gap{0.1, 0.2, 0.01, 30.0},
                                        Gap{0.01, 0.01, 0.002, 1.0}, "out/model_out.yaml");
  // Top-level keys in order, and nothing else at the top level.
  const std::regex top(
      R"(^\{\s*"verdict": "effects_found",\s*"effects": \[[\s\S]*\],\s*"disagreement": \[[\s\S]*\],\s*)"
      R"("gap_before": \{"u": [^,]+, "v": [^,]+, "r": [^,]+, "pos_m": [^}]+\},\s*)"
      R"("gap_after": \{"u": [^,]+, "v": [^,]+, "r": [^,]+, "pos_m": [^}]+\},\s*)"
      R"("model_out": "out/model_out.yaml"\s*\}\s*$)");
  EXPECT_TRUE(std::regex_search(json, top)) << json;
  EXPECT_NE(json.find(R"({"name": "world_force", "params": {"force_N": 100, "direction_deg": 0},)"
                      R"( "ci": {"force_N": [)"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("delta_bic": 1234})"), std::string::npos) << json;
  EXPECT_NE(json.find(R"({"state": "u", "t0": 10, "t1": 40, "regime": "raised forward)"),
            std::string::npos)
      << json;
}

TEST(Analysis, WhitenessSeparatesWhiteFromCorrelatedNoise) {
  usv::core::RandomStream random(9, 1);
  std::vector<double> white, correlated;
  double ar = 0.0;
  for (int i = 0; i < 5000; ++i) {
    white.push_back(random.normal());
    ar = 0.8 * ar + random.normal();
    correlated.push_back(ar);
  }
  EXPECT_GT(whiteness(white, 20).p_value, 1e-3);
  EXPECT_LT(whiteness(correlated, 20).p_value, 1e-9);
  EXPECT_NEAR(whiteness(correlated, 20).lag1, 0.8, 0.05);
}

TEST(Analysis, StingerAsymmetryIsLocalisedToSubmergedReversing) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  EffectSet truth;
  truth.yaw_moment_per_neg_surge = 3.0;
  const Log log = generated(truth, 720.0, 11);
  const ReplayEngine engine(vessel, log);
  AnalysisOptions options;
  options.k_step = 50;  // 5 s: the submerged yaw responds slowly (I_z / N_r of 12 s)
  const ResidualAnalysis a = analyse(engine, EffectSet{}, options);
  ASSERT_FALSE(a.windows.empty());
  // Most of the flagged time is submerged (the open-loop residual carries a little over
  // into the raised period that follows, while the slow yaw settles).
  double submerged_time = 0.0, flagged_time = 0.0;
  for (const auto& w : a.windows) {
    flagged_time += w.t1 - w.t0;
    if (w.regime.find("submerged") != std::string::npos) submerged_time += w.t1 - w.t0;
  }
  EXPECT_GT(submerged_time, 0.75 * flagged_time);
  // The k-step yaw-rate residual (local in time) is largest when reversing and submerged.
  double reversing = 0.0, forward = 0.0, raised = 0.0, submerged = 0.0;
  for (const auto& r : a.regimes) {
    if (r.regime == "reversing") reversing = r.k_step[2].rms;
    if (r.regime == "forward") forward = r.k_step[2].rms;
    if (r.regime == "raised") raised = r.k_step[2].rms;
    if (r.regime == "submerged") submerged = r.k_step[2].rms;
  }
  EXPECT_GT(reversing, 1.5 * forward);
  EXPECT_GT(submerged, 1.5 * raised);
}

TEST(BaseFit, RecoversChangedCoefficientsOfBothModels) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  auto changed = vessel;
  changed.raised.k0 *= 1.2;
  changed.raised.N_r *= 0.7;
  changed.submerged.Y_v *= 1.3;
  changed.submerged.k5 *= 0.85;
  const auto options = GeneratorOptions{};
  usv::core::RandomStream random(21, 1);
  const Log schedule = demand_schedule(options, random);
  const Log log = simulate_log(changed, schedule, EffectSet{}, options, 21);
  const BaseFitResult fit = fit_base_model(vessel, log, EffectSet{}, Vector3(0.01, 0.01, 0.002));
  EXPECT_LT(fit.chi2_after, 1.1 * static_cast<double>(fit.residual_count));
  EXPECT_NEAR(fit.vessel.raised.k0 / changed.raised.k0, 1.0, 0.05);
  EXPECT_NEAR(fit.vessel.raised.N_r / changed.raised.N_r, 1.0, 0.1);
  EXPECT_NEAR(fit.vessel.submerged.Y_v / changed.submerged.Y_v, 1.0, 0.1);
  EXPECT_NEAR(fit.vessel.submerged.k5 / changed.submerged.k5, 1.0, 0.05);
}

namespace {
// A 60 s log with one surge step at 5 s, raised, no yaw: the shape of a single transient.
Log single_step_log(const EffectSet& truth, std::uint64_t seed = 3) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  Log schedule;
  for (int k = 0; k < 600; ++k) {
    const double t = 0.1 * k;
    schedule.push(t, Vector3::Zero(), Vector3::Zero(), Vector3(t < 5.0 ? 0.0 : 60.0, 0.0, 0.0), 0);
  }
  return simulate_log(vessel, schedule, truth, GeneratorOptions{}, seed);
}
}  // namespace

TEST(Identify, OneStepDoesNotMistakeADelayForALag) {
  // One transient fixes the response's lag but barely its shape: on some noise draws delay and
  // first-order lag fit it equally well, and the answer must then be not_separable naming
  // both, not a guess; on others the delay fits better and is named alone. Never the lag
  // alone. Eight noise draws: both answers occur (6 of 16 seeds name the delay alone).
  EffectSet truth;
  truth.delay_s = 0.3;
  const auto vessel = usv::model::load_vessel(kVesselFile);
  int not_separable = 0, delay_alone = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const ReplayEngine engine(vessel, single_step_log(truth, seed));
    Identifier identifier(engine, IdentifyOptions{});
    const Identification id = identifier.run();
    std::vector<std::string> names;
    for (const auto& e : id.effects) names.push_back(candidate(e.kind).name);
    const bool has_delay = std::find(names.begin(), names.end(), "actuator_delay") != names.end();
    const bool has_lag = std::find(names.begin(), names.end(), "actuator_lag") != names.end();
    if (id.verdict == "not_separable") {
      EXPECT_TRUE(has_delay && has_lag) << "seed " << seed;
      EXPECT_FALSE(id.alternatives.empty()) << "seed " << seed;
      ++not_separable;
    } else {
      EXPECT_EQ(id.verdict, "effects_found") << "seed " << seed;
      EXPECT_EQ(names, std::vector<std::string>{"actuator_delay"}) << "seed " << seed;
      ++delay_alone;
    }
  }
  EXPECT_GT(not_separable, 0);
  EXPECT_GT(delay_alone, 0);
}

TEST(Identify, ShortLogStillNamesAStrongForce) {
  // Held-out blocks shrink with the log, so a one-minute log is still judged on held-out data.
  EffectSet truth;
  truth.world_force_north_N = 100.0;
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const ReplayEngine engine(vessel, single_step_log(truth));
  Identifier identifier(engine, IdentifyOptions{});
  const Identification id = identifier.run();
  EXPECT_EQ(id.verdict, "effects_found");
  ASSERT_EQ(id.effects.size(), 1u);
  EXPECT_EQ(id.effects[0].kind, EffectKind::kWorldForce);
}

TEST(Waves, PeakIsFoundAndItsModelWhitensTheResidual) {
  EffectSet truth;
  truth.wave_gain_north = 800.0;
  truth.wave_gain_east = 600.0;
  truth.wave_gain_yaw = 500.0;
  truth.wave_natural_frequency = 1.6;
  truth.wave_damping = 0.12;
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const ReplayEngine engine(vessel, generated(truth, 900.0, 17));
  Identifier identifier(engine, IdentifyOptions{});
  const Identification id = identifier.run();
  ASSERT_TRUE(id.waves.detected);
  EXPECT_NEAR(id.waves.natural_frequency_rad_s, 1.6, 0.1);
  EXPECT_EQ(id.verdict, "effects_found");
  ASSERT_EQ(id.effects.size(), 1u);
  EXPECT_EQ(id.effects[0].kind, EffectKind::kWaves);
  // Innovations of the wave model are at the white floor.
  EXPECT_NEAR(id.chi2_fitted / static_cast<double>(id.residual_count), 1.0, 0.05);
}

TEST(Waves, NoPeakInWhiteNoise) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const ReplayEngine engine(vessel, read_log(kNullLog));
  Identifier identifier(engine, IdentifyOptions{});
  EXPECT_FALSE(identifier.run().waves.detected);
}
