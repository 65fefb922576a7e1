#include "lockstep/scenario.hpp"

#include <filesystem>

namespace usv::lockstep {

void declare(config::Schema& s, StartParams& p) {
  s.number("min_distance_m", p.min_distance_m, 150.0, {0.0, 10000.0}, "m",
           "nearest USV start from the AUV");
  s.number("max_distance_m", p.max_distance_m, 400.0, {0.0, 10000.0}, "m",
           "farthest USV start from the AUV");
  s.flag("random_force_direction", p.random_force_direction, true,
         "draw the world force's direction per run (else the file's)");
  s.flag("random_current_direction", p.random_current_direction, true,
         "draw the current's direction per run (else the file's)");
}

void declare(config::Schema& s, ControllerModelParams& p) {
  s.number("I_z_scale", p.I_z_scale, 1.0, {0.1, 10.0}, "-",
           "controller's moment of inertia over the true one (section 4.1.1)");
}

void declare(config::Schema& s, ScenarioParams& p) {
  s.text("description", p.description, "", {}, "one line on what the scenario tests");
  s.text("vessel_file", p.vessel_file, "../vessel/odin_stinger.yaml", {},
         "vessel model file, relative to the scenario's folder");
  s.text("preset", p.preset, "table_5_2", {}, "default gain preset (config/presets/<name>.yaml)");
  s.flag("zone_waypoints", p.zone_waypoints, true,
         "initial-phase waypoints by the zones of figure 4.2 (else straight at the RV point)");
  s.group("sim", p.sim, "simulator effects (see the simulator's parameters)");
  s.group("start", p.start, "how each run draws its initial conditions");
  s.group("controller_model", p.controller_model, "the controller's own model of the vessel");
  s.group("predictor", p.predictor, "delay compensation, eq. 3.1");
  s.group("nav_filter", p.nav_filter, "nav ingest low-pass filter, section 3.3.4");
  s.group("tracker", p.tracker, "AUV tracker");
  s.group("mission", p.mission, "mission state machine");
  s.group("planner_geometry", p.planner_geometry, "initial-phase planner geometry (figure 4.2)");
  s.group("planner_zones", p.planner_zones, "initial-phase planner zones (figure 4.2)");
  s.flag("ompl_planner", p.ompl_planner, false,
         "initial-phase path by the OMPL planner (Dubins curves, seeded by the zones) instead "
         "of the zone waypoints; needs zone_waypoints");
  s.group("planner_turn", p.planner_turn, "planner: inputs of the minimum turning radius");
  s.group("planner_search", p.planner_search, "planner: OMPL search and output sampling");
}

Scenario load_scenario(const std::string& path, const std::string& overrides) {
  Scenario scenario;
  scenario.path = path;
  const std::filesystem::path file(path);
  scenario.name = file.stem().string();
  config::Schema schema;
  declare(schema, scenario.params);
  config::load_file(path, schema);
  if (!overrides.empty()) config::load_text(overrides, "--set", schema);
  const std::filesystem::path folder = file.parent_path();
  scenario.presets_dir = (folder / ".." / "presets").lexically_normal().string();
  scenario.vessel_path = (folder / scenario.params.vessel_file).lexically_normal().string();
  return scenario;
}

}  // namespace usv::lockstep
