// The recorder's figures (issue 7):
//  - bytes per hour of a full stack run: a normal-scenario mission run through the process
//    stack (synchronous) and recorded by usv-recorder; its file size over its simulated span,
//    scaled to an hour (on the vessel, simulated time is real time);
//  - sustained messages per second of the MCAP writer alone (the recorder's chunking, indexes
//    and CRCs, to a file, flushed as the recorder flushes), and of the recorder's path: a
//    reliable raw reader with the recorder's QoS taking samples off loopback DDS and writing
//    them to MCAP.
// The messages are the real ones of that recording (all topics, their real sizes and mix).
// Set USV_BENCH_RECORDING=FILE to use an existing recording instead of running the stack.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "adapter/recording.hpp"
#include "dds/domain.hpp"
#include "dds/participant.hpp"
#include "dds/raw_type.hpp"
#include "dds/topics.hpp"
#include "mcap/mcap.hpp"
#include "support/child_process.hpp"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace dds = usv::dds;
namespace mcap = usv::mcap;

const std::string kQos = std::string(USV_SOURCE_DIR) + "/config/qos/usv_qos.xml";

/// The messages of the recording in file order (the mix the recorder sees).
std::vector<mcap::Message> g_messages;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() /
          ("bench_recorder_" + name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

void BM_McapWriterAlone(benchmark::State& state) {
  const std::string path = temp_path("writer");
  mcap::Writer writer;
  writer.open(path, mcap::WriterOptions{"usv-recovery", "bench", 256 * 1024});
  const auto schema = writer.add_schema("bench", "omgidl", "module m { struct S { double x; }; };");
  for (int c = 1; c <= 16; ++c) writer.add_channel(schema, "topic" + std::to_string(c), "cdr");
  std::size_t i = 0;
  std::uint64_t t = 1;
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    mcap::Message m = g_messages[i];
    m.channel_id = static_cast<std::uint16_t>(1 + m.channel_id % 16);
    m.log_time_ns = ++t;
    writer.write(m);
    bytes += m.data.size();
    // The recorder flushes every 0.5 s; a full stack run makes about 100 messages per 0.1 s.
    if (++i % 500 == 0) writer.flush();
    if (i == g_messages.size()) i = 0;
  }
  writer.close();
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  std::remove(path.c_str());
}
BENCHMARK(BM_McapWriterAlone)->Unit(benchmark::kMicrosecond)->UseRealTime();

/// The recorder's path: write a burst on a reliable DDS writer in one participant, take each
/// sample with a raw reader of the recorder's profile in another, and write it to MCAP.
void BM_RecorderPathDdsTakeToMcap(benchmark::State& state) {
  const int domain = dds::domain_id_for_this_process();
  dds::Participant publisher_side({domain, kQos, "usv_participant", "bench_publisher"});
  dds::Participant recorder_side({domain, kQos, "usv_participant", "bench_recorder"});
  const std::string type = "usv::msg::SimTruth";  // any name: both sides are raw
  // Event writer QoS: reliable, keep-last 32, so a burst of 32 is not overwritten before the
  // reader has it (a control writer's keep-last 1 would drop what the reader cannot take in
  // time, which measures the writer, not the recorder).
  dds::RawWriter writer(publisher_side, "bench/recorder", type, "event_writer");
  dds::RawReader reader(recorder_side, "bench/recorder", type,
                        dds::recorder_reader_profile(dds::QosClass::kControl));
  const auto give_up = std::chrono::steady_clock::now() + 10s;
  while ((writer.matched_readers() < 1 || reader.matched_writers() < 1) &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(10ms);
  }
  const std::string path = temp_path("path");
  mcap::Writer recording;
  recording.open(path, mcap::WriterOptions{"usv-recovery", "bench", 256 * 1024});
  const auto schema = recording.add_schema(type, "omgidl", "module m { struct S { double x; }; };");
  const auto channel = recording.add_channel(schema, "bench/recorder", "cdr");
  constexpr std::size_t kBurst = 32;
  std::size_t next = 0;
  std::uint64_t received = 0, lost = 0, t = 1;
  auto last_flush = std::chrono::steady_clock::now();
  for (auto _ : state) {
    for (std::size_t b = 0; b < kBurst; ++b) {
      const std::string& data = g_messages[next].data;
      writer.write(std::vector<std::uint8_t>(data.begin(), data.end()));
      if (++next == g_messages.size()) next = 0;
    }
    std::size_t got = 0;
    const auto burst_deadline = std::chrono::steady_clock::now() + 1s;
    while (got < kBurst && std::chrono::steady_clock::now() < burst_deadline) {
      recorder_side.wait_for_data(5ms);
      for (dds::RawSample& s : reader.take()) {
        mcap::Message m;
        m.channel_id = channel;
        m.sequence = static_cast<std::uint32_t>(++received);
        m.log_time_ns = ++t;
        m.publish_time_ns = t;
        m.data.assign(s.bytes.begin(), s.bytes.end());
        recording.write(m);
        ++got;
      }
    }
    lost += kBurst - std::min(got, kBurst);
    if (std::chrono::steady_clock::now() - last_flush >= 500ms) {
      recording.flush();
      last_flush = std::chrono::steady_clock::now();
    }
  }
  recording.close();
  state.SetItemsProcessed(static_cast<std::int64_t>(received));
  state.counters["lost"] = static_cast<double>(lost);
  std::remove(path.c_str());
}
BENCHMARK(BM_RecorderPathDdsTakeToMcap)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

/// Runs a normal-scenario mission through the stack and returns its recording ("" on failure).
std::string record_full_run() {
  const std::string path = temp_path("stack");
  usv::test::Process stack({std::string(USV_BINARY_DIR) + "/bin/usv-stack", "--scenario",
                            std::string(USV_SOURCE_DIR) + "/config/scenarios/normal.yaml", "--sync",
                            "--seed", "1", "--record", path, "--qos", kQos, "--domain",
                            std::to_string(dds::domain_id_for_this_process())});
  const int code = stack.wait(300s);
  if (!fs::exists(path)) {
    std::fprintf(stderr, "usv-stack failed (exit %d):\n%s\n", code, stack.output().c_str());
    return "";
  }
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  const char* given = std::getenv("USV_BENCH_RECORDING");
  const std::string path = given != nullptr ? std::string(given) : record_full_run();
  if (path.empty()) return 1;
  const usv::adapter::Recording recording = usv::adapter::read_recording(path);
  std::uint64_t first_ns = 0, last_ns = 0;
  const auto clock = recording.all<usv::msg::SimClock>("sim/clock");
  if (clock.size() >= 2) {
    first_ns = static_cast<std::uint64_t>(clock.front().stamp_ns());
    last_ns = static_cast<std::uint64_t>(clock.back().stamp_ns());
  }
  for (const auto& [topic, list] : recording.messages) {
    g_messages.insert(g_messages.end(), list.begin(), list.end());
  }
  std::sort(
      g_messages.begin(), g_messages.end(),
      [](const mcap::Message& a, const mcap::Message& b) { return a.log_time_ns < b.log_time_ns; });
  const double span_s = static_cast<double>(last_ns - first_ns) * 1e-9;
  const auto size = static_cast<double>(fs::file_size(path));
  std::printf("Full stack run (normal scenario, synchronous, seed 1): %s\n", path.c_str());
  if (span_s > 0.0) {
    std::printf(
        "  %zu messages, %.0f bytes over %.1f s simulated: %.0f messages/s, %.1f kB/s\n"
        "  RECORDING SIZE: %.1f MB per hour of mission (%.0f bytes/hour)\n",
        g_messages.size(), size, span_s, static_cast<double>(g_messages.size()) / span_s,
        size / span_s / 1e3, size / span_s * 3600.0 / 1e6, size / span_s * 3600.0);
  }
  if (g_messages.empty()) return 1;
  if (given == nullptr) std::remove(path.c_str());
  std::printf(
      "Sustained recorder rates: items_per_second below (messages per wall-clock second).\n");
  std::fflush(stdout);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
