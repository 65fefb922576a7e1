#pragma once
// What the services of the stack read at startup: the scenario file (the same file the
// lockstep runner reads, so both run the same logic with the same parameters), the gain
// preset, the vessel model, and the service parameters of config/services/stack.yaml.
#include <string>

#include "config/schema.hpp"
#include "control/gateway.hpp"
#include "geodesy/geodesy.hpp"
#include "ingest/pose_change.hpp"
#include "ingest/position_gate.hpp"
#include "lockstep/runner.hpp"

namespace usv::adapter {

/// Synchronous-mode waits (DESIGN.md section 4: the simulator steps as soon as the chain
/// answered tick k).
struct SyncParams {
  double chain_timeout_s = 2.0;  // wall time to wait for the chain's answer, then go on
  double input_wait_s = 0.5;     // wall time a service waits for the matching inputs of a tick
  double plan_wait_s = 2.0;      // wall time guidance waits for a requested plan
};
void declare(config::Schema& schema, SyncParams& params);

/// Stamp checks of every reader of the stack (dds::SampleGate): how far a sample's stamp may
/// lie ahead of or behind the service's clock, in stack time at time warp 1 (stretched by the
/// warp of a simulated clock). Gross errors only: staleness as a control matter is the
/// gateway's (gateway.stale_after_s).
struct InputGateParams {
  double max_future_s = 5.0;  // a stamp further ahead of the service's clock is rejected
  double max_age_s = 60.0;    // control topics: a stamp older than this is rejected
};
void declare(config::Schema& schema, InputGateParams& params);

/// Parameters of the services themselves (config/services/stack.yaml).
struct StackParams {
  geodesy::GeodeticOrigin origin;  // local NED origin: the AUV nose's initial position
  ingest::PositionGateParams position_gate;
  ingest::PositionGateParams auv_fix_gate;  // auv_tracker: jumps of the AUV's fixes
  InputGateParams input_gate;
  ingest::PoseChangeParams auv_pose_change;
  control::GatewayParams gateway;
  double keep_alive_timeout_s = 0.2;  // the jets go neutral without gateway output this long
  double health_period_s = 1.0;
  // Outside sync mode: stack time a service waits for the matching input of a tick (then it
  // takes the newest older one); short, so that one lost sample cannot stall the chain.
  double async_input_wait_s = 0.03;
  SyncParams sync;
};
void declare(config::Schema& schema, StackParams& params);

struct StackConfig {
  lockstep::RunSetup setup;
  StackParams stack;
  std::string scenario_path;
  std::string stack_path;
};

/// The service parameters to use when none are given: $USV_STACK_CONFIG if set, else the
/// source tree's config/services/stack.yaml.
std::string default_stack_config_file();

/// Loads the scenario (with `preset` overriding its preset when non-empty) and the stack
/// parameters (defaults when `stack_path` is empty). Throws config::ConfigError.
StackConfig load_stack_config(const std::string& scenario_path, const std::string& preset,
                              const std::string& stack_path);

}  // namespace usv::adapter
