// usv-replay: drives the vessel model open loop with a log's demands and Stinger column, from
// the log's first state, and writes the simulated log in the same CSV schema. The logic lives
// in common/sim/replay.hpp; this is the command-line adapter.
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/args.hpp"
#include "config/schema.hpp"
#include "sim/replay.hpp"

int main(int argc, char** argv) {
  using namespace usv;
  std::string model_path;
  std::string log_path;
  std::string out_path;
  std::string effects_path;
  std::string stinger_mode = "direct";
  std::string initial_velocity = "pose";
  int seed = 1;
  bool compare = false;
  bool help_params = false;

  cli::ArgParser args("usv-replay",
                      "Drive the vessel model open loop with a log's demands and Stinger column "
                      "from the log's first state; write the same columns, simulated.");
  args.option("--model", model_path, "vessel file (both models and the Stinger)", "FILE");
  args.option("--log", log_path, "input log (CSV, .gz accepted)", "FILE");
  args.option("--out", out_path, "simulated log to write (CSV)", "FILE");
  args.option("--effects", effects_path,
              "effects file: YAML mapping of the simulator's effect groups (default: bare model)",
              "FILE");
  args.option("--stinger", stinger_mode,
              "direct: the Stinger column switches the model at once; commanded: its changes "
              "lower/raise the Stinger over the vessel file's durations",
              "MODE");
  args.option("--initial-velocity", initial_velocity,
              "pose: from the first rows' noise-free poses (smooth motion assumed); measured: "
              "the first row's velocities (exact for a noise-free log, e.g. a recording that "
              "starts at rest)",
              "MODE");
  args.option("--seed", seed, "seed of the random effects", "N");
  args.flag("--compare", compare, "print the velocity RMS and position gaps to the input log");
  args.flag("--help-params", help_params,
            "list every vessel and effects parameter (key, default, range, unit) and exit");
  args.epilog(
      "Example:\n  usv-replay --model config/vessel/odin_stinger.yaml --log in.csv --out sim.csv "
      "--effects effects.yaml\nExit codes: 0 ok, 1 bad input file or config, 2 bad arguments.");
  args.parse_or_exit(argc, argv);

  if (help_params) {
    model::VesselParams vessel{};
    config::Schema vessel_schema;
    declare(vessel_schema, vessel);
    sim::SimParams effects{};
    config::Schema effects_schema;
    declare(effects_schema, effects);
    std::cout << "Vessel file (--model):\n"
              << vessel_schema.describe("  ") << "\nEffects file (--effects):\n"
              << effects_schema.describe("  ");
    return 0;
  }
  if (model_path.empty() || log_path.empty() || out_path.empty()) {
    std::cerr << "usv-replay: --model, --log and --out are required\n\n" << args.usage();
    return 2;
  }
  if (stinger_mode != "direct" && stinger_mode != "commanded") {
    std::cerr << "usv-replay: --stinger must be 'direct' or 'commanded', not '" << stinger_mode
              << "'\n";
    return 2;
  }
  if (initial_velocity != "pose" && initial_velocity != "measured") {
    std::cerr << "usv-replay: --initial-velocity must be 'pose' or 'measured', not '"
              << initial_velocity << "'\n";
    return 2;
  }
  if (seed < 0) {
    std::cerr << "usv-replay: --seed must be non-negative\n";
    return 2;
  }
  try {
    const model::VesselParams vessel = model::load_vessel(model_path);
    const sim::SimParams params = sim::load_sim_params(effects_path);
    const std::vector<sim::LogRow> log = sim::read_log_csv(log_path);
    sim::ReplayOptions options;
    options.seed = static_cast<std::uint64_t>(seed);
    options.initial_velocity = initial_velocity == "pose" ? sim::InitialVelocity::kFromPose
                                                          : sim::InitialVelocity::kMeasured;
    options.stinger =
        stinger_mode == "direct" ? sim::StingerReplay::kDirect : sim::StingerReplay::kCommanded;
    const std::vector<sim::LogRow> simulated = sim::replay_log(vessel, params, log, options);
    sim::write_log_csv(out_path, simulated);
    if (compare) {
      const sim::LogGap gap = sim::compare_logs(simulated, log);
      std::printf(
          "rows %zu\nrms_u_ms %.6f\nrms_v_ms %.6f\nrms_r_rads %.6f\nfinal_position_error_m "
          "%.4f\nmax_position_error_m %.4f\nfinal_heading_error_rad %.6f\n",
          log.size(), gap.velocity_rms.x(), gap.velocity_rms.y(), gap.velocity_rms.z(),
          gap.final_position_error_m, gap.max_position_error_m, gap.final_heading_error_rad);
    }
  } catch (const std::exception& error) {
    std::cerr << "usv-replay: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
