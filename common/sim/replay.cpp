#include "sim/replay.hpp"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"

namespace usv::sim {

namespace {
const char* const kHeader = "t,x,y,psi,u,v,r,tau_x,tau_y,tau_n,stinger";
constexpr int kColumns = 11;

// The whole file as text; gzip when the name ends in ".gz" (zlib also reads plain files).
std::string read_text(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw std::runtime_error(path + ": cannot open");
  std::string text;
  char buffer[65536];
  int got = 0;
  while ((got = gzread(file, buffer, sizeof buffer)) > 0) {
    text.append(buffer, static_cast<std::size_t>(got));
  }
  const bool failed = got < 0;
  gzclose(file);
  if (failed) throw std::runtime_error(path + ": read error");
  return text;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  std::ostringstream out;
  out << path << ":" << line << ": " << what;
  throw std::runtime_error(out.str());
}
}  // namespace

std::vector<LogRow> read_log_csv(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line;
  int line_number = 0;
  std::vector<LogRow> rows;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line_number == 1) {
      if (line != kHeader) fail(path, 1, "expected header '" + std::string(kHeader) + "'");
      continue;
    }
    double values[kColumns];
    std::istringstream fields(line);
    std::string field;
    int count = 0;
    while (std::getline(fields, field, ',')) {
      if (count == kColumns) fail(path, line_number, "more than 11 columns");
      std::size_t used = 0;
      try {
        values[count] = std::stod(field, &used);
      } catch (const std::exception&) {
        fail(path, line_number,
             "column " + std::to_string(count + 1) + " '" + field + "' is not a number");
      }
      if (used != field.size() || !std::isfinite(values[count])) {
        fail(path, line_number,
             "column " + std::to_string(count + 1) + " '" + field + "' is not a finite number");
      }
      ++count;
    }
    if (count != kColumns) fail(path, line_number, "expected 11 columns");
    LogRow row;
    row.t_s = values[0];
    row.eta = model::Vector3(values[1], values[2], values[3]);
    row.nu = model::Vector3(values[4], values[5], values[6]);
    row.demand_pct = model::Vector3(values[7], values[8], values[9]);
    row.stinger = values[10];
    rows.push_back(row);
  }
  if (rows.empty()) fail(path, line_number, "no data rows");
  return rows;
}

void write_log_csv(const std::string& path, const std::vector<LogRow>& rows) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot open for writing");
  std::fprintf(file.get(), "%s\n", kHeader);
  for (const LogRow& r : rows) {
    std::fprintf(file.get(), "%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.6f,%.6f,%.6f,%.0f\n", r.t_s,
                 r.eta.x(), r.eta.y(), r.eta.z(), r.nu.x(), r.nu.y(), r.nu.z(), r.demand_pct.x(),
                 r.demand_pct.y(), r.demand_pct.z(), r.stinger);
  }
  if (std::ferror(file.get()) != 0) throw std::runtime_error(path + ": write error");
}

model::Vector3 initial_velocity_from_pose(const std::vector<LogRow>& log) {
  if (log.size() < 2) return log.front().nu;
  const double dt = log[1].t_s - log[0].t_s;
  auto delta = [](const model::Vector3& to, const model::Vector3& from) {
    model::Vector3 d = to - from;
    d.z() = core::ssa(d.z());
    return d;
  };
  model::Vector3 eta_dot = delta(log[1].eta, log[0].eta) / dt;
  if (log.size() >= 3 && std::abs((log[2].t_s - log[1].t_s) - dt) < 1e-6) {
    // (-3 e0 + 4 e1 - e2) / (2 dt), written with wrapped differences.
    eta_dot = (4.0 * delta(log[1].eta, log[0].eta) - delta(log[2].eta, log[0].eta)) / (2.0 * dt);
  }
  return model::rotation(log[0].eta.z()).transpose() * eta_dot;
}

std::vector<LogRow> replay_log(const model::VesselParams& vessel, const SimParams& params,
                               const std::vector<LogRow>& log, const ReplayOptions& options) {
  if (log.empty()) throw std::runtime_error("replay: empty log");
  for (std::size_t k = 1; k < log.size(); ++k) {
    const double dt = log[k].t_s - log[k - 1].t_s;
    if (std::abs(dt - params.io_period_s) > 1e-3) {
      std::ostringstream out;
      out << "replay: row " << k << " at t = " << log[k].t_s << " s is " << dt
          << " s after the previous one; the io period is " << params.io_period_s << " s";
      throw std::runtime_error(out.str());
    }
  }
  Simulator sim(vessel, params, options.seed);
  const model::Vector3 nu0 = options.initial_velocity == InitialVelocity::kFromPose
                                 ? initial_velocity_from_pose(log)
                                 : log.front().nu;
  sim.reset(log.front().eta, nu0, core::Pose2D{1e6, 1e6, 0.0});
  auto submerged = [](double column) { return column >= 0.5; };
  if (submerged(log.front().stinger)) sim.set_stinger(StingerState::kSubmerged);

  std::vector<LogRow> out;
  out.reserve(log.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    LogRow row = log[k];
    const NavMeasurement nav = sim.navigation();
    row.eta = nav.eta;
    row.nu = nav.nu;
    out.push_back(row);
    if (k + 1 == log.size()) break;

    StingerCommand command = StingerCommand::kNone;
    const bool want_submerged = submerged(log[k].stinger);
    if (options.stinger == StingerReplay::kDirect) {
      const bool is_submerged = sim.stinger_state() == StingerState::kSubmerged;
      if (want_submerged != is_submerged) {
        sim.set_stinger(want_submerged ? StingerState::kSubmerged : StingerState::kRaised);
      }
    } else {
      command = want_submerged ? StingerCommand::kLower : StingerCommand::kRaise;
    }
    sim.step(log[k].demand_pct, command);
  }
  return out;
}

LogGap compare_logs(const std::vector<LogRow>& simulated, const std::vector<LogRow>& measured) {
  if (simulated.size() != measured.size() || simulated.empty()) {
    throw std::runtime_error("compare_logs: the logs differ in length or are empty");
  }
  LogGap gap;
  model::Vector3 sum_squares = model::Vector3::Zero();
  for (std::size_t k = 0; k < simulated.size(); ++k) {
    if (std::abs(simulated[k].t_s - measured[k].t_s) > 1e-6) {
      throw std::runtime_error("compare_logs: row " + std::to_string(k) + " times differ");
    }
    sum_squares += (simulated[k].nu - measured[k].nu).cwiseAbs2();
    const double position_error = (simulated[k].eta.head<2>() - measured[k].eta.head<2>()).norm();
    gap.max_position_error_m = std::max(gap.max_position_error_m, position_error);
  }
  gap.velocity_rms = (sum_squares / static_cast<double>(simulated.size())).cwiseSqrt();
  const LogRow& s = simulated.back();
  const LogRow& m = measured.back();
  gap.final_position_error_m = (s.eta.head<2>() - m.eta.head<2>()).norm();
  gap.final_heading_error_rad = core::ssa(s.eta.z() - m.eta.z());
  return gap;
}

}  // namespace usv::sim
