#pragma once
// Watches the machine, not the stack: a thread under SCHED_FIFO above the stack's priority
// that sleeps a short period at a time and notes every wake-up later than a threshold. When such a
// thread is held up, no process of the stack can have run either (the kernel or the host
// stopped the machine), so a real-time test can tell a deadline miss caused by the stack from
// one caused by a machine stall, and still fail on the first kind.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace usv::test {

class StallProbe {
 public:
  struct Stall {
    std::uint64_t woke_wall_ns = 0;  // system clock when the probe ran again
    double late_s = 0.0;             // how much later than its sleep asked
  };

  StallProbe(int rt_priority, std::chrono::microseconds threshold,
             std::chrono::microseconds period = std::chrono::milliseconds(10))
      : threshold_(threshold),
        period_(period),
        thread_([this, rt_priority] { run(rt_priority); }) {}
  ~StallProbe() { stop(); }
  StallProbe(const StallProbe&) = delete;
  StallProbe& operator=(const StallProbe&) = delete;

  /// Stops the probe; the stalls it saw, oldest first.
  std::vector<Stall> stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    return stalls_;
  }
  /// Whether the probe got its real-time priority (without it, it proves nothing).
  bool realtime() const { return realtime_.load(); }

 private:
  void run(int rt_priority) {
    sched_param param{};
    param.sched_priority = rt_priority;
    realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
    auto next = std::chrono::steady_clock::now() + period_;
    while (running_) {
      std::this_thread::sleep_until(next);
      const auto now = std::chrono::steady_clock::now();
      const auto late = now - next;
      if (late > threshold_) {
        std::lock_guard<std::mutex> lock(mutex_);
        stalls_.push_back(Stall{
            static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                           std::chrono::system_clock::now().time_since_epoch())
                                           .count()),
            std::chrono::duration<double>(late).count()});
      }
      next = now + period_;
    }
  }

  const std::chrono::microseconds threshold_;
  const std::chrono::microseconds period_;
  std::atomic<bool> running_{true};
  std::atomic<bool> realtime_{false};
  std::mutex mutex_;
  std::vector<Stall> stalls_;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace usv::test
