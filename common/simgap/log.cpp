#include "simgap/log.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <zlib.h>

#include "core/angles.hpp"

namespace usv::simgap {

void Log::push(double t, const Vector3& eta_row, const Vector3& nu_row, const Vector3& demand_row,
               int stinger_row) {
  t_s.push_back(t);
  eta.push_back(eta_row);
  nu.push_back(nu_row);
  demand.push_back(demand_row);
  stinger.push_back(stinger_row);
}

const std::vector<std::string>& log_columns() {
  static const std::vector<std::string> columns{"t", "x",     "y",     "psi",   "u",      "v",
                                                "r", "tau_x", "tau_y", "tau_n", "stinger"};
  return columns;
}

namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& column,
                       const std::string& what) {
  std::ostringstream out;
  out << source << ":" << line;
  if (!column.empty()) out << ": column '" << column << "'";
  out << ": " << what;
  throw LogError(out.str());
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool looks_binary(const std::string& text) {
  // MCAP files start with the magic bytes 0x89 "MCAP"; any NUL byte means not a CSV either.
  if (text.size() >= 5 && static_cast<unsigned char>(text[0]) == 0x89 &&
      text.compare(1, 4, "MCAP") == 0)
    return true;
  return text.find('\0') != std::string::npos;
}

}  // namespace

Log parse_log_csv(const std::string& text, const std::string& source) {
  if (looks_binary(text)) {
    throw LogError(source +
                   ": not a CSV log (binary data; reading MCAP recordings is not supported yet, "
                   "export the navigation and demand topics to CSV)");
  }
  const auto& columns = log_columns();
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  bool header_seen = false;
  Log log;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto fields = split(line);
    if (!header_seen) {
      for (std::size_t c = 0; c < columns.size(); ++c) {
        if (c >= fields.size()) fail(source, line_number, columns[c], "missing in the header");
        if (fields[c] != columns[c]) {
          fail(source, line_number, fields[c],
               "unexpected header column " + std::to_string(c + 1) + ", expected '" + columns[c] +
                   "'");
        }
      }
      if (fields.size() > columns.size())
        fail(source, line_number, fields[columns.size()], "unknown extra column in the header");
      header_seen = true;
      continue;
    }
    if (fields.size() != columns.size()) {
      fail(source, line_number, fields.size() < columns.size() ? columns[fields.size()] : "",
           "expected " + std::to_string(columns.size()) + " fields, found " +
               std::to_string(fields.size()));
    }
    double values[11];
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& field = fields[c];
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (field.empty() || end == nullptr || *end != '\0')
        fail(source, line_number, columns[c], "not a number: '" + field + "'");
      if (!std::isfinite(value))
        fail(source, line_number, columns[c], "not finite: '" + field + "'");
      values[c] = value;
    }
    for (int c = 7; c <= 9; ++c) {
      if (std::abs(values[c]) > 100.0 + 1e-9)
        fail(source, line_number, columns[c], "demand outside -100..100 %: " + fields[c]);
    }
    if (values[10] != 0.0 && values[10] != 1.0)
      fail(source, line_number, "stinger", "must be 0 (raised) or 1 (submerged): " + fields[10]);
    if (!log.t_s.empty() && values[0] <= log.t_s.back())
      fail(source, line_number, "t", "time does not increase: " + fields[0]);
    log.push(values[0], Vector3(values[1], values[2], values[3]),
             Vector3(values[4], values[5], values[6]), Vector3(values[7], values[8], values[9]),
             static_cast<int>(values[10]));
    if (log.size() == 2) log.period_s = log.t_s[1] - log.t_s[0];
    if (log.size() > 2) {
      const double step = log.t_s.back() - log.t_s[log.size() - 2];
      if (std::abs(step - log.period_s) > 0.01 * log.period_s) {
        fail(source, line_number, "t",
             "non-uniform sampling: step " + std::to_string(step) + " s, first step " +
                 std::to_string(log.period_s) + " s");
      }
    }
  }
  if (!header_seen) throw LogError(source + ": empty file (no CSV header)");
  if (log.size() < 20)
    throw LogError(source + ": too short (" + std::to_string(log.size()) + " rows; need >= 20)");
  return log;
}

Log read_log(const std::string& path) {
  // zlib reads plain files as they are and gzip files decompressed (tests keep logs as .gz).
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw LogError(path + ": cannot open the file");
  std::string text;
  char buffer[1 << 16];
  int got = 0;
  while ((got = gzread(file, buffer, sizeof buffer)) > 0)
    text.append(buffer, static_cast<std::size_t>(got));
  const bool failed = got < 0;
  gzclose(file);
  if (failed) throw LogError(path + ": read error (corrupt gzip data?)");
  return parse_log_csv(text, path);
}

void write_log(const std::string& path, const Log& log) {
  std::ofstream out(path);
  if (!out) throw LogError(path + ": cannot write the file");
  const auto& columns = log_columns();
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
  out << "\n";
  char buffer[400];
  for (std::size_t k = 0; k < log.size(); ++k) {
    std::snprintf(buffer, sizeof(buffer), "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d\n",
                  log.t_s[k], log.eta[k].x(), log.eta[k].y(), log.eta[k].z(), log.nu[k].x(),
                  log.nu[k].y(), log.nu[k].z(), log.demand[k].x(), log.demand[k].y(),
                  log.demand[k].z(), log.stinger[k]);
    out << buffer;
  }
}

namespace {
// BODY velocity over one interval [a, b] from the pose difference, at the mid heading.
Vector3 interval_velocity(const Log& log, std::size_t a, std::size_t b) {
  const double dt = log.t_s[b] - log.t_s[a];
  const double dpsi = core::ssa(log.eta[b].z() - log.eta[a].z());
  const double psi_mid = log.eta[a].z() + 0.5 * dpsi;
  const double dn = log.eta[b].x() - log.eta[a].x();
  const double de = log.eta[b].y() - log.eta[a].y();
  const double c = std::cos(psi_mid);
  const double s = std::sin(psi_mid);
  return Vector3((c * dn + s * de) / dt, (-s * dn + c * de) / dt, dpsi / dt);
}
}  // namespace

Vector3 pose_velocity(const Log& log, std::size_t k) {
  const std::size_t n = log.size();
  if (n < 3) return Vector3::Zero();
  if (k == 0) return 1.5 * interval_velocity(log, 0, 1) - 0.5 * interval_velocity(log, 1, 2);
  if (k + 1 >= n)
    return 1.5 * interval_velocity(log, n - 2, n - 1) - 0.5 * interval_velocity(log, n - 3, n - 2);
  return 0.5 * (interval_velocity(log, k - 1, k) + interval_velocity(log, k, k + 1));
}

}  // namespace usv::simgap
