#pragma once
// Monte Carlo campaigns over the lockstep runner. Run i of a campaign with base seed S has
// seed S + i, so any run is replayable alone (--seed S+i --runs 1) and the result does not
// depend on the number of jobs. A shard i/n holds the runs whose index is i modulo n; merging
// the shards' files gives exactly the file of the whole campaign.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "lockstep/runner.hpp"

namespace usv::lockstep {

struct CampaignSpec {
  std::string scenario;  // name (file stem)
  std::string preset;
  std::uint64_t base_seed = 1;
  int runs = 1;           // in the whole campaign
  std::string overrides;  // YAML overrides applied to the scenario (--set)
};

/// A proportion with its 95 % Wilson score interval.
struct Proportion {
  int count = 0;
  int total = 0;
  double rate = 0.0;
  double low = 0.0;
  double high = 0.0;
};
Proportion wilson95(int count, int total);

struct Distribution {
  int count = 0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};
Distribution distribution(std::vector<double> values);

struct Aggregate {
  int runs = 0;
  Proportion recovered;
  std::vector<Proportion> recovered_within;  // [k-1]: recovered within k attempts
  int false_confirms = 0;
  int safe_stops = 0;
  Distribution attempts;
  Distribution time_recovered_s;
  int contacts = 0, latched = 0, misses = 0, collisions = 0;
  Distribution sideways_latched_m;  // |sideways error| at latched contacts
  Distribution sideways_all_m;      // |sideways error| at every contact
  Distribution heading_latched_deg;
  Distribution closing_latched_ms;
  Distribution max_abs_demand_pct;
  Distribution near_auv_above_idle_s;
  Distribution near_auv_wash_toward_auv_s;
  Proportion runs_with_wash_toward_auv;
  std::map<std::string, int> abort_reasons;
};
Aggregate aggregate(const std::vector<RunResult>& runs, int max_attempts);

/// Which runs keep their path (RunResult::path, a sample every kPathPeriodS) for the
/// campaign report's overlaid paths: about `count` runs spread evenly over the campaign's
/// indices, so the choice depends neither on shards nor on jobs, and memory stays bounded.
bool keeps_path(int index, int runs, int count);
inline constexpr double kPathPeriodS = 1.0;

/// Runs the campaign's indices of one shard on `jobs` threads. `progress(done, total,
/// recovered)` is called from one thread at a time. `path_runs`: see keeps_path().
std::vector<RunResult> run_campaign(const RunSetup& setup, const CampaignSpec& spec, int jobs,
                                    int shard_index, int shard_count,
                                    const std::function<void(int, int, int)>& progress = {},
                                    int path_runs = 0);

std::string campaign_json(const CampaignSpec& spec, const std::vector<RunResult>& runs,
                          int max_attempts);
/// Reads a campaign file back (its spec and runs); throws std::runtime_error.
std::vector<RunResult> read_campaign_json(const std::string& path, CampaignSpec& spec,
                                          int& max_attempts);
/// Human-readable summary of an aggregate.
std::string summary_text(const CampaignSpec& spec, const Aggregate& aggregate);

}  // namespace usv::lockstep
