#pragma once
// A campaign scenario (config/scenarios/<name>.yaml): the simulator's effects, how each run
// draws its start, the controller's own model and predictor, and the mission parameters.
// Each run draws the USV's start 150-400 m from the AUV at any bearing and heading, the AUV's
// heading and the disturbance directions, all from the run's seed.
#include <string>

#include "config/schema.hpp"
#include "control/nav_filter.hpp"
#include "control/predictor.hpp"
#include "mission/auv_tracker.hpp"
#include "mission/guidance_mission.hpp"
#include "planner/params.hpp"
#include "sim/simulator.hpp"

namespace usv::lockstep {

struct StartParams {
  double min_distance_m = 150.0;
  double max_distance_m = 400.0;
  bool random_force_direction = true;    // world_force direction drawn per run
  bool random_current_direction = true;  // current direction drawn per run
};
void declare(config::Schema& schema, StartParams& params);

/// The controller's view of the vessel: the true model scaled (section 4.1.1: I_z is the most
/// uncertain coefficient), so a campaign can test robustness to a wrong model.
struct ControllerModelParams {
  double I_z_scale = 1.0;  // controller's I_z / true I_z, both Stinger models
};
void declare(config::Schema& schema, ControllerModelParams& params);

struct ScenarioParams {
  std::string description;
  std::string vessel_file;     // relative to the scenario file's folder
  std::string preset;          // config/presets/<preset>.yaml
  bool zone_waypoints = true;  // initial-phase waypoints by figure 4.2 (else straight at RV)
  sim::SimParams sim;
  StartParams start;
  ControllerModelParams controller_model;
  control::PredictorParams predictor;
  control::NavFilterParams nav_filter;
  mission::AuvTrackerParams tracker;
  mission::MissionParams mission;
  planner::GeometryParams planner_geometry;
  planner::ZoneParams planner_zones;
  bool ompl_planner = false;  // initial-phase path by the OMPL planner, seeded by the zones
  planner::TurnParams planner_turn;
  planner::SearchParams planner_search;
};
void declare(config::Schema& schema, ScenarioParams& params);

/// A loaded scenario with its paths resolved.
struct Scenario {
  std::string name;  // file stem
  std::string path;
  std::string presets_dir;  // <scenario folder>/../presets
  std::string vessel_path;
  ScenarioParams params;
};
/// Loads a scenario file, then applies `overrides` (YAML text with the same keys, e.g.
/// "{mission: {max_attempts: 5}}") on top; throws config::ConfigError.
Scenario load_scenario(const std::string& path, const std::string& overrides = "");

}  // namespace usv::lockstep
