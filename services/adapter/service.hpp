#pragma once
// What every DDS service of the stack shares: the common command-line options, the
// participant, the stack clock (wall on the vessel, sim/clock in simulation), the stop
// signal, reader-event logging and counting, and the health report at 1 Hz.
//
//   adapter::ServiceOptions options;
//   cli::ArgParser args("usv-controller", "...");
//   adapter::add_options(args, options);
//   args.parse_or_exit(argc, argv);
//   return adapter::run_service("controller", [&] { ... return 0; });
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "adapter/stack_config.hpp"
#include "adapter/systemd_notify.hpp"
#include "cli/args.hpp"
#include "core/cpu_latency.hpp"
#include "dds/clock.hpp"
#include "dds/participant.hpp"
#include "dds/publisher.hpp"
#include "dds/sample_gate.hpp"
#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"

namespace usv::adapter {

struct ServiceOptions {
  std::string scenario;      // scenario file (config/scenarios/<name>.yaml)
  std::string preset;        // gain preset overriding the scenario's
  std::string stack_config;  // config/services/stack.yaml; empty = declared defaults
  int domain = 0;
  std::string qos;
  std::string clock = "sim";  // "sim": sim/clock; "wall": the system clock (vessel)
  bool sync = false;          // synchronous simulation: reliable control readers, waits
  double startup_timeout_s = 10.0;
  int rt_priority = 0;      // > 0: run under SCHED_FIFO at this priority (as on the vessel)
  int cpu_latency_us = -1;  // >= 0: hold a CPU wake-up latency request (core/cpu_latency.hpp)
  std::string security;     // DDS Security folder (dds/security.hpp); empty: security off
  std::string transport;    // dds::Transport by name: "profile" (or empty) or "udp"
  // Test hook, off by default (--fault-injection or USV_FAULT_INJECTION=1): SIGUSR1 holds the
  // service's compute loop until SIGUSR2, while its DDS threads (and so DDS liveliness) keep
  // running. See hold_if_trapped().
  bool fault_injection = false;
};

/// Adds --scenario, --preset, --config, --domain, --qos, --clock, --sync, --startup-timeout,
/// --rt-priority, --security, --transport, --fault-injection.
void add_options(cli::ArgParser& args, ServiceOptions& options);

/// Runs `body`, turning startup errors (bad configuration, DDS entities that cannot be
/// created) into a message on stderr naming the service and exit code 1.
int run_service(const std::string& name, const std::function<int()>& body);

class Service {
 public:
  Service(const std::string& name, const ServiceOptions& options);
  ~Service();

  const std::string& name() const { return name_; }
  const ServiceOptions& options() const { return options_; }
  const StackConfig& config() const { return config_; }
  dds::Participant& participant() { return *participant_; }
  dds::Clock& clock() { return *clock_; }
  const dds::StopSignal& stop() const { return stop_; }
  bool sync() const { return options_.sync; }

  /// Reader options for a control topic: the sync-mode reliable profile when --sync, the
  /// startup timeout, the event logger, and the stamp checks (future and age, input_gate)
  /// against the service's clock.
  template <class T>
  typename dds::Subscriber<T>::Options control_reader_options() {
    typename dds::Subscriber<T>::Options o;
    if (options_.sync) o.profile = "control_reader_sync";
    o.startup_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(options_.startup_timeout_s));
    o.on_event = event_logger();
    o.gate = control_gate_limits();
    o.now = [this] { return stack_now(); };
    return o;
  }
  /// Reader options for an event topic: the event logger and the future-stamp check (no age
  /// check: transient-local hands late joiners old events by design).
  template <class T>
  typename dds::Subscriber<T>::Options event_reader_options() {
    typename dds::Subscriber<T>::Options o;
    o.on_event = event_logger();
    o.gate = event_gate_limits();
    o.now = [this] { return stack_now(); };
    return o;
  }
  /// Logs deadline misses, rejections, startup timeouts, recoveries and liveliness changes,
  /// and counts them for health (rejections by kind: the rej_* counters).
  dds::ReaderEventCallback event_logger();
  /// The clock for the stamp checks: nullopt while a simulated clock has not started; the
  /// tolerance scale is the simulated clock's time warp (at least 1).
  std::optional<dds::SampleGate::Now> stack_now() const;
  dds::SampleGate::Limits control_gate_limits() const;
  dds::SampleGate::Limits event_gate_limits() const;

  /// One line on stdout, prefixed with the service name and the stack time.
  void log(const std::string& text);

  /// How long to wait for the matching input of a tick: sync.input_wait_s (wall) in sync
  /// mode, where every sample arrives (reliable readers); otherwise async_input_wait_s of stack
  /// time (wall time scaled by the time warp), since a lost sample never comes.
  std::chrono::nanoseconds input_wait() const;

  /// Fault-injection hook (the "heartbeat trap" of the fault tests): when fault injection is
  /// enabled and SIGUSR1 has arrived, blocks the calling thread - the service's main loop -
  /// until SIGUSR2 (or a stop), and meanwhile the subscribe() handlers compute nothing. The
  /// DDS threads keep running, so the service's writers stay alive for DDS liveliness while
  /// it publishes nothing. Call it at the top of the main loop and wherever that loop waits.
  /// No effect when disabled.
  void hold_if_trapped();

  /// Computing on arrival. Outside sync mode a service computes on the DDS listener thread
  /// that delivers the input completing a tick, so each hop of the control chain costs one
  /// thread wake, not two (the listener's, then the compute loop's). The handlers of
  /// subscribe() readers and the service's main loop take turns under compute_lock(): the main loop
  /// takes it once per pass, so a computation that hangs holds up tick() too, and with it the
  /// systemd watchdog pings. In sync mode the main loop does all computing: its waits for
  /// acknowledgements and plans would block the listener thread that delivers them.
  std::unique_lock<std::mutex> compute_lock() {
    return std::unique_lock<std::mutex>(compute_mutex_);
  }
  /// False in sync mode and while the fault-injection trap holds the main loop (then the
  /// handlers only store, and the main loop, once released, computes what is left).
  bool computes_on_arrival() const;
  /// The top of each pass of a main loop: the fault-injection hold, a wait for work (within
  /// 2 ms when inputs wait for their partner, which may time out; else within `idle`), then
  /// compute_lock() for the pass and, in sync mode, the samples of the subscribe() readers
  /// taken into their store functions.
  std::unique_lock<std::mutex> next_pass(
      bool inputs_waiting, std::chrono::milliseconds idle = std::chrono::milliseconds(50));
  /// A reader whose samples go to `store` and then to `compute` (which returns whether inputs
  /// are still waiting, for their partner or a timeout), both called under compute_lock().
  /// Outside sync mode on the DDS listener thread as each sample arrives (compute() only if
  /// computes_on_arrival()); the main loop is woken when something is left waiting. In sync
  /// mode the reader is polled as before: next_pass() takes its samples into `store`, and the
  /// main loop computes. The reader must not outlive the service (declare it after).
  template <class T>
  std::unique_ptr<dds::Subscriber<T>> subscribe(const dds::TopicSpec<T>& topic,
                                                typename dds::Subscriber<T>::Options options,
                                                typename dds::Subscriber<T>::SampleCallback store,
                                                std::function<bool()> compute) {
    if (options_.sync) {
      auto reader = std::make_unique<dds::Subscriber<T>>(*participant_, topic, std::move(options));
      dds::Subscriber<T>* polled = reader.get();
      sync_pollers_.push_back([polled, store = std::move(store)] {
        for (const T& sample : polled->take_all()) store(sample);
      });
      return reader;
    }
    options.on_sample = [this, store = std::move(store),
                         compute = std::move(compute)](const T& sample) {
      bool main_loop_has_work = true;
      {
        std::lock_guard<std::mutex> lock(compute_mutex_);
        store(sample);
        if (computes_on_arrival()) main_loop_has_work = compute();
      }
      if (main_loop_has_work) participant_->notify_data();
    };
    return std::make_unique<dds::Subscriber<T>>(*participant_, topic, std::move(options));
  }

  /// Health state and counters; published by tick() at health_period_s (wall time).
  void set_health(msg::HealthLevel level, const std::string& text);
  void set_counter(const std::string& name, std::uint64_t value);
  /// Publishes the health report when due; call from the main loop (under compute_lock()),
  /// and only from it: under systemd (systemd_notify.hpp) its first call says READY=1 and
  /// every call may ping the watchdog, so a loop that hangs, a computation that hangs holding
  /// the compute lock, or the fault-injection trap stops the pings and systemd restarts the
  /// service.
  void tick();
  /// Publishes the health report now.
  void publish_health();

  std::uint64_t deadline_misses() const { return deadline_misses_.load(); }
  std::uint64_t rejected_samples() const { return rejected_.load(); }
  std::uint64_t rejected_of(dds::RejectKind kind) const {
    return rejected_by_[static_cast<std::size_t>(kind)].load();
  }

 private:
  std::string name_;
  ServiceOptions options_;
  StackConfig config_;
  std::unique_ptr<core::CpuLatencyRequest> cpu_latency_;  // held for the process's life
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Clock> clock_;
  const dds::SimulatedClock* simulated_clock_ = nullptr;  // clock_ when it is simulated
  const dds::StopSignal& stop_;
  std::unique_ptr<dds::Publisher<msg::Health>> health_writer_;
  SystemdNotifier systemd_;  // disabled outside systemd (no $NOTIFY_SOCKET)
  bool systemd_ready_sent_ = false;
  std::string systemd_error_;  // the last notification error logged (logged once each)
  std::mutex health_mutex_;
  msg::HealthLevel level_ = msg::HEALTH_STARTING;
  std::string health_text_ = "starting";
  std::map<std::string, std::uint64_t> counters_;
  std::chrono::steady_clock::time_point next_health_;
  std::atomic<std::uint64_t> deadline_misses_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::array<std::atomic<std::uint64_t>, dds::kRejectKinds> rejected_by_{};
  std::mutex log_mutex_;
  std::mutex compute_mutex_;                         // see compute_lock()
  std::vector<std::function<void()>> sync_pollers_;  // subscribe() readers in sync mode
};

/// Blocks (polling `take`) until `ready()` holds, `timeout` passes or a stop is requested.
/// For the inputs of one tick that travel on different topics.
bool wait_until(Service& service, const std::function<bool()>& ready,
                std::chrono::nanoseconds timeout);

std::chrono::nanoseconds seconds(double s);

}  // namespace usv::adapter
