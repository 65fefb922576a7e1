// Benchmarks of the DDS layer: the cost of the guarded take's validation, of serialising a
// nav/state sample, and the loopback round trip of one sample between two processes (a
// forked echo process answers each nav/state with the same sample on a second topic).
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "dds/domain.hpp"
#include "dds/publisher.hpp"
#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"
#include "dds/validation.hpp"

namespace {

using namespace std::chrono_literals;
namespace dds = usv::dds;
namespace msg = usv::msg;

const std::string kQos = std::string(USV_SOURCE_DIR) + "/config/qos/usv_qos.xml";
constexpr const char* kEchoTopic = "bench/echo";

msg::NavState sample_state() {
  msg::NavState state;
  state.stamp_ns(1'700'000'000'000'000'000);
  state.x_m(120.5);
  state.y_m(-40.25);
  state.psi_rad(1.2);
  state.u_mps(2.0);
  state.v_mps(0.1);
  state.r_radps(0.01);
  return state;
}

void BM_ValidateNavState(benchmark::State& state) {
  const msg::NavState sample = sample_state();
  for (auto _ : state) benchmark::DoNotOptimize(dds::validation::invalid_reason(sample));
}
BENCHMARK(BM_ValidateNavState);

void BM_SerializeNavState(benchmark::State& state) {
  msg::NavState sample = sample_state();
  dds::GuardedPubSubType<msg::NavStatePubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  for (auto _ : state) {
    benchmark::DoNotOptimize(type.serialize(&sample, &payload));
    benchmark::DoNotOptimize(type.deserialize(&payload, &sample));
  }
}
BENCHMARK(BM_SerializeNavState);

dds::ParticipantOptions options(int domain, const std::string& name) {
  dds::ParticipantOptions result;
  result.domain_id = domain;
  result.qos_file = kQos;
  result.name = name;
  return result;
}

int run_echo(int domain) {
  {
    dds::Participant participant(options(domain, "bench-echo"));
    dds::Publisher<msg::NavState> echo(participant, kEchoTopic, "event_writer");
    dds::Subscriber<msg::NavState>::Options reader_options;
    reader_options.on_sample = [&echo](const msg::NavState& sample) { echo.publish(sample); };
    dds::Subscriber<msg::NavState> input(participant, kEchoTopic + std::string("/in"),
                                         "event_reader", reader_options);
    auto& stop = dds::StopSignal::install();
    stop.wait_for(std::chrono::hours(1));
  }
  return 0;
}

// Reliable event profiles on both hops, so a lost sample cannot stall the measurement.
void BM_CrossProcessRoundTrip(benchmark::State& state) {
  const int domain = dds::domain_id_for_this_process();
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string domain_text = std::to_string(domain);
    ::execl("/proc/self/exe", "bench_dds", "--echo", domain_text.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  {
    dds::Participant participant(options(domain, "bench-main"));
    dds::Publisher<msg::NavState> out(participant, kEchoTopic + std::string("/in"), "event_writer");
    dds::Subscriber<msg::NavState> back(participant, kEchoTopic, "event_reader", {});
    const auto give_up = std::chrono::steady_clock::now() + 20s;
    while ((out.counters().matched_readers < 1 || back.counters().matched_writers < 1) &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(10ms);
    }
    if (out.counters().matched_readers < 1 || back.counters().matched_writers < 1) {
      state.SkipWithError("the echo process did not match within 20 s");
    }
    msg::NavState sample = sample_state();
    for (auto _ : state) {
      out.publish(sample);
      while (!back.take_next()) {
        if (!participant.wait_for_data(1s)) {
          state.SkipWithError("echo did not answer within 1 s");
          break;
        }
      }
    }
  }
  ::kill(child, SIGTERM);
  ::waitpid(child, nullptr, 0);
}
BENCHMARK(BM_CrossProcessRoundTrip)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--echo") return run_echo(std::atoi(argv[2]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
