#pragma once
// A sim-vs-measured log: the vessel's navigation and the demands it was sent, one row per
// control period (10 Hz, thesis section 2.4).
//
// CSV columns (header required, this order): t [s], x, y [m, local NED], psi [rad, NED,
// wrapped], u, v [m/s], r [rad/s] (measured BODY velocities, noisy), tau_x, tau_y, tau_n
// (Thrust-mode demands sent, percent), stinger (0 raised, 1 submerged). Pose is noise-free as
// on the vessel's INS (thesis section 3.3.1); velocities carry the noise of table 3.1.
#include <stdexcept>
#include <string>
#include <vector>

#include "model/vessel_model.hpp"

namespace usv::simgap {

using model::Vector3;

/// A log that cannot be read: the message names the file, the line and the column.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Log {
  std::vector<double> t_s;
  std::vector<Vector3> eta;     // [x m, y m, psi rad]
  std::vector<Vector3> nu;      // measured [u m/s, v m/s, r rad/s]
  std::vector<Vector3> demand;  // sent [tau_x, tau_y, tau_n] percent
  std::vector<int> stinger;     // 0 raised, 1 submerged
  double period_s = 0.1;        // sample period (uniform)

  std::size_t size() const { return t_s.size(); }
  double duration_s() const { return t_s.empty() ? 0.0 : t_s.back() - t_s.front(); }
  void push(double t, const Vector3& eta_row, const Vector3& nu_row, const Vector3& demand_row,
            int stinger_row);
};

/// The column names of the CSV header, in order.
const std::vector<std::string>& log_columns();

/// Reads a CSV log. Throws LogError naming the file, line and column of the first problem
/// (missing or unknown column, non-numeric or non-finite value, stinger not 0/1, time not
/// increasing, non-uniform sampling). Other formats (e.g. an MCAP recording) are refused
/// with a message saying so.
Log read_log(const std::string& path);
/// Parses CSV text; `source` names it in errors.
Log parse_log_csv(const std::string& text, const std::string& source);
/// Writes a log as CSV with the header of log_columns().
void write_log(const std::string& path, const Log& log);

/// Velocity from the noise-free pose: BODY [u, v, r] at sample k by central differences
/// (one-sided, second-order at the ends). This is the ground velocity the INS pose implies.
Vector3 pose_velocity(const Log& log, std::size_t k);

}  // namespace usv::simgap
