#include "adapter/service.hpp"

#include <sched.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <thread>

#include "dds/domain.hpp"
#include "dds/error.hpp"
#include "dds/security.hpp"

namespace usv::adapter {

namespace {
// Set by SIGUSR1, cleared by SIGUSR2 (async-signal-safe: a lock-free atomic store only).
std::atomic<bool> g_compute_trapped{false};
extern "C" void set_compute_trap(int signal_number) {
  g_compute_trapped.store(signal_number == SIGUSR1);
}
bool fault_injection_from_env() {
  const char* value = std::getenv("USV_FAULT_INJECTION");
  return value != nullptr && std::string(value) == "1";
}
}  // namespace

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

void add_options(cli::ArgParser& args, ServiceOptions& o) {
  o.domain = dds::domain_id_from_env(0);
  o.qos = dds::default_qos_file();
  o.stack_config = default_stack_config_file();
  o.security = dds::default_security_dir();
  args.option("--scenario", o.scenario, "scenario file (config/scenarios/<name>.yaml)", "FILE",
              /*required=*/true);
  args.option("--preset", o.preset, "gain preset name overriding the scenario's", "NAME");
  args.option(
      "--config", o.stack_config,
      "service parameters (default $USV_STACK_CONFIG or the tree's config/services/stack.yaml)",
      "FILE");
  args.option("--domain", o.domain, "DDS domain id (default $USV_DDS_DOMAIN or 0)", "ID");
  args.option("--qos", o.qos, "Fast DDS XML QoS profiles (default $USV_QOS_FILE or the tree's)",
              "FILE");
  args.option("--clock", o.clock, "stack clock: sim (sim/clock) or wall (system clock)", "KIND");
  args.flag("--sync", o.sync,
            "synchronous simulation: reliable control readers, wait for the inputs of a tick");
  args.option("--rt-priority", o.rt_priority,
              "run under SCHED_FIFO at this priority (1..99; threads inherit it); 0: normal", "N");
  args.option("--cpu-latency-us", o.cpu_latency_us,
              "hold the machine's CPU wake-up latency at most this many microseconds while the "
              "service runs (Linux PM QoS, /dev/cpu_dma_latency; one service holding it is "
              "enough); -1: leave it to the kernel",
              "US");
  args.option("--startup-timeout", o.startup_timeout_s,
              "report an input that sends nothing for this long after startup [s]", "SECONDS");
  args.option("--security", o.security,
              "DDS Security folder (make-test-pki.sh layout): authenticate as this service, "
              "apply its permissions, encrypt (default $USV_SECURITY_DIR; empty: off)",
              "DIR");
  if (const char* transport = std::getenv("USV_DDS_TRANSPORT")) o.transport = transport;
  args.option("--transport", o.transport,
              "DDS transports: profile (the QoS profile's: shared memory and UDP on loopback) or "
              "udp (UDP on loopback only, no shared memory: what a restarted service needs, see "
              "dds/participant.hpp; the systemd units use it); default $USV_DDS_TRANSPORT or "
              "profile",
              "KIND");
  o.fault_injection = fault_injection_from_env();
  args.flag("--fault-injection", o.fault_injection,
            "tests only (also USV_FAULT_INJECTION=1): SIGUSR1 holds the compute loop until "
            "SIGUSR2 while the DDS threads keep running");
}

int run_service(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const config::ConfigError& e) {
    std::cerr << name << ": configuration error: " << e.what() << std::endl;
  } catch (const dds::DdsError& e) {
    std::cerr << name << ": DDS error: " << e.what() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << name << ": cannot start: " << e.what() << std::endl;
  }
  return 1;
}

Service::Service(const std::string& name, const ServiceOptions& options)
    : name_(name),
      options_(options),
      config_(load_stack_config(options.scenario, options.preset, options.stack_config)),
      stop_(dds::StopSignal::install()) {
  if (options_.clock != "sim" && options_.clock != "wall") {
    throw config::ConfigError("--clock must be sim or wall, not '" + options_.clock + "'");
  }
  if (options_.domain < 0 || options_.domain > dds::kMaxDomainId) {
    throw config::ConfigError("--domain " + std::to_string(options_.domain) + " out of 0.." +
                              std::to_string(dds::kMaxDomainId));
  }
  dds::Transport transport = dds::Transport::kProfile;
  try {
    transport = dds::parse_transport(options_.transport, "--transport (or $USV_DDS_TRANSPORT)");
  } catch (const dds::DdsError& error) {
    throw config::ConfigError(error.what());
  }
  if (options_.rt_priority > 0) {
    // Before the participant exists, so that its threads inherit the policy.
    sched_param param{};
    param.sched_priority = std::min(options_.rt_priority, 99);
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      std::cerr << name_ << ": warning: cannot use SCHED_FIFO priority " << param.sched_priority
                << " (" << std::strerror(errno) << "): running at normal priority" << std::endl;
    }
  }
  if (options_.cpu_latency_us >= 0) {
    try {
      cpu_latency_ = std::make_unique<core::CpuLatencyRequest>(options_.cpu_latency_us);
      std::cerr << name_ << ": holding CPU wake-up latency <= " << options_.cpu_latency_us << " us"
                << std::endl;
    } catch (const std::runtime_error& error) {
      // As with SCHED_FIFO: the service runs, only its wake-ups are slower.
      std::cerr << name_ << ": warning: " << error.what()
                << ": running without a CPU latency request" << std::endl;
    }
  } else if (options_.cpu_latency_us < -1) {
    throw config::ConfigError("--cpu-latency-us " + std::to_string(options_.cpu_latency_us) +
                              ": must be -1 (off) or >= 0");
  }
  if (options_.fault_injection) {
    struct sigaction action {};
    action.sa_handler = &set_compute_trap;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(SIGUSR1, &action, nullptr);
    ::sigaction(SIGUSR2, &action, nullptr);
    std::cerr << name_
              << ": fault injection enabled (SIGUSR1 holds the compute loop, SIGUSR2 "
                 "releases it)"
              << std::endl;
  }
  participant_ = std::make_unique<dds::Participant>(
      dds::ParticipantOptions{options_.domain, options_.qos, "usv_participant", name_,
                              dds::SecurityOptions{options_.security, name_}, transport});
  participant_->require_reader_profile("control_reader_sync");
  if (options_.clock == "sim") {
    // The clock's own reader: seq checks and a far-future check against the clock itself,
    // its rejections counted with the service's.
    dds::SampleGate::Limits clock_limits = event_gate_limits();
    auto clock = std::make_unique<dds::SimulatedClock>(*participant_, event_logger(), clock_limits);
    simulated_clock_ = clock.get();
    clock_ = std::move(clock);
  } else {
    clock_ = std::make_unique<dds::WallClock>();
  }
  health_writer_ =
      std::make_unique<dds::Publisher<msg::Health>>(*participant_, dds::topics::kHealth);
  next_health_ = std::chrono::steady_clock::now();
  systemd_ = SystemdNotifier::from_environment();
  if (systemd_.enabled()) {
    std::cerr << name_ << ": systemd notifications to " << systemd_.socket_path()
              << (systemd_.watchdog_timeout().count() > 0
                      ? ", watchdog " + std::to_string(systemd_.watchdog_timeout().count() / 1000) +
                            " ms (pinged from the compute loop)"
                      : std::string(", no watchdog"))
              << std::endl;
  }
}

Service::~Service() {
  systemd_.stopping();
  set_health(msg::HEALTH_STOPPING, "stopping");
  publish_health();
  // Give the reliable health sample a moment to reach the recorder.
  if (health_writer_) {
    health_writer_->native()->wait_for_acknowledgments(
        eprosima::fastrtps::Duration_t(0, 200000000));
  }
  health_writer_.reset();
  clock_.reset();
  participant_.reset();
}

dds::ReaderEventCallback Service::event_logger() {
  return [this](const dds::ReaderEvent& event) {
    using Kind = dds::ReaderEvent::Kind;
    if (event.kind == Kind::kDeadlineMissed) ++deadline_misses_;
    if (event.kind == Kind::kRejected) {
      ++rejected_;
      ++rejected_by_[static_cast<std::size_t>(event.reject_kind)];
    }
    if (event.kind == Kind::kLivelinessGained) return;  // routine at startup
    log(std::string(dds::to_string(event.kind)) + " on " + event.topic + " (total " +
        std::to_string(event.total) + ")" + (event.detail.empty() ? "" : ": " + event.detail));
  };
}

std::optional<dds::SampleGate::Now> Service::stack_now() const {
  if (!clock_) return std::nullopt;
  if (simulated_clock_ != nullptr) {
    if (!simulated_clock_->started()) return std::nullopt;
    return dds::SampleGate::Now{simulated_clock_->now_ns(), simulated_clock_->time_warp()};
  }
  return dds::SampleGate::Now{clock_->now_ns(), 1.0};
}

dds::SampleGate::Limits Service::control_gate_limits() const {
  return {core::from_seconds(config_.stack.input_gate.max_future_s),
          core::from_seconds(config_.stack.input_gate.max_age_s), true};
}

dds::SampleGate::Limits Service::event_gate_limits() const {
  return {core::from_seconds(config_.stack.input_gate.max_future_s), 0, true};
}

void Service::log(const std::string& text) {
  std::lock_guard<std::mutex> lock(log_mutex_);
  char stamp[48];
  std::snprintf(stamp, sizeof(stamp), "%.1f", core::to_seconds(clock_ ? clock_->now_ns() : 0));
  std::cout << "[" << name_ << " t=" << stamp << "] " << text << std::endl;
}

std::chrono::nanoseconds Service::input_wait() const {
  if (options_.sync) return seconds(config_.stack.sync.input_wait_s);
  double warp = 1.0;
  if (const auto* simulated = dynamic_cast<const dds::SimulatedClock*>(clock_.get())) {
    if (simulated->time_warp() > 0.0) warp = simulated->time_warp();
  }
  return seconds(config_.stack.async_input_wait_s / warp);
}

void Service::hold_if_trapped() {
  if (!options_.fault_injection || !g_compute_trapped.load()) return;
  log("FAULT INJECTION: compute loop held (SIGUSR1) until SIGUSR2; DDS threads keep running");
  const auto held_since = std::chrono::steady_clock::now();
  while (g_compute_trapped.load() && !stop_.requested()) {
    stop_.wait_for(std::chrono::milliseconds(2));
  }
  const double held_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - held_since).count();
  log("FAULT INJECTION: compute loop released after " + std::to_string(held_s) + " s wall");
}

bool Service::computes_on_arrival() const {
  return !options_.sync && !(options_.fault_injection && g_compute_trapped.load());
}

std::unique_lock<std::mutex> Service::next_pass(bool inputs_waiting,
                                                std::chrono::milliseconds idle) {
  hold_if_trapped();
  participant_->wait_for_data(inputs_waiting ? std::chrono::milliseconds(2) : idle, &stop_);
  std::unique_lock<std::mutex> lock = compute_lock();
  for (const auto& poll : sync_pollers_) poll();
  return lock;
}

void Service::set_health(msg::HealthLevel level, const std::string& text) {
  std::lock_guard<std::mutex> lock(health_mutex_);
  level_ = level;
  health_text_ = text;
}

void Service::set_counter(const std::string& name, std::uint64_t value) {
  std::lock_guard<std::mutex> lock(health_mutex_);
  counters_[name] = value;
}

void Service::tick() {
  const auto now = std::chrono::steady_clock::now();
  if (systemd_.enabled()) {
    if (!systemd_ready_sent_) {
      systemd_ready_sent_ = true;
      if (systemd_.ready(name_ + ": compute loop running")) log("systemd: READY=1");
    }
    systemd_.keep_alive(now);
    if (systemd_.last_error() != systemd_error_) {
      systemd_error_ = systemd_.last_error();
      log("systemd notification failed: " + systemd_error_);
    }
  }
  if (now < next_health_) return;
  next_health_ = now + seconds(config_.stack.health_period_s);
  publish_health();
}

void Service::publish_health() {
  msg::Health h;
  {
    std::lock_guard<std::mutex> lock(health_mutex_);
    h.stamp_ns(clock_ ? clock_->now_ns() : 0);
    h.service(name_);
    h.level(level_);
    h.deadline_misses(deadline_misses_.load());
    h.rejected_samples(rejected_.load());
    std::map<std::string, std::uint64_t> counters = counters_;
    for (std::size_t kind = 0; kind < dds::kRejectKinds; ++kind) {
      counters[dds::to_string(static_cast<dds::RejectKind>(kind))] = rejected_by_[kind].load();
    }
    for (const auto& [name, value] : counters) {
      if (h.counters().size() >= 16) break;
      msg::HealthCounter c;
      c.name(name.substr(0, 32));
      c.value(value);
      h.counters().push_back(c);
    }
    h.text(health_text_.substr(0, 256));
  }
  if (health_writer_) health_writer_->publish(h);
}

bool wait_until(Service& service, const std::function<bool()>& ready,
                std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!ready()) {
    service.hold_if_trapped();
    if (service.stop().requested() || std::chrono::steady_clock::now() >= deadline) return false;
    service.participant().wait_for_data(std::chrono::milliseconds(2), &service.stop());
  }
  return true;
}

}  // namespace usv::adapter
