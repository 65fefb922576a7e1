#include "adapter/stack_config.hpp"

#include <cstdlib>

#include "control/preset.hpp"
#include "lockstep/scenario.hpp"

namespace usv::adapter {

void declare(config::Schema& s, SyncParams& p) {
  s.number("chain_timeout_s", p.chain_timeout_s, 2.0, {0.05, 60.0}, "s",
           "synchronous mode: wall time the simulator waits for the chain's answer to a tick");
  s.number("input_wait_s", p.input_wait_s, 0.5, {0.0, 10.0}, "s",
           "wall time a service waits for the inputs of a tick that belong together");
  s.number("plan_wait_s", p.plan_wait_s, 2.0, {0.0, 60.0}, "s",
           "synchronous mode: wall time guidance waits for a plan it requested");
}

void declare(config::Schema& s, InputGateParams& p) {
  s.number("max_future_s", p.max_future_s, 5.0, {0.1, 3600.0}, "s",
           "a sample stamped further ahead of the service's clock is rejected (x time warp)");
  s.number("max_age_s", p.max_age_s, 60.0, {0.5, 86400.0}, "s",
           "a control-topic sample stamped older than this is rejected (x time warp)");
}

void declare(config::Schema& s, StackParams& p) {
  s.group("origin", p.origin, "local NED origin (the AUV nose's position at the start)");
  s.group("position_gate", p.position_gate, "nav_ingest: position-jump rejection");
  s.group("auv_fix_gate", p.auv_fix_gate,
          "auv_tracker: AUV fixes farther from the last accepted one than the AUV can move");
  s.group("input_gate", p.input_gate, "every reader: stamps too far ahead or behind the clock");
  s.group("auv_pose_change", p.auv_pose_change, "auv_tracker: pose-change flag");
  s.group("gateway", p.gateway, "jet_gateway: staleness of demands");
  s.number("keep_alive_timeout_s", p.keep_alive_timeout_s, 0.2, {0.05, 10.0}, "s",
           "simulated jets go neutral when the gateway's newest output (keep-alive or demand) is "
           "older than this");
  s.number("health_period_s", p.health_period_s, 1.0, {0.1, 60.0}, "s",
           "period of every service's health report");
  s.number("async_input_wait_s", p.async_input_wait_s, 0.03, {0.0, 0.1}, "s",
           "outside sync mode: stack time a service waits for the matching input of a tick "
           "before it takes the newest older one (a lost sample must not stall the chain)");
  s.group("sync", p.sync, "synchronous simulation mode");
}

std::string default_stack_config_file() {
  const char* env = std::getenv("USV_STACK_CONFIG");
  if (env != nullptr && *env != '\0') return env;
  return USV_DEFAULT_STACK_CONFIG;
}

StackConfig load_stack_config(const std::string& scenario_path, const std::string& preset,
                              const std::string& stack_path) {
  const lockstep::Scenario scenario = lockstep::load_scenario(scenario_path);
  const std::string preset_name = preset.empty() ? scenario.params.preset : preset;
  const control::ControlPreset gains = control::load_preset(scenario.presets_dir, preset_name);
  StackConfig config{lockstep::make_setup(scenario, gains),
                     config::load_params<StackParams>(stack_path), scenario_path, stack_path};
  return config;
}

}  // namespace usv::adapter
