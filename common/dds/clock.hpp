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
#include <cstdint>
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

/// The start and advance rule of a simulated clock, as plain logic (SimulatedClock applies it
/// to every sim/clock sample its reader accepts). Before a clock has started nothing can check
/// a stamp against it, and a clock never goes back: a first sample with an absurd stamp (far
/// future, or far past) would set it there for good - every later real sample a backward step
/// or one from the far future - and every reader checking stamps against that clock would
/// reject the real samples. So the clock starts only on two consecutive samples that agree:
/// the second not behind the first and at most `start_window_ns` (times the time warp, as the
/// future check) ahead of it. A lone absurd sample is then just a candidate that the next real
/// sample replaces; the simulator's first two ticks (0.1 s apart) start the clock.
class SimulatedTime {
 public:
  enum class Step { kCandidate, kStarted, kAdvanced, kBackward };
  /// Used when no future limit is configured.
  static constexpr core::TimeNs kDefaultStartWindowNs = 5 * core::kNsPerSecond;

  explicit SimulatedTime(core::TimeNs start_window_ns = kDefaultStartWindowNs)
      : start_window_ns_(start_window_ns > 0 ? start_window_ns : kDefaultStartWindowNs) {}

  /// One sample: before the start a candidate (kCandidate, or kStarted when it agrees with
  /// the previous candidate); after it kAdvanced, or kBackward (an older stamp: ignored).
  Step advance(core::TimeNs t_ns, double time_warp);

  bool started() const { return started_; }
  /// The newest simulated time once started; 0 before.
  core::TimeNs now_ns() const { return started_ ? now_ns_ : 0; }
  double time_warp() const { return time_warp_; }
  /// Candidates replaced by a sample that did not agree with them (before the start).
  std::uint64_t disagreements() const { return disagreements_; }
  void reset() { *this = SimulatedTime(start_window_ns_); }

 private:
  core::TimeNs start_window_ns_;
  bool started_ = false;
  bool has_candidate_ = false;
  core::TimeNs now_ns_ = 0;  // the candidate before the start
  double time_warp_ = 1.0;
  std::uint64_t disagreements_ = 0;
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

  /// The newest simulated time received; 0 before the clock has started (SimulatedTime: on
  /// two agreeing sim/clock samples). Never goes backwards: an older stamp than the newest is
  /// ignored (and counted).
  core::TimeNs now_ns() const override;
  bool sleep_until(core::TimeNs t_ns, std::chrono::nanoseconds wall_timeout,
                   const StopSignal* stop = nullptr) override;

  /// A sim/clock sample has arrived.
  bool started() const { return started_.load(); }
  double time_warp() const;
  std::uint64_t backward_steps() const { return backward_steps_.load(); }
  /// First samples that the next one did not confirm (SimulatedTime::disagreements).
  std::uint64_t start_disagreements() const;

 private:
  void advance(core::TimeNs t_ns, double time_warp);

  std::atomic<core::TimeNs> now_ns_{0};
  std::atomic<bool> started_{false};
  std::atomic<std::uint64_t> backward_steps_{0};
  mutable std::mutex mutex_;
  std::condition_variable advanced_;
  SimulatedTime time_;  // under mutex_
  std::unique_ptr<Subscriber<msg::SimClock>> subscriber_;
};

}  // namespace usv::dds
