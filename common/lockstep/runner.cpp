#include "lockstep/runner.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "control/controller.hpp"
#include "control/gateway.hpp"
#include "control/nav_filter.hpp"
#include "core/angles.hpp"
#include "lockstep/initial.hpp"
#include "mission/auv_tracker.hpp"
#include "mission/guidance_mission.hpp"
#include "planner/replan.hpp"
#include "planner/turn_radius.hpp"
#include "sim/simulator.hpp"

namespace usv::lockstep {
namespace {

sim::StingerCommand to_sim(mission::StingerCommand command) {
  switch (command) {
    case mission::StingerCommand::kLower:
      return sim::StingerCommand::kLower;
    case mission::StingerCommand::kRaise:
      return sim::StingerCommand::kRaise;
    case mission::StingerCommand::kNone:
      break;
  }
  return sim::StingerCommand::kNone;
}

const char* outcome_name(sim::ContactOutcome outcome) {
  switch (outcome) {
    case sim::ContactOutcome::kLatched:
      return "latched";
    case sim::ContactOutcome::kMiss:
      return "miss";
    case sim::ContactOutcome::kCollision:
      return "collision";
  }
  return "unknown";
}

}  // namespace

RunSetup make_setup(const Scenario& scenario, const control::ControlPreset& preset) {
  RunSetup setup{scenario, preset, model::load_vessel(scenario.vessel_path), {}, nullptr};
  setup.controller_vessel = setup.vessel;
  setup.controller_vessel.raised.I_z *= scenario.params.controller_model.I_z_scale;
  setup.controller_vessel.submerged.I_z *= scenario.params.controller_model.I_z_scale;
  if (scenario.params.ompl_planner) {
    planner::PlannerParams params = config::default_params<planner::PlannerParams>();
    params.geometry = scenario.params.planner_geometry;
    params.geometry.rv_distance_m = preset.rv_distance_m;
    params.zones = scenario.params.planner_zones;
    params.turn = scenario.params.planner_turn;
    params.search = scenario.params.planner_search;
    // Lockstep: the simulated clock waits for the plan, and the wall-clock cap would make
    // the run depend on the machine's load; the iteration cap alone bounds the search.
    params.search.time_budget_s = 10.0;
    planner::check_consistent(params, scenario.path);
    // R_min from the model the USV's software has (the controller's view of the vessel).
    const planner::TurnRadius radius =
        planner::derive_turn_radius(model::HydroModel(setup.controller_vessel.raised), params.turn);
    setup.planner = std::make_shared<const planner::Planner>(params, radius.planning_radius_m);
  }
  return setup;
}

RunResult run_mission(const RunSetup& setup, std::uint64_t seed, const RunOptions& options) {
  const ScenarioParams& sp = setup.scenario.params;
  RunResult result;
  result.seed = seed;

  // Initial conditions from the run's seed (lockstep/initial.hpp, shared with the simulator
  // service).
  const InitialConditions initial = draw_initial_conditions(sp, seed);
  const sim::SimParams& sim_params = initial.sim_params;
  result.start_distance_m = initial.start_distance_m;
  result.start_bearing_deg = core::rad2deg(initial.start_bearing_rad);

  sim::Simulator simulator(setup.vessel, sim_params, seed);
  simulator.reset(initial.usv_eta, model::Vector3::Zero(), initial.auv_nose);

  control::NavIngestFilter nav_filter(sp.nav_filter);
  mission::AuvTracker tracker(sp.tracker);
  mission::GuidanceMission mission(sp.mission, setup.preset, setup.vessel.stinger);
  control::Controller controller(setup.preset, setup.controller_vessel, sp.predictor);
  control::JetGateway gateway;
  planner::ReplanPolicy replan(setup.planner ? setup.planner->params().replan
                                             : config::default_params<planner::ReplanParams>());
  std::vector<core::Pose2D> followed;  // the planner's dense path, for the replan policy

  model::Vector3 pending_demand = model::Vector3::Zero();
  sim::StingerCommand pending_stinger = sim::StingerCommand::kNone;
  std::size_t contacts_seen = 0;
  const double dt = sim_params.io_period_s;
  const double time_limit_s = sp.mission.mission_timeout_s + 5.0;
  double terminal_since_s = -1.0;
  double next_path_sample_s = 0.0;
  if (options.trace) {
    *options.trace << "t_s,phase,attempt,x_m,y_m,psi_deg,u,v,r,demand_x,demand_y,demand_n,"
                      "tip_along_m,tip_cross_m,predicted_sideways_m,heading_ref_deg,"
                      "auv_x_m,auv_y_m,auv_psi_deg,stinger_fraction\n";
  }

  while (true) {
    // Sample k, taken at t_k.
    const sim::NavMeasurement nav = simulator.navigation();
    const double t_s = core::to_seconds(nav.stamp_ns);
    const core::Pose2D eta{nav.eta.x(), nav.eta.y(), nav.eta.z()};
    const control::VesselState state = nav_filter.step(nav.stamp_ns, eta, nav.nu);
    if (const auto fix = simulator.auv_fix()) tracker.fix(fix->stamp_ns, fix->nose);
    mission::MissionInput input{nav.stamp_ns, state, tracker.estimate(nav.stamp_ns),
                                simulator.stinger_fraction()};
    const mission::MissionOutput out = mission.step(input);
    if (out.plan_requested && sp.zone_waypoints && input.auv.valid &&
        out.phase == mission::Phase::kTransit) {
      mission.set_path(zone_path(setup, eta, input.auv.nose, &followed));
      replan.requested(nav.stamp_ns, input.auv.nose);
      ++result.plans;
    } else if (setup.planner && sp.zone_waypoints && input.auv.valid &&
               out.phase == mission::Phase::kTransit &&
               replan.decide(nav.stamp_ns, eta, input.auv.nose, followed).replan) {
      // The AUV has drifted or turned, or the USV is far off the path: plan again from here
      // (the planner service does this off the loop; in lockstep the clock waits).
      mission.set_path(zone_path(setup, eta, input.auv.nose, &followed));
      replan.requested(nav.stamp_ns, input.auv.nose);
      ++result.plans;
    }
    const control::ControllerOutput control = controller.step(out.reference, state, nav.stamp_ns);
    gateway.receive(control.demand_pct, out.reference.limits, nav.stamp_ns);

    // Metrics of this tick.
    result.max_abs_demand_pct =
        std::max(result.max_abs_demand_pct, control.demand_pct.cwiseAbs().maxCoeff());
    const core::Pose2D nose = simulator.auv_nose();
    const model::Vector3 usv = simulator.usv_eta();
    const core::SinCos heading = simulator.usv_heading();
    const double c = heading.cos, s = heading.sin;
    const double outlet_x = usv.x() + c * sp.sim.auv.jet_outlet_x_m;
    const double outlet_y = usv.y() + s * sp.sim.auv.jet_outlet_x_m;
    const double to_auv_x = nose.x_m - outlet_x, to_auv_y = nose.y_m - outlet_y;
    if (std::hypot(to_auv_x, to_auv_y) < options.near_auv_radius_m && !simulator.auv_latched()) {
      const sim::JetState jets = simulator.jets();
      if (sim::throttle_above_idle(jets, sp.sim.jets) > 0.0) {
        result.near_auv_above_idle_s += dt;
        // Buckets ahead push the USV forward and send the stream astern; astern, forward.
        const double bucket = 0.5 * (jets.bucket[0] + jets.bucket[1]);
        const double stream_sign = bucket >= 0.0 ? -1.0 : 1.0;  // along BODY x
        if (stream_sign * (c * to_auv_x + s * to_auv_y) > 0.0) {
          result.near_auv_wash_toward_auv_s += dt;
        }
      }
    }
    if (options.path_period_s > 0.0 && t_s >= next_path_sample_s - 1e-9) {
      result.path.push_back(PathSample{t_s, usv.x(), usv.y(), nose.x_m, nose.y_m, nose.psi_rad});
      next_path_sample_s = t_s + options.path_period_s;
    }
    if (options.trace) {
      *options.trace << t_s << ',' << mission::phase_name(out.phase) << ',' << out.attempt << ','
                     << eta.x_m << ',' << eta.y_m << ',' << core::rad2deg(eta.psi_rad) << ','
                     << state.nu.x() << ',' << state.nu.y() << ',' << state.nu.z() << ','
                     << control.demand_pct.x() << ',' << control.demand_pct.y() << ','
                     << control.demand_pct.z() << ',' << out.diagnostics.tip_along_m << ','
                     << out.diagnostics.tip_cross_m << ',' << out.diagnostics.predicted_sideways_m
                     << ',' << core::rad2deg(out.reference.heading_ref_rad) << ',' << nose.x_m
                     << ',' << nose.y_m << ',' << core::rad2deg(nose.psi_rad) << ','
                     << simulator.stinger_fraction() << '\n';
    }

    if (mission::is_terminal(out.phase)) {
      if (terminal_since_s < 0.0) terminal_since_s = t_s;
      // Let the Stinger command and the last demands take effect, then stop.
      if (t_s - terminal_since_s > 2.0) break;
    }
    if (t_s > time_limit_s) break;

    // Tick k+1 applies what sample k produced.
    simulator.step(pending_demand, pending_stinger);
    pending_demand = gateway.output(simulator.now()).demand_pct;
    pending_stinger = to_sim(out.stinger);
    const auto& contacts = simulator.contacts();
    for (; contacts_seen < contacts.size(); ++contacts_seen) {
      const sim::ContactEvent& e = contacts[contacts_seen];
      ContactRecord record;
      record.t_s = core::to_seconds(e.t_ns);
      record.attempt = mission.attempt();
      record.outcome = outcome_name(e.outcome);
      record.latched = e.outcome == sim::ContactOutcome::kLatched;
      record.sideways_error_m = e.sideways_error_m;
      record.heading_error_deg = e.heading_error_deg;
      record.closing_speed_ms = e.closing_speed_ms;
      result.contacts.push_back(record);
    }
  }

  result.final_phase = mission::phase_name(mission.phase());
  result.attempts = mission.attempt();
  const bool says_recovered = mission.phase() == mission::Phase::kRecovered;
  result.recovered = says_recovered && simulator.auv_latched();
  result.false_confirm = says_recovered && !simulator.auv_latched();
  result.time_s = terminal_since_s >= 0.0 ? terminal_since_s : core::to_seconds(simulator.now());
  for (const mission::Transition& t : mission.transitions()) {
    result.transitions.push_back(TransitionRecord{core::to_seconds(t.t_ns),
                                                  mission::phase_name(t.from),
                                                  mission::phase_name(t.to), t.attempt, t.reason});
  }
  return result;
}

}  // namespace usv::lockstep
