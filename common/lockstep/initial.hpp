#pragma once
// What a seeded mission starts from, and the initial-phase path of figure 4.2, shared by the
// lockstep runner and the DDS simulator / planner services, so that lockstep and the process
// stack give the same mission for the same seed (DESIGN.md section 4).
#include <cstdint>
#include <vector>

#include "control/preset.hpp"
#include "core/pose.hpp"
#include "lockstep/runner.hpp"
#include "lockstep/scenario.hpp"
#include "model/vessel_model.hpp"
#include "sim/simulator.hpp"

namespace usv::lockstep {

/// Random stream of the run's initial conditions (the simulator uses streams 1-4).
inline constexpr std::uint64_t kStartStream = 101;

struct InitialConditions {
  model::Vector3 usv_eta = model::Vector3::Zero();  // local NED [m, m, rad]
  core::Pose2D auv_nose;                            // the AUV nose, at the local origin
  sim::SimParams sim_params;                        // the scenario's, directions drawn
  double start_distance_m = 0.0;
  double start_bearing_rad = 0.0;
};

/// The AUV at the origin with a random heading, the USV 150-400 m away at any bearing and
/// heading, and the disturbance directions, all from the run's seed.
InitialConditions draw_initial_conditions(const ScenarioParams& params, std::uint64_t seed);

/// The initial-phase waypoints for a USV pose and the AUV nose pose: the OMPL planner's key
/// waypoints when the setup has one (scenario ompl_planner), else the zones of figure 4.2
/// (escape waypoints first); the last waypoint is the RV point. With the OMPL planner,
/// `followed` receives the dense path (what the replanning policy measures the USV against).
std::vector<core::Pose2D> zone_path(const RunSetup& setup, const core::Pose2D& usv,
                                    const core::Pose2D& auv_nose,
                                    std::vector<core::Pose2D>* followed = nullptr);

}  // namespace usv::lockstep
