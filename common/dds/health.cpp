#include "dds/health.hpp"

namespace usv::dds {

HealthPublisher::HealthPublisher(Participant& participant, std::string service,
                                 core::TimeNs period_ns)
    : service_(std::move(service)),
      period_ns_(period_ns),
      publisher_(participant, topics::kHealth) {
  if (service_.empty() || service_.size() > 64) {
    throw DdsError("health: service name '" + service_ + "' must have 1..64 characters");
  }
}

bool HealthPublisher::due(core::TimeNs now_ns) const {
  return !published_ || now_ns - last_ns_ >= period_ns_;
}

bool HealthPublisher::publish(core::TimeNs now_ns, msg::HealthLevel level, const std::string& text,
                              std::initializer_list<ReaderCounters> readers,
                              const std::vector<std::pair<std::string, std::uint64_t>>& counters) {
  constexpr std::size_t kMaxCounters = 16;
  constexpr std::size_t kMaxText = 256;
  constexpr std::size_t kMaxCounterName = 32;
  msg::Health report;
  report.stamp_ns(now_ns);
  report.service(service_);
  report.level(level);
  std::uint64_t deadline_misses = 0;
  std::uint64_t rejected = 0;
  for (const auto& reader : readers) {
    deadline_misses += reader.deadline_missed + reader.startup_timeouts;
    rejected += reader.rejected();
  }
  report.deadline_misses(deadline_misses);
  report.rejected_samples(rejected);
  for (const auto& [name, value] : counters) {
    if (report.counters().size() >= kMaxCounters) break;
    msg::HealthCounter counter;
    counter.name(name.substr(0, kMaxCounterName));
    counter.value(value);
    report.counters().push_back(counter);
  }
  report.text(text.substr(0, kMaxText));
  last_ns_ = now_ns;
  published_ = true;
  return publisher_.publish(report);
}

}  // namespace usv::dds
