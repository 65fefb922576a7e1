// One calm mission through the process stack (synchronous, loopback DDS, its own domain),
// recorded twice: by the launcher's recorder, which runs to a clean stop, and by a second
// usv-recorder started before the stack and killed with SIGKILL mid-mission.
//  - The killed file opens in our reader and in the reference reader (@mcap/core) and holds
//    every message that the independent, cleanly stopped recorder received more than one
//    second before the kill; the simulator's own sequence numbers have no hole.
//  - The clean recording exported to the sim-gap CSV and replayed with usv-replay gives the
//    simulator's trajectory (sim/truth of the same recording) within 0.1 m.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "core/angles.hpp"
#include "sim/replay.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

std::string temp_file(const std::string& name) {
  return std::string(USV_BINARY_DIR) + "/tests/log-" + name + "-" +
         std::to_string(dds::domain_id_for_this_process()) + "." +
         (name.find(".csv") == std::string::npos ? "mcap" : "csv");
}

struct Mission {
  std::string clean;   // the launcher's recorder, stopped cleanly
  std::string killed;  // the second recorder, SIGKILLed
  std::uint64_t kill_wall_ns = 0;
  int stack_exit = -1;
  std::string stack_output;
  std::string recorder_output;
};

std::uint64_t wall_now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

const Mission& mission() {
  static const Mission m = [] {
    Mission r;
    r.clean = temp_file("clean");
    r.killed = temp_file("killed");
    const std::string domain = std::to_string(dds::domain_id_for_this_process());
    Process recorder({kBin + "usv-recorder", "--scenario", kConfig + "scenarios/calm.yaml",
                      "--config", kConfig + "services/stack.yaml", "--qos",
                      kConfig + "qos/usv_qos.xml", "--domain", domain, "--output", r.killed});
    if (!recorder.wait_for_output("recording ", 20s)) {
      r.recorder_output = recorder.output();
      return r;
    }
    Process stack(stack_command("calm", {"--sync", "--seed", "3", "--record", r.clean}));
    // Mid-mission: the transit is over (about half of the run).
    if (stack.wait_for_output("TRANSIT -> APPROACH", 90s)) {
      std::this_thread::sleep_for(1500ms);
      r.kill_wall_ns = wall_now_ns();
      recorder.signal(SIGKILL);
    }
    recorder.wait(10s);
    r.recorder_output = recorder.output();
    r.stack_exit = stack.wait(90s);
    r.stack_output = stack.output();
    return r;
  }();
  return m;
}

/// The recorder's own account of samples it never got: per topic, the last running total
/// of its "samples lost on 'TOPIC': N in total" lines.
std::map<std::string, std::size_t> lost_samples_in(const std::string& recorder_output) {
  std::map<std::string, std::size_t> lost;
  const std::string marker = "samples lost on '";
  for (std::size_t at = recorder_output.find(marker); at != std::string::npos;
       at = recorder_output.find(marker, at + 1)) {
    const std::size_t name_begin = at + marker.size();
    const std::size_t name_end = recorder_output.find("': ", name_begin);
    if (name_end == std::string::npos) break;
    const std::string topic = recorder_output.substr(name_begin, name_end - name_begin);
    lost[topic] = std::stoul(recorder_output.substr(name_end + 3));
  }
  return lost;
}

std::string tail(const std::string& text) {
  return text.substr(text.size() > 3000 ? text.size() - 3000 : 0);
}

TEST(RecorderKill, KilledMidMissionKeepsEveryMessageOlderThanOneSecond) {
  const Mission& m = mission();
  ASSERT_GT(m.kill_wall_ns, 0u) << tail(m.recorder_output) << tail(m.stack_output);
  ASSERT_EQ(m.stack_exit, 0) << tail(m.stack_output);

  const Recording killed = read_recording(m.killed);
  const Recording clean = read_recording(m.clean);
  EXPECT_FALSE(killed.summary.complete);
  EXPECT_TRUE(clean.summary.complete);

  // Every message the independent recorder got more than 1 s before the kill is in the
  // killed file, byte for byte, unless the killed recorder itself reported it lost (DDS told
  // it the writer no longer held the sample; the recorder logs that within 0.1 s, so a loss
  // before the cutoff is in its output before the kill). (The recorders' own health reports
  // differ by nature.)
  const std::map<std::string, std::size_t> reported_lost = lost_samples_in(m.recorder_output);
  //
  // A volatile reader gets only what its writer wrote after the two matched, and the two
  // recorders match each writer at their own moment of discovery: the jet gateway publishes
  // from its start, before the stack clock runs, so under load one recorder can match it a
  // second later than the other. Reliable delivery keeps the writer's order, so a message
  // the killed recorder lacks that the clean one logged before the killed one's first
  // message on that topic was written before the killed recorder matched the writer; those
  // are counted apart (and bounded), not as losses.
  const std::uint64_t cutoff = m.kill_wall_ns - 1'000'000'000ull;
  std::size_t expected = 0, missing = 0, missing_reported_lost = 0, before_match = 0;
  std::string first_missing;
  for (const auto& [topic, list] : clean.messages) {
    std::size_t missing_here = 0;
    std::multiset<std::string> have;
    std::uint64_t first_in_killed_ns = std::numeric_limits<std::uint64_t>::max();
    const auto k = killed.messages.find(topic);
    if (k != killed.messages.end()) {
      for (const mcap::Message& msg : k->second) {
        have.insert(msg.data);
        first_in_killed_ns = std::min(first_in_killed_ns, msg.log_time_ns);
      }
    }
    for (const mcap::Message& msg : list) {
      if (msg.log_time_ns >= cutoff) continue;
      if (topic == "health") {
        msg::Health h;
        if (decode(msg.data, h) && h.service().to_string() == "recorder") continue;
      }
      ++expected;
      const auto it = have.find(msg.data);
      if (it != have.end()) {
        have.erase(it);
        continue;
      }
      const double before_kill_s = static_cast<double>(m.kill_wall_ns - msg.log_time_ns) * 1e-9;
      if (msg.log_time_ns < first_in_killed_ns) {
        ++before_match;
        std::printf(
            "written before the killed recorder matched its writer: %s, stamp %.3f s, "
            "logged %.3f s before the kill\n",
            topic.c_str(), static_cast<double>(msg.publish_time_ns) * 1e-9, before_kill_s);
        continue;
      }
      ++missing_here;
      std::printf("not in the killed file: %s, stamp %.3f s, logged %.3f s before the kill\n",
                  topic.c_str(), static_cast<double>(msg.publish_time_ns) * 1e-9, before_kill_s);
    }
    const auto lost = reported_lost.find(topic);
    const std::size_t allowed = lost == reported_lost.end() ? 0 : lost->second;
    const std::size_t excused = std::min(missing_here, allowed);
    missing_reported_lost += excused;
    if (missing_here > excused && missing == 0) first_missing = topic;
    missing += missing_here - excused;
  }
  EXPECT_GT(expected, 5000u) << "the kill came too early to test anything";
  // Discovery takes a moment, not the mission: at most 3 s of the gateway's two 10 Hz topics.
  EXPECT_LE(before_match, 60u) << "messages written before the killed recorder matched";
  EXPECT_EQ(missing, 0u) << "of " << expected << " not in the killed file and not reported lost; "
                         << "first topic: " << first_missing;
  // Losses are the exception: the control writers keep 200 samples for repairs.
  EXPECT_LE(missing_reported_lost * 50, expected)
      << missing_reported_lost << " of " << expected << " reported lost by the killed recorder";
  if (missing_reported_lost > 0) {
    std::printf("%zu of %zu messages were never delivered to the killed recorder (it said so)\n",
                missing_reported_lost, expected);
  }

  // The simulator numbers its samples: no hole up to the newest sample in the killed file.
  for (const char* topic : {"sim/truth", "sim/nav_raw"}) {
    std::uint64_t next = 1;
    const auto seqs = std::string(topic) == "sim/truth"
                          ? [&] {
                              std::vector<std::uint64_t> v;
                              for (const auto& s : killed.all<msg::SimTruth>(topic)) v.push_back(s.seq());
                              return v;
                            }()
                          : [&] {
                              std::vector<std::uint64_t> v;
                              for (const auto& s : killed.all<msg::NavRaw>(topic)) v.push_back(s.seq());
                              return v;
                            }();
    for (const std::uint64_t seq : seqs) {
      ASSERT_EQ(seq, next) << topic;
      ++next;
    }
    // At least 50 s of the mission at 10 Hz, so the hole check covers a real stretch (the
    // kill comes 1.5 s of wall time after TRANSIT -> APPROACH, ~51 s into calm seed 3; how far
    // the synchronous stack gets in that 1.5 s depends on the machine: ~96 s here).
    EXPECT_GT(next, 500u) << topic;
  }

  // The reference reader opens the cut file and finds the same messages.
  const std::string tools = std::string(USV_BINARY_DIR) + "/tools/node_modules";
  ASSERT_EQ(::access((tools + "/@mcap/core/package.json").c_str(), R_OK), 0)
      << "reference reader not installed (deploy/setup.sh)";
  Process node({"/usr/bin/env", "NODE_PATH=" + tools, "node",
                std::string(USV_SOURCE_DIR) + "/tests/mcap/read_with_reference.js", m.killed,
                "--stream"});
  ASSERT_EQ(node.wait(60s), 0) << node.output();
  EXPECT_NE(
      node.output().find("\"messages\":" + std::to_string(killed.summary.message_count) + ","),
      std::string::npos)
      << node.output() << " vs ours " << killed.summary.message_count;
}

struct ReplayGap {
  double max_position_error_m = 1e9;
  double max_heading_error_rad = 1e9;
  std::size_t rows = 0;
};

/// Exports the recording to the sim-gap CSV, replays it with usv-replay and compares the
/// replayed pose with sim/truth at the same stamps.
ReplayGap export_and_replay(const std::string& recording_path, const Recording& recording,
                            const std::string& name, const std::vector<std::string>& export_extra) {
  const std::string csv = temp_file(name + "-simgap.csv");
  const std::string replayed = temp_file(name + "-replayed.csv");
  std::vector<std::string> export_args{kBin + "usv-log", "export", recording_path,
                                       "--simgap",       "--out",  csv};
  export_args.insert(export_args.end(), export_extra.begin(), export_extra.end());
  Process exporter(export_args);
  EXPECT_EQ(exporter.wait(60s), 0) << exporter.output();
  Process replay({kBin + "usv-replay", "--model", kConfig + "vessel/odin_stinger.yaml", "--log",
                  csv, "--out", replayed, "--stinger", "commanded", "--initial-velocity",
                  "measured"});
  EXPECT_EQ(replay.wait(60s), 0) << replay.output();
  const std::vector<sim::LogRow> rows = sim::read_log_csv(replayed);
  std::map<std::int64_t, msg::SimTruth> truth;
  for (const auto& t : recording.all<msg::SimTruth>("sim/truth")) truth[t.stamp_ns()] = t;
  const auto nav = recording.all<msg::NavRaw>("sim/nav_raw");
  const std::int64_t t0 = nav.empty() ? 0 : nav.front().stamp_ns();
  ReplayGap gap;
  gap.max_position_error_m = 0.0;
  gap.max_heading_error_rad = 0.0;
  for (const sim::LogRow& row : rows) {
    const std::int64_t stamp =
        t0 + static_cast<std::int64_t>(std::llround(row.t_s * 10.0)) * 100'000'000;
    const auto it = truth.find(stamp);
    if (it == truth.end()) continue;
    const auto& eta = it->second.usv_eta();
    gap.max_position_error_m = std::max(
        gap.max_position_error_m, std::hypot(row.eta.x() - eta.x_m(), row.eta.y() - eta.y_m()));
    gap.max_heading_error_rad =
        std::max(gap.max_heading_error_rad, std::abs(core::ssa(row.eta.z() - eta.psi_rad())));
    ++gap.rows;
  }
  return gap;
}

TEST(SimgapExportReplay, CalmRecordingReplaysToTheSimulatorsTrajectoryWithinTenCentimetres) {
  const Mission& m = mission();
  ASSERT_EQ(m.stack_exit, 0) << tail(m.stack_output);
  const Recording recording = read_recording(m.clean);
  const auto truth = recording.all<msg::SimTruth>("sim/truth");
  ASSERT_GT(truth.size(), 1000u);
  // A real test of both models: the vessel travels far and the Stinger goes down.
  const double travelled = std::hypot(truth.back().usv_eta().x_m() - truth.front().usv_eta().x_m(),
                                      truth.back().usv_eta().y_m() - truth.front().usv_eta().y_m());
  EXPECT_GT(travelled, 100.0);
  double deepest = 0.0;
  for (const auto& t : truth) deepest = std::max(deepest, t.stinger_submerged_fraction());
  EXPECT_GT(deepest, 0.99);

  const ReplayGap gap = export_and_replay(m.clean, recording, "calm", {});
  EXPECT_GT(gap.rows, truth.size() - 5);
  EXPECT_LT(gap.max_position_error_m, 0.1);
  EXPECT_LT(gap.max_heading_error_rad, 0.01);
  std::printf(
      "calm export replayed: max position error %.6f m, max heading error %.6f rad over "
      "%zu rows\n",
      gap.max_position_error_m, gap.max_heading_error_rad, gap.rows);

  // The demand timing is what makes it match: taking each demand as acting from the tick it
  // was computed at (no chain latency) misses by more.
  const ReplayGap early =
      export_and_replay(m.clean, recording, "calm-latency0", {"--chain-latency-ticks", "0"});
  EXPECT_GT(early.max_position_error_m, 0.1);
}

TEST(SimGapOnRecording, TheWorkflowReadsARecordingAndFindsNothingMissingInTheBareModel) {
  const Mission& m = mission();
  ASSERT_EQ(m.stack_exit, 0) << tail(m.stack_output);
  // The calm scenario's simulator is the bare model: nothing is missing from it.
  const std::string out =
      temp_file("simgap-dir.csv").substr(0, temp_file("simgap-dir.csv").size() - 4);
  Process gap({kBin + "usv-sim-gap", "--model", kConfig + "vessel/odin_stinger.yaml", "--log",
               m.clean, "--out", out, "--json", out + "/verdict.json", "--quiet", "--no-report"});
  ASSERT_EQ(gap.wait(90s), 0) << gap.output();
  std::ifstream in(out + "/verdict.json");
  const std::string verdict((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(verdict.find("\"verdict\": \"no_missing_effect\""), std::string::npos) << verdict;
}

}  // namespace
}  // namespace usv::test
