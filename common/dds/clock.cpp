#include "dds/clock.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"

namespace usv::dds {

core::TimeNs WallClock::now_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool WallClock::sleep_until(core::TimeNs t_ns, std::chrono::nanoseconds wall_timeout,
                            const StopSignal* stop) {
  const auto give_up = std::chrono::steady_clock::now() + wall_timeout;
  constexpr std::chrono::milliseconds kSlice{20};
  while (true) {
    const core::TimeNs left_ns = t_ns - now_ns();
    if (left_ns <= 0) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= give_up) return false;
    auto nap = std::min<std::chrono::nanoseconds>(std::chrono::nanoseconds(left_ns), give_up - now);
    if (stop != nullptr) {
      if (stop->wait_for(std::min<std::chrono::nanoseconds>(nap, kSlice))) return false;
    } else {
      std::this_thread::sleep_for(nap);
    }
  }
}

SimulatedTime::Step SimulatedTime::advance(core::TimeNs t_ns, double time_warp) {
  if (started_) {
    time_warp_ = time_warp;
    if (t_ns < now_ns_) return Step::kBackward;
    now_ns_ = t_ns;
    return Step::kAdvanced;
  }
  // The window stretched by the warp, as SampleGate's future limit; in long double so that
  // stamps anywhere in int64 cannot overflow the difference.
  const double scale = std::isfinite(time_warp) ? std::max(1.0, time_warp) : 1.0;
  const long double ahead = static_cast<long double>(t_ns) - static_cast<long double>(now_ns_);
  const bool agrees = has_candidate_ && ahead >= 0.0L &&
                      ahead <= static_cast<long double>(start_window_ns_) * scale;
  if (has_candidate_ && !agrees) ++disagreements_;
  now_ns_ = t_ns;
  time_warp_ = time_warp;
  has_candidate_ = true;
  if (!agrees) return Step::kCandidate;
  started_ = true;
  return Step::kStarted;
}

SimulatedClock::SimulatedClock(Participant& participant, ReaderEventCallback on_event,
                               const SampleGate::Limits& limits)
    : time_(limits.max_future_ns) {
  Subscriber<msg::SimClock>::Options options;
  options.on_event = std::move(on_event);
  options.gate = limits;
  options.now = [this]() -> std::optional<SampleGate::Now> {
    if (!started()) return std::nullopt;
    return SampleGate::Now{now_ns(), time_warp()};
  };
  options.on_sample = [this, &participant](const msg::SimClock& tick) {
    advance(tick.stamp_ns(), tick.time_warp());
    // Loops that act on stack time (the gateway's stale check) wake with the clock.
    participant.notify_data();
  };
  subscriber_ = std::make_unique<Subscriber<msg::SimClock>>(participant, topics::kSimClock,
                                                            std::move(options));
}

SimulatedClock::~SimulatedClock() = default;

core::TimeNs SimulatedClock::now_ns() const { return now_ns_.load(); }

double SimulatedClock::time_warp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_.time_warp();
}

std::uint64_t SimulatedClock::start_disagreements() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_.disagreements();
}

void SimulatedClock::advance(core::TimeNs t_ns, double time_warp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const SimulatedTime::Step step = time_.advance(t_ns, time_warp);
    if (step == SimulatedTime::Step::kBackward) ++backward_steps_;
    if (step != SimulatedTime::Step::kAdvanced && step != SimulatedTime::Step::kStarted) return;
    now_ns_.store(time_.now_ns());
    started_.store(true);
  }
  advanced_.notify_all();
}

bool SimulatedClock::sleep_until(core::TimeNs t_ns, std::chrono::nanoseconds wall_timeout,
                                 const StopSignal* stop) {
  constexpr std::chrono::milliseconds kSlice{20};
  const auto give_up = std::chrono::steady_clock::now() + wall_timeout;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!(started_.load() && now_ns_.load() >= t_ns)) {
    if (stop != nullptr && stop->requested()) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now >= give_up) return false;
    advanced_.wait_until(lock, std::min(give_up, now + kSlice));
  }
  return true;
}

}  // namespace usv::dds
