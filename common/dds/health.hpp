#pragma once
// HealthPublisher: a service's 1 Hz report on the shared, keyed "health" topic
// (DESIGN.md section 2): its state, the deadline misses and rejected samples of its readers,
// further named counters and a line of text.
//
//   dds::HealthPublisher health(participant, "nav_ingest");
//   if (health.due(clock.now_ns()))
//     health.publish(clock.now_ns(), msg::HEALTH_OK, "ok", {raw.counters()}, {{"fixes", n}});
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "core/time.hpp"
#include "dds/publisher.hpp"
#include "dds/reader_status.hpp"

namespace usv::dds {

class HealthPublisher {
 public:
  HealthPublisher(Participant& participant, std::string service,
                  core::TimeNs period_ns = core::kNsPerSecond);

  /// True when a report is due at `now_ns` (first call, then once per period).
  bool due(core::TimeNs now_ns) const;

  /// Publishes a report; deadline_misses and rejected_samples are summed over `readers`
  /// (a startup timeout counts as a deadline miss). At most 16 counters are sent; the text
  /// is cut to 256 characters (the IDL bounds).
  bool publish(core::TimeNs now_ns, msg::HealthLevel level, const std::string& text,
               std::initializer_list<ReaderCounters> readers,
               const std::vector<std::pair<std::string, std::uint64_t>>& counters = {});

  const std::string& service() const { return service_; }

 private:
  std::string service_;
  core::TimeNs period_ns_;
  core::TimeNs last_ns_ = 0;
  bool published_ = false;
  Publisher<msg::Health> publisher_;
};

}  // namespace usv::dds
