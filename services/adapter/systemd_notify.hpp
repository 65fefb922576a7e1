#pragma once
// SystemdNotifier: the service side of systemd's notification protocol (sd_notify(3)),
// written directly - one datagram of "KEY=VALUE" lines to the AF_UNIX socket named by
// $NOTIFY_SOCKET - so that the stack needs no libsystemd.
//
// The units in deploy/systemd are Type=notify with WatchdogSec=: a service says READY=1 when
// its compute loop runs, then WATCHDOG=1 from that loop (Service::tick()); when the loop
// hangs - a deadlock, or the fault-injection trap (SIGUSR1) - the pings stop, systemd kills
// the process with SIGABRT after WatchdogSec and Restart=on-failure starts it again.
//
// Outside systemd (no $NOTIFY_SOCKET: usv-stack, tests, a shell) every call does nothing.
// Sending never blocks (MSG_DONTWAIT) and never raises SIGPIPE (MSG_NOSIGNAL); a failure is
// reported by the return value and last_error(), never thrown: the control loop must not
// stop because systemd is busy.
#include <chrono>
#include <string>

namespace usv::adapter {

class SystemdNotifier {
 public:
  using Clock = std::chrono::steady_clock;

  /// Disabled: every call does nothing.
  SystemdNotifier() = default;
  /// `socket_path`: a filesystem path or "@name" (Linux abstract namespace); empty disables.
  /// `watchdog_timeout`: systemd's WatchdogSec; zero: no watchdog pings.
  SystemdNotifier(std::string socket_path, std::chrono::microseconds watchdog_timeout);

  /// From the environment systemd gives a service: NOTIFY_SOCKET (unset or empty: disabled),
  /// WATCHDOG_USEC (the timeout) and WATCHDOG_PID (pings only when it is this process: a
  /// child that inherited the variables must not ping for its parent).
  static SystemdNotifier from_environment();

  bool enabled() const { return !socket_path_.empty(); }
  const std::string& socket_path() const { return socket_path_; }
  std::chrono::microseconds watchdog_timeout() const { return watchdog_timeout_; }
  /// Pings are sent at a quarter of the timeout: one late loop iteration is no restart.
  std::chrono::microseconds watchdog_interval() const { return watchdog_timeout_ / 4; }

  /// READY=1 (with STATUS=`status` when not empty).
  bool ready(const std::string& status = "");
  /// STOPPING=1: a clean stop has begun (systemd does not count it as a hang).
  bool stopping();
  /// WATCHDOG=1 when the watchdog is on and watchdog_interval() has passed since the last
  /// ping (or none was sent yet); `now` is monotonic. Returns whether a ping was sent.
  bool keep_alive(Clock::time_point now);

  /// Sends one notification datagram (lines "KEY=VALUE"). False when disabled or on error.
  bool send(const std::string& state);
  /// What went wrong with the last send that failed ("" if none did).
  const std::string& last_error() const { return last_error_; }

 private:
  std::string socket_path_;
  std::chrono::microseconds watchdog_timeout_{0};
  bool pinged_ = false;
  Clock::time_point last_ping_{};
  std::string last_error_;
};

}  // namespace usv::adapter
