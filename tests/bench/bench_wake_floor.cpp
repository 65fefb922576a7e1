// The machine's floor under the chain latency (bench_chain_latency): a token passed through as
// many cross-process wake-ups as the path from a sim/nav_raw publication to the jets' reader
// (six: nav_ingest, auv_tracker, guidance, controller, jet_gateway, the jets' reader), with no
// DDS and no computation. Each relay is a process blocked in read() on a pipe, woken when the
// process before it writes; the last hop is a reader thread in this process, as the probe's
// DDS reader is in bench_chain_latency. Paced and prioritised as that bench, so the two
// figures compare: what the chain adds above this floor is the price of DDS and of the
// services' work; the floor itself is the scheduler and, on a virtual machine, the host waking
// halted virtual CPUs.
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cli/args.hpp"
#include "core/cpu_latency.hpp"
#include "core/statistics.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct FloorOptions {
  double rate_hz = 200.0;
  int loops = 36000;
  int warmup = 200;
  int hops = 6;
  int rt_priority = 0;
  int cpu_latency_us = -1;  // >= 0: hold a CPU wake-up latency request for the run
};

bool read_token(int fd, std::uint64_t& token) {
  auto* bytes = reinterpret_cast<char*>(&token);
  std::size_t got = 0;
  while (got < sizeof token) {
    const ssize_t n = read(fd, bytes + got, sizeof token - got);
    if (n > 0) {
      got += static_cast<std::size_t>(n);
    } else if (n == 0 || errno != EINTR) {
      return false;  // end of the chain: the writer closed
    }
  }
  return true;
}

bool write_token(int fd, std::uint64_t token) {
  // 8 bytes into a pipe are written whole (PIPE_BUF >= 512).
  ssize_t n = 0;
  do {
    n = write(fd, &token, sizeof token);
  } while (n < 0 && errno == EINTR);
  return n == static_cast<ssize_t>(sizeof token);
}

int run(const FloorOptions& o) {
  std::unique_ptr<usv::core::CpuLatencyRequest> cpu_latency;
  if (o.cpu_latency_us >= 0) {
    try {
      cpu_latency = std::make_unique<usv::core::CpuLatencyRequest>(o.cpu_latency_us);
    } catch (const std::runtime_error& error) {
      std::cerr << "bench_wake_floor: " << error.what() << "\n";
      return 2;
    }
    std::cerr << "bench_wake_floor: holding CPU wake-up latency <= " << o.cpu_latency_us << " us\n";
  }
  if (o.rt_priority > 0) {
    // Before the relays are forked, so that they inherit it, as the services get theirs.
    sched_param param{};
    param.sched_priority = std::min(o.rt_priority, 99);
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
      std::cerr << "bench_wake_floor: warning: cannot use SCHED_FIFO: normal priority\n";
  }
  // pipes[i] carries the token into hop i + 1: this process writes pipes[0], relay i reads
  // pipes[i - 1] and writes pipes[i], the reader thread reads pipes[hops - 1].
  std::vector<std::array<int, 2>> pipes(static_cast<std::size_t>(o.hops));
  for (auto& p : pipes) {
    if (pipe(p.data()) != 0) {
      std::perror("bench_wake_floor: pipe");
      return 1;
    }
  }
  std::vector<pid_t> relays;
  for (int i = 1; i < o.hops; ++i) {
    const pid_t pid = fork();
    if (pid < 0) {
      std::perror("bench_wake_floor: fork");
      return 1;
    }
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int in = pipes[static_cast<std::size_t>(i - 1)][0];
      const int out = pipes[static_cast<std::size_t>(i)][1];
      for (const auto& p : pipes) {
        if (p[0] != in) close(p[0]);
        if (p[1] != out) close(p[1]);
      }
      std::uint64_t token = 0;
      while (read_token(in, token) && write_token(out, token)) {
      }
      _exit(0);
    }
    relays.push_back(pid);
  }
  const int first = pipes.front()[1];
  const int last = pipes.back()[0];
  for (const auto& p : pipes) {
    if (p[1] != first) close(p[1]);
    if (p[0] != last) close(p[0]);
  }

  const int total = o.warmup + o.loops;
  std::vector<Clock::time_point> sent(static_cast<std::size_t>(total));
  std::vector<Clock::time_point> arrived(static_cast<std::size_t>(total));
  std::vector<bool> seen(static_cast<std::size_t>(total), false);
  std::thread reader([&] {
    std::uint64_t token = 0;
    while (read_token(last, token)) {
      if (token < seen.size()) {
        arrived[token] = Clock::now();
        seen[token] = true;
      }
    }
  });
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
  auto next = Clock::now() + std::chrono::milliseconds(100);
  std::this_thread::sleep_until(next);
  for (int k = 0; k < total; ++k) {
    sent[static_cast<std::size_t>(k)] = Clock::now();
    if (!write_token(first, static_cast<std::uint64_t>(k))) break;
    if (k % 2000 == 0 && k > 0) std::fprintf(stderr, "[wake floor] %d / %d loops\n", k, total);
    next += period;
    std::this_thread::sleep_until(next);
  }
  close(first);  // the relays see the end one after the other, then the reader
  reader.join();
  close(last);
  for (pid_t pid : relays) waitpid(pid, nullptr, 0);

  std::vector<double> latency_ms;
  int lost = 0;
  for (int k = o.warmup; k < total; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!seen[i]) {
      ++lost;
      continue;
    }
    latency_ms.push_back(std::chrono::duration<double, std::milli>(arrived[i] - sent[i]).count());
  }
  std::sort(latency_ms.begin(), latency_ms.end());
  std::printf("cross-process wake floor, %d hops, %d loops at %g Hz\n", o.hops, o.loops, o.rate_hz);
  std::printf("loops_measured=%zu lost=%d p50_ms=%.3f p99_ms=%.3f p999_ms=%.3f max_ms=%.3f\n",
              latency_ms.size(), lost, usv::core::quantile_of_sorted(latency_ms, 0.50),
              usv::core::quantile_of_sorted(latency_ms, 0.99),
              usv::core::quantile_of_sorted(latency_ms, 0.999),
              latency_ms.empty() ? 0.0 : latency_ms.back());
  return latency_ms.empty() || lost > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  FloorOptions o;
  usv::cli::ArgParser args(
      "bench_wake_floor",
      "Passes a token through --hops cross-process wake-ups (pipes between forked relay "
      "processes, no DDS, no computation) at --rate per second and prints the time from "
      "sending to arrival: p50/p99/p99.9/max. The floor under bench_chain_latency's figures "
      "on this machine.");
  args.option("--rate", o.rate_hz, "tokens per wall second (as bench_chain_latency's --rate)",
              "HZ");
  args.option("--loops", o.loops, "measured loops", "N");
  args.option("--warmup", o.warmup, "loops before measuring", "N");
  args.option("--hops", o.hops, "wake-ups per loop (6: the chain's, to the jets' reader)", "N");
  args.option("--rt-priority", o.rt_priority,
              "run every hop under SCHED_FIFO at this priority; 0: normal", "N");
  args.option("--cpu-latency-us", o.cpu_latency_us,
              "hold the machine's CPU wake-up latency at most this many microseconds for the run "
              "(/dev/cpu_dma_latency, as cyclictest does; it is system-wide, so it covers every "
              "hop); -1: leave it to the kernel",
              "US");
  args.parse_or_exit(argc, argv);
  if (!(o.rate_hz > 0.0) || o.rate_hz > 2000.0 || o.loops < 1 || o.warmup < 0 || o.hops < 1 ||
      o.hops > 64) {
    std::cerr << "bench_wake_floor: --rate in (0, 2000], --loops >= 1, --warmup >= 0, --hops in "
                 "[1, 64]\n";
    return 2;
  }
  return run(o);
}
