// usv-plan: plan the initial-phase path from a USV pose to the RV pose of an AUV and print
// it (issue "planner"). The same Planner the planner service runs, without DDS.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "config/schema.hpp"
#include "core/angles.hpp"
#include "model/vessel_model.hpp"
#include "planner/params.hpp"
#include "planner/planner.hpp"
#include "planner/turn_radius.hpp"

namespace {

using usv::core::Pose2D;

/// "x,y,heading_deg" -> pose; throws std::invalid_argument naming the option.
Pose2D parse_pose(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    const bool blank_tail = item.find_first_not_of(" \t", used) == std::string::npos;
    if (used == 0 || !blank_tail || !std::isfinite(value)) {
      throw std::invalid_argument("option " + option + ": '" + item +
                                  "' is not a finite number (expected x_m,y_m,heading_deg, e.g. "
                                  "-150,20,90)");
    }
    values.push_back(value);
  }
  if (values.size() != 3 || (!text.empty() && text.back() == ',')) {
    throw std::invalid_argument("option " + option + ": expected x_m,y_m,heading_deg (three " +
                                "comma-separated numbers), got '" + text + "'");
  }
  return {values[0], values[1], usv::core::deg2rad(values[2])};
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

void print_json(const usv::planner::PlannedPath& path, double r_min, double radius) {
  std::cout << "{\"source\": \"" << path.source << "\"";
  if (!path.continued_by.empty())
    std::cout << ", \"continued_by\": \"" << path.continued_by << "\"";
  std::cout << ", \"length_m\": " << json_number(path.length_m)
            << ", \"planning_time_s\": " << json_number(path.planning_time_s)
            << ", \"iterations\": " << path.iterations
            << ", \"clear\": " << (path.clear ? "true" : "false")
            << ", \"escape_waypoints\": " << path.escape_waypoints
            << ", \"r_min_m\": " << json_number(r_min)
            << ", \"turn_radius_m\": " << json_number(radius) << ", \"waypoints\": [";
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Pose2D& p = path.waypoints[i];
    std::cout << (i ? ", " : "") << "[" << json_number(p.x_m) << ", " << json_number(p.y_m) << ", "
              << json_number(usv::core::rad2deg(p.psi_rad)) << "]";
  }
  std::cout << "]}\n";
}

void print_text(const usv::planner::PlannedPath& path, double r_min, double radius) {
  std::printf("source %s%s%s\n", path.source.c_str(),
              path.continued_by.empty() ? "" : ", continued by ", path.continued_by.c_str());
  std::printf("length %.1f m, planning time %.1f ms, %d search iterations, %s\n", path.length_m,
              1e3 * path.planning_time_s, path.iterations,
              path.clear ? "clear of the keep-out regions" : "NOT CLEAR of the keep-out regions");
  std::printf("R_min %.2f m (raised-Stinger steady turn), planning radius %.2f m\n", r_min, radius);
  std::printf("%zu waypoints (x north m, y east m, heading deg):\n", path.waypoints.size());
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Pose2D& p = path.waypoints[i];
    std::printf("%5zu %10.2f %10.2f %8.2f%s\n", i, p.x_m, p.y_m, usv::core::rad2deg(p.psi_rad),
                i < path.escape_waypoints ? "  (escape)" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string usv_text;
  std::string auv_text;
  std::string config_path;
  std::string vessel_path;
  int seed = -1;
  bool json = false;
  bool zones_only = false;
  bool help_params = false;
  usv::cli::ArgParser args("usv-plan",
                           "Plan the initial-phase path from the USV to the RV pose of the AUV "
                           "(figure 4.2 zones + OMPL RRT* on Dubins curves).");
  args.option("--usv", usv_text,
              "USV pose: x north m, y east m, heading deg (clockwise from north)", "X,Y,HDG", true);
  args.option("--auv", auv_text, "AUV pose, same format", "X,Y,HDG", true);
  args.option("--config", config_path, "planner parameters (default: built-in defaults)", "FILE");
  args.option("--vessel", vessel_path, "vessel model for R_min (default: table 2.3 built in)",
              "FILE");
  args.option("--seed", seed, "seed of the search (default: search.seed of the config)");
  args.flag("--json", json, "print the path as JSON");
  args.flag("--zones-only", zones_only, "figure 4.2 zones joined by Dubins curves, no search");
  args.flag("--help-params", help_params, "list the planner parameters and exit");
  args.epilog("Exit codes: 0 planned, 1 the request cannot be planned, 2 bad arguments or config.");
  if (std::find_if(argv + 1, argv + argc, [](const char* a) {
        return std::string(a) == "--help-params";
      }) != argv + argc) {
    usv::planner::PlannerParams defaults{};
    usv::config::Schema schema;
    usv::planner::declare(schema, defaults);
    std::cout << schema.describe();
    return 0;
  }
  args.parse_or_exit(argc, argv);

  Pose2D usv_pose;
  Pose2D auv_pose;
  try {
    usv_pose = parse_pose("--usv", usv_text);
    auv_pose = parse_pose("--auv", auv_text);
  } catch (const std::invalid_argument& error) {
    std::cerr << "usv-plan: " << error.what() << "\n";
    return 2;
  }
  usv::planner::PlannerParams params;
  usv::model::HydroParams raised = usv::model::raised_stinger_table_2_3();
  try {
    params = usv::planner::load_planner_params(config_path);
    if (!vessel_path.empty()) raised = usv::model::load_vessel(vessel_path).raised;
  } catch (const usv::config::ConfigError& error) {
    std::cerr << "usv-plan: " << error.what() << "\n";
    return 2;
  }
  try {
    const usv::planner::TurnRadius radius =
        usv::planner::derive_turn_radius(usv::model::HydroModel(raised), params.turn);
    const usv::planner::Planner planner(params, radius.planning_radius_m);
    const usv::planner::PlannedPath path =
        zones_only ? planner.plan_zones(usv_pose, auv_pose)
                   : planner.plan(usv_pose, auv_pose, seed >= 0 ? seed : params.search.seed);
    if (json) {
      print_json(path, radius.min_radius_m, radius.planning_radius_m);
    } else {
      print_text(path, radius.min_radius_m, radius.planning_radius_m);
    }
  } catch (const std::exception& error) {
    std::cerr << "usv-plan: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
