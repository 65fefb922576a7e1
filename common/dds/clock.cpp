#include "dds/clock.hpp"

#include <algorithm>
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

SimulatedClock::SimulatedClock(Participant& participant, ReaderEventCallback on_event,
                               const SampleGate::Limits& limits) {
  Subscriber<msg::SimClock>::Options options;
  options.on_event = std::move(on_event);
  options.gate = limits;
  options.now = [this]() -> std::optional<SampleGate::Now> {
    if (!started()) return std::nullopt;
    return SampleGate::Now{now_ns(), time_warp()};
  };
  options.on_sample = [this](const msg::SimClock& tick) {
    advance(tick.stamp_ns(), tick.time_warp());
  };
  subscriber_ = std::make_unique<Subscriber<msg::SimClock>>(participant, topics::kSimClock,
                                                            std::move(options));
}

SimulatedClock::~SimulatedClock() = default;

core::TimeNs SimulatedClock::now_ns() const { return now_ns_.load(); }

double SimulatedClock::time_warp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_warp_;
}

void SimulatedClock::advance(core::TimeNs t_ns, double time_warp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    time_warp_ = time_warp;
    if (started_.load() && t_ns < now_ns_.load()) {
      ++backward_steps_;
      return;
    }
    now_ns_.store(t_ns);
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
