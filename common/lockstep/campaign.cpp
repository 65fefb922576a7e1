#include "lockstep/campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/statistics.hpp"
#include "lockstep/json.hpp"

namespace usv::lockstep {

Proportion wilson95(int count, int total) {
  Proportion p;
  p.count = count;
  p.total = total;
  if (total == 0) return p;
  const double z = 1.959963984540054;
  const double n = total;
  const double phat = count / n;
  const double denominator = 1.0 + z * z / n;
  const double centre = (phat + z * z / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(phat * (1.0 - phat) / n + z * z / (4.0 * n * n)) / denominator;
  p.rate = phat;
  p.low = std::max(0.0, centre - half);
  p.high = std::min(1.0, centre + half);
  return p;
}

Distribution distribution(std::vector<double> values) {
  Distribution d;
  d.count = static_cast<int>(values.size());
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.median = core::quantile_of_sorted(values, 0.5);
  d.p95 = core::quantile_of_sorted(values, 0.95);
  d.max = values.back();
  double sum = 0.0;
  for (double v : values) sum += v;
  d.mean = sum / values.size();
  return d;
}

Aggregate aggregate(const std::vector<RunResult>& runs, int max_attempts) {
  Aggregate a;
  a.runs = static_cast<int>(runs.size());
  int recovered = 0;
  std::vector<int> within(static_cast<std::size_t>(std::max(max_attempts, 1)), 0);
  std::vector<double> attempts, times, side_latched, side_all, heading, closing, demand, idle,
      toward;
  int wash_runs = 0;
  for (const RunResult& r : runs) {
    if (r.recovered) {
      ++recovered;
      times.push_back(r.time_s);
      for (int k = std::max(r.attempts, 1); k <= max_attempts; ++k) ++within[k - 1];
    }
    if (r.false_confirm) ++a.false_confirms;
    if (r.final_phase == "SAFE_STOP") ++a.safe_stops;
    attempts.push_back(r.attempts);
    for (const ContactRecord& c : r.contacts) {
      ++a.contacts;
      if (c.latched) {
        ++a.latched;
        side_latched.push_back(std::abs(c.sideways_error_m));
        heading.push_back(std::abs(c.heading_error_deg));
        closing.push_back(c.closing_speed_ms);
      } else if (c.outcome == "miss") {
        ++a.misses;
      } else {
        ++a.collisions;
      }
      side_all.push_back(std::abs(c.sideways_error_m));
    }
    for (const TransitionRecord& t : r.transitions) {
      if (t.to == "RETURN" || t.to == "SAFE_STOP") ++a.abort_reasons[t.reason];
    }
    demand.push_back(r.max_abs_demand_pct);
    idle.push_back(r.near_auv_above_idle_s);
    toward.push_back(r.near_auv_wash_toward_auv_s);
    if (r.near_auv_wash_toward_auv_s > 0.0) ++wash_runs;
  }
  a.recovered = wilson95(recovered, a.runs);
  for (int k = 0; k < max_attempts; ++k) a.recovered_within.push_back(wilson95(within[k], a.runs));
  a.attempts = distribution(attempts);
  a.time_recovered_s = distribution(times);
  a.sideways_latched_m = distribution(side_latched);
  a.sideways_all_m = distribution(side_all);
  a.heading_latched_deg = distribution(heading);
  a.closing_latched_ms = distribution(closing);
  a.max_abs_demand_pct = distribution(demand);
  a.near_auv_above_idle_s = distribution(idle);
  a.near_auv_wash_toward_auv_s = distribution(toward);
  a.runs_with_wash_toward_auv = wilson95(wash_runs, a.runs);
  return a;
}

namespace {

void quantize_result(RunResult& r) {
  r.time_s = quantize(r.time_s);
  r.max_abs_demand_pct = quantize(r.max_abs_demand_pct);
  r.near_auv_above_idle_s = quantize(r.near_auv_above_idle_s);
  r.near_auv_wash_toward_auv_s = quantize(r.near_auv_wash_toward_auv_s);
  r.start_distance_m = quantize(r.start_distance_m);
  r.start_bearing_deg = quantize(r.start_bearing_deg);
  for (ContactRecord& c : r.contacts) {
    c.t_s = quantize(c.t_s);
    c.sideways_error_m = quantize(c.sideways_error_m);
    c.heading_error_deg = quantize(c.heading_error_deg);
    c.closing_speed_ms = quantize(c.closing_speed_ms);
  }
  for (TransitionRecord& t : r.transitions) t.t_s = quantize(t.t_s);
  for (PathSample& p : r.path) {
    for (double* v : {&p.t_s, &p.x_m, &p.y_m, &p.auv_x_m, &p.auv_y_m, &p.auv_psi_rad}) {
      *v = quantize(*v);
    }
  }
}

void write_proportion(JsonWriter& w, const std::string& key, const Proportion& p) {
  w.begin_object(key);
  w.integer("count", p.count);
  w.integer("total", p.total);
  w.number("rate", p.rate);
  w.numbers("wilson95", {p.low, p.high});
  w.end_object();
}

void write_distribution(JsonWriter& w, const std::string& key, const Distribution& d) {
  w.begin_object(key);
  w.integer("count", d.count);
  w.number("median", d.median);
  w.number("p95", d.p95);
  w.number("max", d.max);
  w.number("mean", d.mean);
  w.end_object();
}

}  // namespace

bool keeps_path(int index, int runs, int count) {
  if (count <= 0 || runs <= 0) return false;
  const int stride = (runs + count - 1) / count;
  return index % stride == 0;
}

std::vector<RunResult> run_campaign(const RunSetup& setup, const CampaignSpec& spec, int jobs,
                                    int shard_index, int shard_count,
                                    const std::function<void(int, int, int)>& progress,
                                    int path_runs) {
  std::vector<int> indices;
  for (int i = 0; i < spec.runs; ++i) {
    if (i % shard_count == shard_index) indices.push_back(i);
  }
  std::vector<RunResult> results(indices.size());
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  int done = 0, recovered = 0;
  auto worker = [&]() {
    while (true) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= indices.size()) return;
      RunOptions options;
      if (keeps_path(indices[slot], spec.runs, path_runs)) options.path_period_s = kPathPeriodS;
      RunResult r =
          run_mission(setup, spec.base_seed + static_cast<std::uint64_t>(indices[slot]), options);
      quantize_result(r);
      results[slot] = std::move(r);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (results[slot].recovered) ++recovered;
      if (progress) progress(done, static_cast<int>(indices.size()), recovered);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(jobs, 1); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  return results;
}

std::string campaign_json(const CampaignSpec& spec, const std::vector<RunResult>& runs,
                          int max_attempts) {
  const Aggregate a = aggregate(runs, max_attempts);
  JsonWriter w;
  w.begin_object();
  w.text("scenario", spec.scenario);
  w.text("preset", spec.preset);
  w.integer("base_seed", static_cast<std::int64_t>(spec.base_seed));
  w.integer("runs_total", spec.runs);
  w.text("overrides", spec.overrides);
  w.integer("max_attempts", max_attempts);
  w.begin_array("runs");
  for (const RunResult& r : runs) {
    w.begin_object();
    w.integer("seed", static_cast<std::int64_t>(r.seed));
    w.boolean("recovered", r.recovered);
    w.integer("attempts", r.attempts);
    w.number("time_s", r.time_s);
    w.text("final_phase", r.final_phase);
    w.boolean("false_confirm", r.false_confirm);
    w.number("max_abs_demand_pct", r.max_abs_demand_pct);
    w.number("near_auv_above_idle_s", r.near_auv_above_idle_s);
    w.number("near_auv_wash_toward_auv_s", r.near_auv_wash_toward_auv_s);
    w.number("start_distance_m", r.start_distance_m);
    w.number("start_bearing_deg", r.start_bearing_deg);
    w.begin_array("contacts");
    for (const ContactRecord& c : r.contacts) {
      w.begin_object();
      w.number("t_s", c.t_s);
      w.integer("attempt", c.attempt);
      w.text("outcome", c.outcome);
      w.boolean("latched", c.latched);
      w.number("sideways_error_m", c.sideways_error_m);
      w.number("heading_error_deg", c.heading_error_deg);
      w.number("closing_speed_ms", c.closing_speed_ms);
      w.end_object();
    }
    w.end_array();
    w.begin_array("transitions");
    for (const TransitionRecord& t : r.transitions) {
      w.begin_object();
      w.number("t_s", t.t_s);
      w.text("from", t.from);
      w.text("to", t.to);
      w.integer("attempt", t.attempt);
      w.text("reason", t.reason);
      w.end_object();
    }
    w.end_array();
    if (!r.path.empty()) {
      // [t_s, x_m, y_m, auv_x_m, auv_y_m, auv_psi_rad] per sample.
      w.begin_array("path");
      for (const PathSample& p : r.path) {
        w.numbers("", {p.t_s, p.x_m, p.y_m, p.auv_x_m, p.auv_y_m, p.auv_psi_rad});
      }
      w.end_array();
    }
    w.end_object();
  }
  w.end_array();
  w.begin_object("aggregate");
  w.integer("runs", a.runs);
  write_proportion(w, "recovered", a.recovered);
  w.begin_array("recovered_within_attempts");
  for (const Proportion& p : a.recovered_within) write_proportion(w, "", p);
  w.end_array();
  w.integer("false_confirms", a.false_confirms);
  w.integer("safe_stops", a.safe_stops);
  write_distribution(w, "attempts", a.attempts);
  write_distribution(w, "time_recovered_s", a.time_recovered_s);
  w.begin_object("contacts");
  w.integer("total", a.contacts);
  w.integer("latched", a.latched);
  w.integer("miss", a.misses);
  w.integer("collision", a.collisions);
  write_distribution(w, "abs_sideways_error_latched_m", a.sideways_latched_m);
  write_distribution(w, "abs_sideways_error_all_m", a.sideways_all_m);
  write_distribution(w, "abs_heading_error_latched_deg", a.heading_latched_deg);
  write_distribution(w, "closing_speed_latched_ms", a.closing_latched_ms);
  w.end_object();
  write_distribution(w, "max_abs_demand_pct", a.max_abs_demand_pct);
  w.begin_object("jet_wash_within_10m");
  write_distribution(w, "above_idle_s", a.near_auv_above_idle_s);
  write_distribution(w, "above_idle_toward_auv_s", a.near_auv_wash_toward_auv_s);
  write_proportion(w, "runs_with_wash_toward_auv", a.runs_with_wash_toward_auv);
  w.end_object();
  w.begin_object("abort_reasons");
  for (const auto& [reason, count] : a.abort_reasons) w.integer(reason, count);
  w.end_object();
  w.end_object();
  w.end_object();
  return w.str();
}

std::vector<RunResult> read_campaign_json(const std::string& path, CampaignSpec& spec,
                                          int& max_attempts) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not a campaign file: " + e.what());
  }
  if (!root["runs"] || !root["scenario"]) throw std::runtime_error(path + ": no campaign runs");
  spec.scenario = root["scenario"].as<std::string>();
  spec.preset = root["preset"].as<std::string>();
  spec.base_seed = root["base_seed"].as<std::uint64_t>();
  spec.runs = root["runs_total"].as<int>();
  spec.overrides = root["overrides"].as<std::string>();
  max_attempts = root["max_attempts"].as<int>();
  std::vector<RunResult> runs;
  for (const YAML::Node& n : root["runs"]) {
    RunResult r;
    r.seed = n["seed"].as<std::uint64_t>();
    r.recovered = n["recovered"].as<bool>();
    r.attempts = n["attempts"].as<int>();
    r.time_s = n["time_s"].as<double>();
    r.final_phase = n["final_phase"].as<std::string>();
    r.false_confirm = n["false_confirm"].as<bool>();
    r.max_abs_demand_pct = n["max_abs_demand_pct"].as<double>();
    r.near_auv_above_idle_s = n["near_auv_above_idle_s"].as<double>();
    r.near_auv_wash_toward_auv_s = n["near_auv_wash_toward_auv_s"].as<double>();
    r.start_distance_m = n["start_distance_m"].as<double>();
    r.start_bearing_deg = n["start_bearing_deg"].as<double>();
    for (const YAML::Node& c : n["contacts"]) {
      ContactRecord record;
      record.t_s = c["t_s"].as<double>();
      record.attempt = c["attempt"].as<int>();
      record.outcome = c["outcome"].as<std::string>();
      record.latched = c["latched"].as<bool>();
      record.sideways_error_m = c["sideways_error_m"].as<double>();
      record.heading_error_deg = c["heading_error_deg"].as<double>();
      record.closing_speed_ms = c["closing_speed_ms"].as<double>();
      r.contacts.push_back(record);
    }
    for (const YAML::Node& t : n["transitions"]) {
      r.transitions.push_back(TransitionRecord{t["t_s"].as<double>(), t["from"].as<std::string>(),
                                               t["to"].as<std::string>(), t["attempt"].as<int>(),
                                               t["reason"].as<std::string>()});
    }
    const YAML::Node path_node = n["path"];
    for (std::size_t k = 0; path_node && k < path_node.size(); ++k) {
      const YAML::Node p = path_node[k];
      if (p.size() != 6) throw std::runtime_error(path + ": a path sample needs 6 numbers");
      r.path.push_back(PathSample{p[0].as<double>(), p[1].as<double>(), p[2].as<double>(),
                                  p[3].as<double>(), p[4].as<double>(), p[5].as<double>()});
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string summary_text(const CampaignSpec& spec, const Aggregate& a) {
  std::string out;
  char line[256];
  auto pct = [](const Proportion& p) {
    char b[96];
    std::snprintf(b, sizeof(b), "%d/%d = %.1f %% [%.1f, %.1f]", p.count, p.total, 100.0 * p.rate,
                  100.0 * p.low, 100.0 * p.high);
    return std::string(b);
  };
  std::snprintf(line, sizeof(line), "scenario %s, preset %s, seeds %llu..%llu\n",
                spec.scenario.c_str(), spec.preset.c_str(),
                static_cast<unsigned long long>(spec.base_seed),
                static_cast<unsigned long long>(spec.base_seed + spec.runs - 1));
  out += line;
  out += "recovered:              " + pct(a.recovered) + "\n";
  for (std::size_t k = 0; k < a.recovered_within.size(); ++k) {
    std::snprintf(line, sizeof(line), "  within %zu attempt(s):  ", k + 1);
    out += line + pct(a.recovered_within[k]) + "\n";
  }
  std::snprintf(line, sizeof(line),
                "safe stops %d, false confirmations %d, attempts mean %.2f, time to recover "
                "median %.0f s\n",
                a.safe_stops, a.false_confirms, a.attempts.mean, a.time_recovered_s.median);
  out += line;
  std::snprintf(line, sizeof(line),
                "contacts %d: latched %d, miss %d, collision %d; |sideways| at latch median "
                "%.3f m p95 %.3f m; all contacts median %.3f m\n",
                a.contacts, a.latched, a.misses, a.collisions, a.sideways_latched_m.median,
                a.sideways_latched_m.p95, a.sideways_all_m.median);
  out += line;
  std::snprintf(line, sizeof(line),
                "at latch: |heading error| median %.2f deg, closing speed median %.2f m/s\n",
                a.heading_latched_deg.median, a.closing_latched_ms.median);
  out += line;
  std::snprintf(line, sizeof(line),
                "jets within 10 m of the AUV: above idle mean %.1f s (max %.1f s), stream toward "
                "the AUV mean %.1f s in %s runs; largest |demand| median %.0f %%\n",
                a.near_auv_above_idle_s.mean, a.near_auv_above_idle_s.max,
                a.near_auv_wash_toward_auv_s.mean, pct(a.runs_with_wash_toward_auv).c_str(),
                a.max_abs_demand_pct.median);
  out += line;
  for (const auto& [reason, count] : a.abort_reasons) {
    std::snprintf(line, sizeof(line), "  %5d x %s\n", count, reason.c_str());
    out += line;
  }
  return out;
}

}  // namespace usv::lockstep
