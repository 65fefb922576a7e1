#pragma once
// The lockstep runner (DESIGN.md section 4, way 3): the simulator and the chain's logic
// classes wired in one process at 10 Hz, deterministic from a seed. The chain is the one the
// DDS services run, class for class:
//   nav_ingest (NavIngestFilter) -> auv_tracker (AuvTracker) -> guidance (GuidanceMission,
//   with the planner's zone waypoints) -> controller (Controller) -> jet_gateway (JetGateway)
// with the chain latency of DESIGN.md section 2: the demand computed from sample k is applied
// at tick k+1 (the simulator's actuator delay comes on top).
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "control/preset.hpp"
#include "lockstep/scenario.hpp"
#include "mission/phase.hpp"
#include "model/vessel_model.hpp"
#include "planner/planner.hpp"

namespace usv::lockstep {

struct ContactRecord {
  double t_s = 0.0;
  int attempt = 0;
  std::string outcome;  // "latched", "miss", "collision"
  bool latched = false;
  double sideways_error_m = 0.0;
  double heading_error_deg = 0.0;
  double closing_speed_ms = 0.0;
};

struct TransitionRecord {
  double t_s = 0.0;
  std::string from;
  std::string to;
  int attempt = 0;
  std::string reason;
};

/// A point of a run's path (true poses), for the overlaid paths of the campaign report.
struct PathSample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;                             // USV, local NED
  double auv_x_m = 0.0, auv_y_m = 0.0, auv_psi_rad = 0.0;  // AUV nose, local NED
};

struct RunResult {
  std::uint64_t seed = 0;
  bool recovered = false;      // the mission says RECOVERED and the AUV is truly latched
  bool false_confirm = false;  // RECOVERED without a latched AUV
  int attempts = 0;
  double time_s = 0.0;  // to RECOVERED / SAFE_STOP, or the time limit
  std::string final_phase;
  std::vector<ContactRecord> contacts;
  std::vector<TransitionRecord> transitions;
  int plans = 0;  // initial-phase paths planned: on entering TRANSIT, and the replans
  double max_abs_demand_pct = 0.0;          // largest |demand| sent, any axis
  double near_auv_above_idle_s = 0.0;       // jets above idle within 10 m of the AUV (2.1.2)
  double near_auv_wash_toward_auv_s = 0.0;  // ... with their stream pointing at the AUV
  double start_distance_m = 0.0;
  double start_bearing_deg = 0.0;
  std::vector<PathSample> path;  // every RunOptions::path_period_s; empty unless asked for
};

struct RunOptions {
  std::ostream* trace = nullptr;  // per-tick CSV when set
  double near_auv_radius_m = 10.0;
  double path_period_s = 0.0;  // keep RunResult::path samples this often [s]; 0 = none
};

/// Everything a run needs that does not change between runs (const, shared by threads).
struct RunSetup {
  Scenario scenario;
  control::ControlPreset preset;
  model::VesselParams vessel;                       // the truth
  model::VesselParams controller_vessel;            // the controller's view
  std::shared_ptr<const planner::Planner> planner;  // set when the scenario asks for OMPL
};
RunSetup make_setup(const Scenario& scenario, const control::ControlPreset& preset);

/// One mission from its seed.
RunResult run_mission(const RunSetup& setup, std::uint64_t seed, const RunOptions& options = {});

}  // namespace usv::lockstep
