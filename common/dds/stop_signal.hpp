#pragma once
// Clean stop on SIGINT and SIGTERM. The handler only stores to a lock-free atomic flag and
// writes one byte to a pipe (both async-signal-safe); the main loop polls requested() or
// blocks in wait_for(), which returns as soon as the byte arrives.
//
//   auto& stop = dds::StopSignal::install();
//   while (!stop.requested()) { participant.wait_for_data(100ms, &stop); ... }
#include <atomic>
#include <chrono>

namespace usv::dds {

class StopSignal {
 public:
  /// Installs the SIGINT/SIGTERM handlers (once per process) and returns the process's stop
  /// signal.
  static StopSignal& install();

  /// True once SIGINT or SIGTERM arrived or request() was called.
  bool requested() const { return requested_.load(); }
  /// Requests a stop from code (same effect as a signal).
  void request();
  /// Blocks until a stop is requested or `timeout` passes; returns requested().
  bool wait_for(std::chrono::nanoseconds timeout) const;
  /// The signal number that requested the stop, 0 if none or requested from code.
  int signal_number() const { return signal_number_.load(); }

  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

 private:
  StopSignal();
  static void handle(int signal_number);

  std::atomic<bool> requested_{false};
  std::atomic<int> signal_number_{0};
  int pipe_read_ = -1;
  int pipe_write_ = -1;
  static_assert(std::atomic<bool>::is_always_lock_free, "signal handler needs lock-free flag");
  static_assert(std::atomic<int>::is_always_lock_free, "signal handler needs lock-free int");
};

}  // namespace usv::dds
