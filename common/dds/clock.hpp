#pragma once
// The stack's clock (DESIGN.md sections 4 and 6). Services read time only through a Clock
// and pass it to the logic as an input; logic classes never read a clock.
//   WallClock:      deployed on the vessel; ns since the Unix epoch (CLOCK_REALTIME), so
//                   stamps line up with the vessel's other logs.
//   SimulatedClock: in simulation; the time of the newest sim/clock sample, which the
//                   simulator publishes each step (time warp or synchronous mode).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

#include "core/time.hpp"
#include "dds/reader_status.hpp"
#include "dds/sample_gate.hpp"
#include "usv_idl/types.hpp"

namespace usv::dds {

class Participant;
class StopSignal;
template <class T>
class Subscriber;

class Clock {
 public:
  virtual ~Clock() = default;
  /// Now, in ns of this clock.
  virtual core::TimeNs now_ns() const = 0;
  /// Blocks until now_ns() >= t_ns, `wall_timeout` passes or `stop` is requested. Returns
  /// whether t_ns was reached.
  virtual bool sleep_until(core::TimeNs t_ns, std::chrono::nanoseconds wall_timeout,
                           const StopSignal* stop = nullptr) = 0;
};

class WallClock final : public Clock {
 public:
  core::TimeNs now_ns() const override;
  bool sleep_until(core::TimeNs t_ns, std::chrono::nanoseconds wall_timeout,
                   const StopSignal* stop = nullptr) override;
};

class SimulatedClock final : public Clock {
 public:
  /// Subscribes to sim/clock on `participant` (which must outlive the clock). `on_event`
  /// gets the reader's events (rejections, ...); `limits` are the stamp and seq checks of
  /// its samples, the stamps checked against this clock itself (once started, the future
  /// limit stretched by the time warp): a forged far-future sim/clock would otherwise stop
  /// the clock forever, since it never goes back.
  explicit SimulatedClock(Participant& participant, ReaderEventCallback on_event = {},
                          const SampleGate::Limits& limits = {});
  ~SimulatedClock() override;

  /// The newest simulated time received; 0 before the first sim/clock sample. Never goes
  /// backwards: an older stamp than the newest is ignored (and counted).
  core::TimeNs now_ns() const override;
  bool sleep_until(core::TimeNs t_ns, std::chrono::nanoseconds wall_timeout,
                   const StopSignal* stop = nullptr) override;

  /// A sim/clock sample has arrived.
  bool started() const { return started_.load(); }
  double time_warp() const;
  std::uint64_t backward_steps() const { return backward_steps_.load(); }

 private:
  void advance(core::TimeNs t_ns, double time_warp);

  std::atomic<core::TimeNs> now_ns_{0};
  std::atomic<bool> started_{false};
  std::atomic<std::uint64_t> backward_steps_{0};
  mutable std::mutex mutex_;
  std::condition_variable advanced_;
  double time_warp_ = 1.0;
  std::unique_ptr<Subscriber<msg::SimClock>> subscriber_;
};

}  // namespace usv::dds
