#pragma once
// Open-loop replay of a vessel log through the simulator (the sim-vs-measured workflow).
//
// Log format (CSV, header line, one row per 0.1 s):
//   t [s], x, y [m, local NED], psi [rad, NED, wrapped], u, v [m/s], r [rad/s] (BODY, as
//   measured), tau_x, tau_y, tau_n [% thrust-mode demands sent], stinger (0 raised, 1 submerged)
// Files ending in ".gz" are read through zlib.
//
// Replay starts the model from the log's first state (pose of row 0; velocities by default from
// the poses of rows 0-2, which are noise-free, since one noisy velocity sample would bias the
// whole run: a 0.002 rad/s error in r alone turns the heading by ~0.04 rad), and, for
// each row k, sets the Stinger from the row's column and steps one io period with the row's
// demands; simulated row k is the state at t_k. The output has the same columns: the pose and
// the velocities the simulated navigation reports (with measurement noise if that effect is
// on), demands and Stinger copied from the input.
#include <cstdint>
#include <string>
#include <vector>

#include "model/vessel_model.hpp"
#include "sim/simulator.hpp"

namespace usv::sim {

struct LogRow {
  double t_s = 0.0;
  model::Vector3 eta = model::Vector3::Zero();
  model::Vector3 nu = model::Vector3::Zero();
  model::Vector3 demand_pct = model::Vector3::Zero();
  double stinger = 0.0;  // 0 raised, 1 submerged
};

/// Reads a log; throws std::runtime_error naming the file, line and problem.
std::vector<LogRow> read_log_csv(const std::string& path);
/// Writes a log in the same schema (full precision); throws std::runtime_error on failure.
void write_log_csv(const std::string& path, const std::vector<LogRow>& rows);

enum class StingerReplay {
  kDirect,    // the Stinger column switches the model at once (as the log's generator does)
  kCommanded  // the column's changes become lower/raise commands, timed by the vessel file
};

enum class InitialVelocity {
  kFromPose,  // differentiate the first rows' (noise-free, section 3.3.1) poses: default
  kMeasured   // the first row's measured velocities, noise included
};

struct ReplayOptions {
  StingerReplay stinger = StingerReplay::kDirect;
  InitialVelocity initial_velocity = InitialVelocity::kFromPose;
  std::uint64_t seed = 1;
};

/// BODY velocity at row 0 from the poses of rows 0-2 (second-order forward difference; first
/// order with two rows, the measured velocity with one).
model::Vector3 initial_velocity_from_pose(const std::vector<LogRow>& log);

/// Drives the model open loop with the log's demands and Stinger column from its first state.
/// The log's sample interval must equal params.io_period_s (throws std::runtime_error).
std::vector<LogRow> replay_log(const model::VesselParams& vessel, const SimParams& params,
                               const std::vector<LogRow>& log, const ReplayOptions& options = {});

/// How far a simulated log is from a measured one.
struct LogGap {
  model::Vector3 velocity_rms = model::Vector3::Zero();  // RMS of u, v, r differences
  double final_position_error_m = 0.0;
  double max_position_error_m = 0.0;
  double final_heading_error_rad = 0.0;  // ssa(sim - log) at the last row
};
/// Compares two logs row by row (same length and times; throws std::runtime_error).
LogGap compare_logs(const std::vector<LogRow>& simulated, const std::vector<LogRow>& measured);

}  // namespace usv::sim
