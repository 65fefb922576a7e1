#pragma once
// A watchdog for a test that has been seen to hang, rarely and never under a debugger: if it
// is still alive after `limit`, it prints the stage the test last reached and the stacks of all
// the process's threads (gdb in batch mode, when it is installed), then aborts, so that the
// ctest log shows where it stopped instead of ctest's bare timeout. Set the limit below the
// test's ctest TIMEOUT.
//
//   test::HangWatchdog watchdog(std::chrono::seconds(150));
//   watchdog.stage("participants created");
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

namespace usv::test {

class HangWatchdog {
 public:
  explicit HangWatchdog(std::chrono::seconds limit) : start_(std::chrono::steady_clock::now()) {
    thread_ = std::thread([this, limit] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (done_cv_.wait_for(lock, limit, [this] { return done_; })) return;
      std::fprintf(stderr, "HANG: still running after %lld s; last stage reached: %s\n",
                   static_cast<long long>(limit.count()), stage_.c_str());
      const std::string command = "command -v gdb >/dev/null 2>&1 && gdb -p " +
                                  std::to_string(::getpid()) +
                                  " -batch -nx -ex 'thread apply all bt' 1>&2 2>/dev/null";
      if (std::system(command.c_str()) != 0) std::fprintf(stderr, "HANG: no stacks (gdb)\n");
      std::fflush(stderr);
      std::abort();
    });
  }
  ~HangWatchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    done_cv_.notify_all();
    thread_.join();
  }
  HangWatchdog(const HangWatchdog&) = delete;
  HangWatchdog& operator=(const HangWatchdog&) = delete;

  /// Records (and prints, flushed) the stage the test has reached.
  void stage(const std::string& what) {
    const double at_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::printf("%.1f s: %s\n", at_s, what.c_str());
    std::fflush(stdout);
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = what;
  }

 private:
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
  std::string stage_ = "(none yet)";
  std::thread thread_;
};

}  // namespace usv::test
