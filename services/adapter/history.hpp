#pragma once
// A short history of stamped samples, to pair inputs of the same tick that arrive on
// different topics (e.g. the controller pairs guidance/reference k with nav/state k).
#include <cstddef>
#include <deque>
#include <optional>

#include "core/time.hpp"

namespace usv::adapter {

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

}  // namespace usv::adapter
