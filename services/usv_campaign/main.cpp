// usv-campaign: Monte Carlo campaigns of whole recovery missions in lockstep (DESIGN.md
// section 4, way 3). A thin command-line adapter over common/lockstep.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "cli/args.hpp"
#include "config/schema.hpp"
#include "control/preset.hpp"
#include "lockstep/campaign.hpp"
#include "lockstep/runner.hpp"
#include "lockstep/scenario.hpp"
#include "report/campaign_report.hpp"
#include "report/page.hpp"

namespace {

bool parse_shard(const std::string& text, int& index, int& count) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    index = std::stoi(text.substr(0, slash));
    count = std::stoi(text.substr(slash + 1));
  } catch (const std::exception&) {
    return false;
  }
  return count >= 1 && index >= 0 && index < count;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

int write_output(const std::string& path, const std::string& text) {
  if (path.empty()) return 0;
  std::ofstream out(path);
  out << text;
  if (!out) {
    std::cerr << "usv-campaign: cannot write " << path << "\n";
    return 1;
  }
  return 0;
}

/// The campaign report (--report DIR).
int write_report(const std::string& dir, const std::string& gnuplot_path,
                 const usv::report::CampaignData& campaign, bool quiet) {
  if (dir.empty()) return 0;
  try {
    const usv::report::Gnuplot gnuplot = usv::report::Gnuplot::find(gnuplot_path);
    usv::report::make_directories(dir);
    auto progress = [quiet](int done, int total, const std::string& what) {
      if (quiet) return;
      std::fprintf(stderr, "\rreport [%d/%d] %-20s", done, total, what.c_str());
      if (done == total) std::fprintf(stderr, "\n");
    };
    usv::report::write_campaign_report(campaign, gnuplot, dir, progress);
    std::cout << "report: " << dir << "/index.html\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "usv-campaign: report: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, json_path, preset_name,
      shard_text = "0/1", merge_list, seed_text = "1", trace_path, overrides, preset_overrides,
      report_dir, gnuplot_path;
  int runs = 100;
  int report_paths = 50;
  int jobs = 1;
  bool quiet = false;
  usv::cli::ArgParser args("usv-campaign",
                           "Runs seeded recovery missions (simulator + control chain in lockstep) "
                           "and reports per-run results and aggregates with 95 % Wilson "
                           "intervals.");
  args.option("--scenario", scenario_path, "scenario file (config/scenarios/<name>.yaml)", "FILE");
  args.option("--runs", runs, "number of runs in the whole campaign", "N");
  args.option("--seed", seed_text, "base seed S; run i uses seed S + i", "S");
  args.option("--jobs", jobs, "worker threads (results do not depend on it)", "J");
  args.option("--json", json_path, "write runs and aggregate as JSON", "FILE");
  args.option("--preset", preset_name,
              "gain preset (config/presets/<NAME>.yaml); default: the "
              "scenario's",
              "NAME");
  args.option("--shard", shard_text, "run only the indices i modulo n (0 <= i < n)", "i/n");
  args.option("--merge", merge_list,
              "merge shard JSON files (comma-separated) into --json instead of running", "FILES");
  args.option("--trace", trace_path, "write a per-tick CSV of the single run --seed S (--runs 1)",
              "FILE");
  args.option("--set", overrides,
              "YAML overrides of the scenario, e.g. \"{mission: {max_attempts: 5}}\"", "YAML");
  args.option("--set-preset", preset_overrides,
              "YAML overrides of the preset, e.g. \"{recovery: {K_d_psi: 20000}}\"", "YAML");
  args.option("--report", report_dir,
              "write a report (index.html: success table, histogram of the sideways error at "
              "contact, overlaid paths) into DIR; with --merge the paths kept in the files",
              "DIR");
  args.option("--report-paths", report_paths,
              "runs, spread evenly over the campaign, whose paths the report overlays (and "
              "--json keeps)",
              "N");
  args.option("--gnuplot", gnuplot_path, "gnuplot executable for --report (default: on PATH)",
              "FILE");
  args.flag("--quiet", quiet, "no progress line");
  args.epilog(
      "Examples:\n"
      "  usv-campaign --scenario config/scenarios/normal.yaml --runs 1000 --seed 1 --jobs 2 \\\n"
      "      --json normal.json\n"
      "  usv-campaign --scenario config/scenarios/normal.yaml --runs 1000 --shard 0/2 "
      "--json a.json\n"
      "  usv-campaign --scenario config/scenarios/normal.yaml --runs 1000 --shard 1/2 "
      "--json b.json\n"
      "  usv-campaign --merge a.json,b.json --json normal.json   # identical to the full run\n"
      "  usv-campaign --scenario config/scenarios/normal.yaml --runs 200 --report normal-report\n"
      "Exit codes: 0 done, 1 error, 2 bad command line.");
  args.parse_or_exit(argc, argv);

  try {
    if (!merge_list.empty()) {
      usv::lockstep::CampaignSpec spec;
      std::vector<usv::lockstep::RunResult> all;
      int max_attempts = 0;
      bool first = true;
      for (const std::string& file : split(merge_list, ',')) {
        usv::lockstep::CampaignSpec part;
        int part_attempts = 0;
        auto runs_part = usv::lockstep::read_campaign_json(file, part, part_attempts);
        if (first) {
          spec = part;
          max_attempts = part_attempts;
          first = false;
        } else if (part.scenario != spec.scenario || part.preset != spec.preset ||
                   part.base_seed != spec.base_seed || part.runs != spec.runs ||
                   part.overrides != spec.overrides) {
          std::cerr << "usv-campaign: " << file << " belongs to another campaign\n";
          return 1;
        }
        all.insert(all.end(), runs_part.begin(), runs_part.end());
      }
      std::sort(all.begin(), all.end(),
                [](const auto& a, const auto& b) { return a.seed < b.seed; });
      if (static_cast<int>(all.size()) != spec.runs) {
        std::cerr << "usv-campaign: warning: merged " << all.size() << " of " << spec.runs
                  << " runs\n";
      }
      std::cout << usv::lockstep::summary_text(spec, usv::lockstep::aggregate(all, max_attempts));
      if (write_output(json_path, usv::lockstep::campaign_json(spec, all, max_attempts)) != 0) {
        return 1;
      }
      return write_report(report_dir, gnuplot_path, {spec, max_attempts, std::move(all), 0.0},
                          quiet);
    }
    if (scenario_path.empty()) {
      std::cerr << "usv-campaign: --scenario is required (or --merge)\n" << args.usage();
      return 2;
    }
    int shard_index = 0, shard_count = 1;
    if (!parse_shard(shard_text, shard_index, shard_count)) {
      std::cerr << "usv-campaign: --shard wants i/n with 0 <= i < n, got '" << shard_text << "'\n";
      return 2;
    }
    if (report_paths < 0) {
      std::cerr << "usv-campaign: --report-paths must be 0 or more\n";
      return 2;
    }
    if (runs < 1) {
      std::cerr << "usv-campaign: --runs must be at least 1\n";
      return 2;
    }
    char* end = nullptr;
    const unsigned long long seed = std::strtoull(seed_text.c_str(), &end, 10);
    if (end == seed_text.c_str() || *end != '\0') {
      std::cerr << "usv-campaign: --seed wants a non-negative integer, got '" << seed_text << "'\n";
      return 2;
    }
    const usv::lockstep::Scenario scenario = usv::lockstep::load_scenario(scenario_path, overrides);
    if (preset_name.empty()) preset_name = scenario.params.preset;
    usv::control::ControlPreset preset =
        usv::control::load_preset(scenario.presets_dir, preset_name);
    if (!preset_overrides.empty()) {
      usv::config::Schema schema;
      usv::control::ControlPreset overridden;
      declare(schema, overridden);
      overridden = preset;
      usv::config::load_text(preset_overrides, "--set-preset", schema);
      preset = overridden;
      overrides += " preset:" + preset_overrides;
    }
    const usv::lockstep::RunSetup setup = usv::lockstep::make_setup(scenario, preset);
    usv::lockstep::CampaignSpec spec{scenario.name, preset_name, seed, runs, overrides};
    const int max_attempts = scenario.params.mission.max_attempts;

    if (!trace_path.empty()) {
      std::ofstream trace(trace_path);
      usv::lockstep::RunOptions options;
      options.trace = &trace;
      const auto result = usv::lockstep::run_mission(setup, seed, options);
      std::cout << "seed " << seed << ": " << (result.recovered ? "recovered" : "not recovered")
                << " after " << result.attempts << " attempt(s), " << result.time_s << " s, "
                << result.final_phase << "\n";
      for (const auto& t : result.transitions) {
        std::printf("  %8.1f s  %-13s -> %-13s #%d  %s\n", t.t_s, t.from.c_str(), t.to.c_str(),
                    t.attempt, t.reason.c_str());
      }
      for (const auto& c : result.contacts) {
        std::printf(
            "  contact %8.1f s attempt %d: %s, sideways %.3f m, heading %.2f deg, "
            "closing %.2f m/s\n",
            c.t_s, c.attempt, c.outcome.c_str(), c.sideways_error_m, c.heading_error_deg,
            c.closing_speed_ms);
      }
      return 0;
    }

    auto progress = [&](int done, int total, int recovered) {
      if (quiet) return;
      std::fprintf(stderr, "\r[%d/%d] recovered %d (%.1f %%)", done, total, recovered,
                   100.0 * recovered / done);
      if (done == total) std::fprintf(stderr, "\n");
    };
    auto results = usv::lockstep::run_campaign(
        setup, spec, jobs, shard_index, shard_count, progress,
        report_dir.empty() && !args.given("--report-paths") ? 0 : report_paths);
    std::cout << usv::lockstep::summary_text(spec, usv::lockstep::aggregate(results, max_attempts));
    if (write_output(json_path, usv::lockstep::campaign_json(spec, results, max_attempts)) != 0) {
      return 1;
    }
    return write_report(report_dir, gnuplot_path,
                        {spec, max_attempts, std::move(results), setup.preset.rv_distance_m},
                        quiet);
  } catch (const usv::config::ConfigError& e) {
    std::cerr << "usv-campaign: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "usv-campaign: " << e.what() << "\n";
    return 1;
  }
}
