#pragma once
// The lockstep runner's view of a seeded mission, for comparison with the process stack.
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "control/preset.hpp"
#include "lockstep/runner.hpp"
#include "lockstep/scenario.hpp"

namespace usv::test {

struct LockstepTick {
  double t_s, x_m, y_m, psi_deg;
  std::string phase;
};

inline lockstep::RunSetup lockstep_setup(const std::string& scenario_path) {
  const lockstep::Scenario scenario = lockstep::load_scenario(scenario_path);
  return lockstep::make_setup(scenario,
                              control::load_preset(scenario.presets_dir, scenario.params.preset));
}

/// The first seed from `first` on whose mission lockstep recovers (0 if none in `tries`).
inline std::uint64_t first_recovering_seed(const lockstep::RunSetup& setup, std::uint64_t first,
                                           int tries) {
  for (std::uint64_t seed = first; seed < first + static_cast<std::uint64_t>(tries); ++seed) {
    if (lockstep::run_mission(setup, seed).recovered) return seed;
  }
  return 0;
}

/// The run and its per-tick trace (pose from the navigation sample of each tick).
inline lockstep::RunResult lockstep_run(const lockstep::RunSetup& setup, std::uint64_t seed,
                                        std::vector<LockstepTick>& ticks) {
  std::stringstream trace;
  trace.precision(17);
  lockstep::RunOptions options;
  options.trace = &trace;
  const lockstep::RunResult result = lockstep::run_mission(setup, seed, options);
  std::string line;
  std::getline(trace, line);  // header
  while (std::getline(trace, line)) {
    std::stringstream fields(line);
    std::string t, phase, attempt, x, y, psi;
    std::getline(fields, t, ',');
    std::getline(fields, phase, ',');
    std::getline(fields, attempt, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    std::getline(fields, psi, ',');
    ticks.push_back({std::stod(t), std::stod(x), std::stod(y), std::stod(psi), phase});
  }
  return result;
}

}  // namespace usv::test
