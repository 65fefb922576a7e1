// usv-dds-smoke: the loopback smoke pair of the DDS layer. One process publishes nav/state
// at 10 Hz (optionally pausing), the other receives it and reports deadline misses and
// recovery, as the integration test and the set-up's first command use it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "cli/args.hpp"
#include "dds/clock.hpp"
#include "dds/domain.hpp"
#include "dds/participant.hpp"
#include "dds/publisher.hpp"
#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"

namespace {

using namespace std::chrono_literals;
using usv::dds::ReaderEvent;

struct Settings {
  std::string role;
  int domain = usv::dds::domain_id_from_env(0);
  std::string qos_file = usv::dds::default_qos_file();
  double duration_s = 5.0;
  double rate_hz = 10.0;
  double pause_at_s = -1.0;
  double pause_s = 0.5;
  double startup_timeout_s = 5.0;
  int exit_after_recovery = 0;
};

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(s * 1e9));
}

int run_publisher(const Settings& settings, usv::dds::StopSignal& stop) {
  usv::dds::Participant participant(
      {settings.domain, settings.qos_file, "usv_participant", "usv-dds-smoke-pub"});
  usv::dds::Publisher<usv::msg::NavState> writer(participant, usv::dds::topics::kNavState);
  usv::dds::WallClock clock;
  if (!writer.wait_for_readers(1, seconds(settings.startup_timeout_s), &stop)) {
    std::cout << "no reader matched within " << settings.startup_timeout_s << " s" << std::endl;
    return stop.requested() ? 0 : 3;
  }
  std::cout << "READER_MATCHED" << std::endl;
  const auto period = seconds(1.0 / settings.rate_hz);
  const auto start = std::chrono::steady_clock::now();
  auto next = start;
  bool paused = false;
  while (!stop.requested()) {
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed_s >= settings.duration_s) break;
    const bool in_pause = settings.pause_at_s >= 0.0 && elapsed_s >= settings.pause_at_s &&
                          elapsed_s < settings.pause_at_s + settings.pause_s;
    if (in_pause != paused) {
      paused = in_pause;
      std::cout << (paused ? "PAUSE" : "RESUME") << " at " << elapsed_s << " s" << std::endl;
    }
    if (!paused) {
      usv::msg::NavState state;
      state.stamp_ns(clock.now_ns());
      state.x_m(2.0 * elapsed_s);
      state.y_m(0.0);
      state.psi_rad(0.1);
      state.u_mps(2.0);
      state.position_valid(true);
      state.heading_valid(true);
      state.velocity_valid(true);
      writer.publish(state);
    }
    next += period;
    std::this_thread::sleep_until(next);
  }
  const auto counters = writer.counters();
  std::cout << "SUMMARY published=" << counters.published
            << " write_failures=" << counters.write_failures
            << " offered_deadline_missed=" << counters.deadline_missed << std::endl;
  // Give a reliable writer's last samples time to be acknowledged before teardown.
  std::this_thread::sleep_for(200ms);
  return 0;
}

int run_subscriber(const Settings& settings, usv::dds::StopSignal& stop) {
  usv::dds::Participant participant(
      {settings.domain, settings.qos_file, "usv_participant", "usv-dds-smoke-sub"});
  std::mutex print_mutex;
  std::uint64_t recoveries = 0;
  usv::dds::Subscriber<usv::msg::NavState>::Options options;
  options.startup_timeout = seconds(settings.startup_timeout_s);
  usv::dds::Subscriber<usv::msg::NavState>* reader_ptr = nullptr;
  options.on_event = [&](const ReaderEvent& event) {
    std::lock_guard<std::mutex> lock(print_mutex);
    if (event.kind == ReaderEvent::Kind::kRecovered) ++recoveries;
    const auto accepted = reader_ptr != nullptr ? reader_ptr->counters().accepted : 0;
    std::cout << "EVENT " << usv::dds::to_string(event.kind) << " total=" << event.total
              << " accepted=" << accepted << " " << event.detail << std::endl;
  };
  usv::dds::Subscriber<usv::msg::NavState> reader(participant, usv::dds::topics::kNavState,
                                                  options);
  reader_ptr = &reader;
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t accepted_at_recovery = 0;
  std::uint64_t seen_recoveries = 0;
  int exit_code = 0;
  while (!stop.requested()) {
    if (std::chrono::steady_clock::now() - start >= seconds(settings.duration_s)) break;
    participant.wait_for_data(50ms, &stop);
    reader.take_all();
    if (reader.check_startup_timeout() && !reader.ever_received()) {
      exit_code = 3;
      break;
    }
    const auto counters = reader.counters();
    std::uint64_t recoveries_now = 0;
    {
      std::lock_guard<std::mutex> lock(print_mutex);
      recoveries_now = recoveries;
    }
    if (recoveries_now > seen_recoveries) {
      seen_recoveries = recoveries_now;
      accepted_at_recovery = counters.accepted;
    }
    if (settings.exit_after_recovery > 0 && seen_recoveries > 0 &&
        counters.accepted >=
            accepted_at_recovery + static_cast<std::uint64_t>(settings.exit_after_recovery)) {
      break;
    }
  }
  const auto counters = reader.counters();
  std::lock_guard<std::mutex> lock(print_mutex);
  std::cout << "SUMMARY accepted=" << counters.accepted
            << " deadline_missed=" << counters.deadline_missed << " recovered=" << recoveries
            << " rejected=" << counters.rejected() << " stale=" << (counters.stale ? 1 : 0)
            << std::endl;
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  usv::cli::ArgParser args("usv-dds-smoke",
                           "Loopback DDS smoke pair: publishes nav/state at a fixed rate "
                           "(role pub) or receives it and reports deadline misses and "
                           "recovery (role sub).");
  args.option("--role", settings.role, "pub or sub", "ROLE", /*required=*/true);
  args.option("--domain", settings.domain, "DDS domain id (default $USV_DDS_DOMAIN or 0)", "ID");
  args.option("--qos", settings.qos_file, "Fast DDS XML QoS profile file", "FILE");
  args.option("--duration", settings.duration_s, "run time [s]", "SECONDS");
  args.option("--rate", settings.rate_hz, "pub: publishing rate [Hz]", "HZ");
  args.option("--pause-at", settings.pause_at_s,
              "pub: stop publishing this long after the first reader matched [s]; < 0: never",
              "SECONDS");
  args.option("--pause", settings.pause_s, "pub: length of the pause [s]", "SECONDS");
  args.option("--startup-timeout", settings.startup_timeout_s,
              "pub: wait this long for a reader; sub: fail if no sample within it [s]", "SECONDS");
  args.option("--exit-after-recovery", settings.exit_after_recovery,
              "sub: exit after this many samples following a recovery; 0: run --duration");
  args.epilog(
      "Output lines: EVENT <kind> total=N accepted=N ..., SUMMARY key=value ...\n"
      "Exit codes: 0 done, 2 bad arguments, 3 no peer/sample within --startup-timeout,\n"
      "1 DDS error.\n"
      "Example: usv-dds-smoke --role sub --domain 7 & usv-dds-smoke --role pub --domain 7 "
      "--pause-at 1 --pause 0.5");
  args.parse_or_exit(argc, argv);
  if (settings.role != "pub" && settings.role != "sub") {
    std::cerr << "usv-dds-smoke: --role must be pub or sub, not '" << settings.role << "'\n";
    return 2;
  }
  if (!(settings.rate_hz > 0.0) || !(settings.duration_s > 0.0)) {
    std::cerr << "usv-dds-smoke: --rate and --duration must be positive\n";
    return 2;
  }
  auto& stop = usv::dds::StopSignal::install();
  try {
    return settings.role == "pub" ? run_publisher(settings, stop) : run_subscriber(settings, stop);
  } catch (const usv::dds::DdsError& error) {
    std::cerr << "usv-dds-smoke: " << error.what() << "\n";
    return 1;
  }
}
