#pragma once
// A short history of stamped samples, to pair inputs of the same tick that arrive on
// different topics (e.g. the controller pairs guidance/reference k with nav/state k), and the
// queue of the samples that trigger a tick while they wait for their partner.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "core/time.hpp"

namespace usv::core {

template <class T>
class StampedHistory {
 public:
  explicit StampedHistory(std::size_t capacity = 64) : capacity_(capacity) {}
  void add(const T& sample) {
    samples_.push_back(sample);
    while (samples_.size() > capacity_) samples_.pop_front();
  }
  /// The sample stamped exactly `stamp_ns`.
  std::optional<T> at(core::TimeNs stamp_ns) const {
    for (auto it = samples_.rbegin(); it != samples_.rend(); ++it) {
      if (it->stamp_ns() == stamp_ns) return *it;
    }
    return std::nullopt;
  }
  /// The newest sample stamped at or before `stamp_ns`.
  std::optional<T> latest_until(core::TimeNs stamp_ns) const {
    for (auto it = samples_.rbegin(); it != samples_.rend(); ++it) {
      if (it->stamp_ns() <= stamp_ns) return *it;
    }
    return std::nullopt;
  }
  std::optional<T> latest() const {
    if (samples_.empty()) return std::nullopt;
    return samples_.back();
  }

 private:
  std::size_t capacity_;
  std::deque<T> samples_;
};

/// The samples that each trigger one tick of a service (the controller's guidance/reference,
/// guidance's nav/state), oldest first, with the time each arrived, so that a trigger waits
/// for its partner (on another topic) at most a given time. Bounded: when the computation
/// is held up, the oldest triggers go first (counted), as a depth-limited DDS history would
/// drop them.
template <class T>
class TriggerQueue {
 public:
  using Clock = std::chrono::steady_clock;
  explicit TriggerQueue(std::size_t capacity = 16) : capacity_(capacity) {}
  void push(const T& sample, Clock::time_point arrived) {
    queue_.push_back({sample, arrived});
    while (queue_.size() > capacity_) {
      queue_.pop_front();
      ++dropped_;
    }
  }
  /// The oldest waiting trigger, or nullptr.
  const T* front() const { return queue_.empty() ? nullptr : &queue_.front().sample; }
  /// How long the oldest trigger has waited by `now` (zero when none waits).
  Clock::duration waited(Clock::time_point now) const {
    return queue_.empty() ? Clock::duration::zero() : now - queue_.front().arrived;
  }
  void pop() { queue_.pop_front(); }
  void clear() { queue_.clear(); }
  bool empty() const { return queue_.empty(); }
  std::size_t size() const { return queue_.size(); }
  /// Triggers dropped because the queue was full.
  std::uint64_t dropped() const { return dropped_; }

 private:
  struct Entry {
    T sample;
    Clock::time_point arrived;
  };
  std::size_t capacity_;
  std::deque<Entry> queue_;
  std::uint64_t dropped_ = 0;
};

}  // namespace usv::core
