#pragma once
// Subscriber<T>: a typed DataReader on one topic with a guarded take.
//
// Guarded take (DESIGN.md section 5): a sample whose deserialisation fails (the generated
// deserialiser threw, see guarded_type.hpp, or reported failure) is counted in
// rejected_undecodable and dropped; a sample that fails the validator (default:
// validation::invalid_reason(), e.g. non-finite fields, enums out of range) is counted in
// rejected_invalid and dropped. Neither is ever fatal, and the reader goes on with the next
// sample. After the validator, a SampleGate (sample_gate.hpp) checks the stamp against
// Options::now with Options::gate's limits, and the seq against the same writer's previous
// one. Every rejection is counted by its RejectKind (counters().rejected_by) and reported
// as kRejected with that kind.
//
// Deadline (from the reader's QoS profile): each miss is counted, marks the input stale and
// is reported as ReaderEvent::kDeadlineMissed; the next accepted sample clears the stale mark
// and is reported as kRecovered. What a service does with stale input is the service's
// decision (jet_gateway: zero demand). Fast DDS 2.9 gives no deadline callback to a reader
// that never received anything, so Options::startup_timeout covers startup: the take calls
// (or check_startup_timeout(), which a reader with on_sample needs called periodically)
// report kStartupTimeout once and mark the input stale.
//
// Two ways to receive: poll with take_next()/take_latest()/take_all() (e.g. after
// Participant::wait_for_data(), which this reader's arrivals wake), or give
// Options::on_sample, which is called on the DDS listener thread for each accepted sample
// (then do not poll; such arrivals do not wake wait_for_data()). ReaderEvent callbacks run on
// DDS threads too; keep them short and thread-safe.
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/guarded_type.hpp"
#include "dds/participant.hpp"
#include "dds/reader_status.hpp"
#include "dds/sample_gate.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"

namespace usv::dds {

template <class T>
class Subscriber {
 public:
  /// Returns "" when the sample is acceptable, else why not.
  using Validator = std::function<std::string(const T&)>;
  using SampleCallback = std::function<void(const T&)>;

  struct Options {
    /// data_reader profile; empty = reader_profile(topic.qos).
    std::string profile;
    /// Empty = validation::check() for T (its rejections are counted by kind); a custom
    /// validator's rejections count as kOutOfRange.
    Validator validate;
    /// Stamp and seq checks after the validator; default: seq only.
    SampleGate::Limits gate;
    /// The reader's clock for the stamp checks; empty or nullopt = no stamp checks. Called
    /// on the taking thread.
    std::function<std::optional<SampleGate::Now>()> now;
    /// If set, accepted samples are delivered here on the DDS listener thread.
    SampleCallback on_sample;
    /// Deadline, liveliness, rejection, startup and recovery events.
    ReaderEventCallback on_event;
    /// Startup timeout (wall time since construction); 0 = none.
    std::chrono::nanoseconds startup_timeout{0};
  };

  Subscriber(Participant& participant, const TopicSpec<T>& topic, Options options = {})
      : Subscriber(participant, topic.name,
                   options.profile.empty() ? reader_profile(topic.qos) : options.profile,
                   std::move(options)) {}

  /// A reader with an explicit topic name and profile (tests, the recorder).
  Subscriber(Participant& participant, const std::string& topic_name, const std::string& profile,
             Options options)
      : participant_(participant),
        topic_name_(topic_name),
        options_(std::move(options)),
        listener_(*this),
        created_(std::chrono::steady_clock::now()),
        gate_(options_.gate) {
    participant_.require_reader_profile(profile);
    auto* topic = participant_.topic(topic_name_, participant_.register_type<T>());
    reader_ = participant_.subscriber()->create_datareader_with_profile(
        topic, profile, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (reader_ == nullptr) {
      throw DdsError("cannot create a reader on topic '" + topic_name_ + "' with profile '" +
                     profile + "' of '" + participant_.qos_file() + "'" +
                     (participant_.secured()
                          ? " (or its DDS Security permissions do not let it read this topic)"
                          : ""));
    }
  }

  ~Subscriber() {
    // No callback may run on a half-destroyed Subscriber, yet delete_datareader waits for a
    // Fast DDS callback that is in progress (it holds the reader's lock), so it must not be
    // called with callback_mutex_ held: a callback waiting for that mutex would never return.
    // Callbacks that come now see closing_ and return at once.
    closing_ = true;
    reader_->set_listener(nullptr);
    { std::lock_guard<std::mutex> wait_for_a_running_callback(callback_mutex_); }
    participant_.subscriber()->delete_datareader(reader_);
  }
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  /// The next acceptable sample, if any; rejected samples on the way are counted and
  /// dropped.
  std::optional<T> take_next() {
    check_startup_timeout();
    std::vector<ReaderEvent> events;
    std::optional<T> sample = guarded_take_next(events);
    emit(events);
    return sample;
  }

  /// Drains the reader and returns the newest acceptable sample, if any.
  std::optional<T> take_latest() {
    std::optional<T> latest;
    while (auto sample = take_next()) latest = std::move(sample);
    return latest;
  }

  /// Up to `max_samples` acceptable samples, oldest first.
  std::vector<T> take_all(std::size_t max_samples = 1000) {
    std::vector<T> samples;
    while (samples.size() < max_samples) {
      auto sample = take_next();
      if (!sample) break;
      samples.push_back(std::move(*sample));
    }
    return samples;
  }

  /// Reports kStartupTimeout (once) if no sample was ever accepted within the startup
  /// timeout. The take calls do this too. Returns true if the startup timeout has fired.
  bool check_startup_timeout() {
    if (options_.startup_timeout.count() <= 0) return false;
    ReaderEvent event{ReaderEvent::Kind::kStartupTimeout, topic_name_, 1, {}};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (startup_fired_) return true;
      if (ever_accepted_) return false;
      if (std::chrono::steady_clock::now() - created_ < options_.startup_timeout) return false;
      startup_fired_ = true;
      counters_.startup_timeouts = 1;
      counters_.stale = true;
      event.detail = "no sample within " +
                     std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                        options_.startup_timeout)
                                        .count()) +
                     " ms of startup";
    }
    emit({event});
    return true;
  }

  ReaderCounters counters() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_;
  }
  bool stale() const { return counters().stale; }
  bool ever_received() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return ever_accepted_;
  }
  const std::string& topic_name() const { return topic_name_; }
  eprosima::fastdds::dds::DataReader* native() { return reader_; }
  /// The QoS in effect on the created reader (read back from it).
  eprosima::fastdds::dds::DataReaderQos qos() const { return reader_->get_qos(); }

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Subscriber& owner) : owner_(owner) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override {
      std::lock_guard<std::mutex> lock(owner_.callback_mutex_);
      if (owner_.closing_) return;
      // A polled reader wakes Participant::wait_for_data(); one with on_sample does not, so
      // that a sample handled here costs no second thread wake (the handler calls
      // notify_data() itself when a waiting loop has work from it).
      if (!owner_.options_.on_sample) {
        owner_.participant_.notify_data();
        return;
      }
      while (auto sample = owner_.take_next()) owner_.options_.on_sample(*sample);
    }
    void on_requested_deadline_missed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.callback_mutex_);
      if (owner_.closing_) return;
      ReaderEvent event{ReaderEvent::Kind::kDeadlineMissed, owner_.topic_name_, 0, {}};
      {
        std::lock_guard<std::mutex> counters_lock(owner_.mutex_);
        owner_.counters_.deadline_missed = static_cast<std::uint64_t>(status.total_count);
        event.total = owner_.counters_.deadline_missed;
        event.detail = owner_.counters_.stale ? "still stale" : "input stale";
        owner_.counters_.stale = true;
      }
      owner_.emit({event});
    }
    void on_liveliness_changed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::LivelinessChangedStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.callback_mutex_);
      if (owner_.closing_) return;
      std::vector<ReaderEvent> events;
      {
        std::lock_guard<std::mutex> counters_lock(owner_.mutex_);
        owner_.counters_.alive_writers = status.alive_count;
        if (status.not_alive_count_change > 0) {
          owner_.counters_.liveliness_lost +=
              static_cast<std::uint64_t>(status.not_alive_count_change);
          events.push_back({ReaderEvent::Kind::kLivelinessLost,
                            owner_.topic_name_,
                            owner_.counters_.liveliness_lost,
                            {}});
        }
        if (status.alive_count_change > 0) {
          events.push_back({ReaderEvent::Kind::kLivelinessGained,
                            owner_.topic_name_,
                            static_cast<std::uint64_t>(status.alive_count),
                            {}});
        }
      }
      owner_.emit(events);
    }
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
      std::lock_guard<std::mutex> counters_lock(owner_.mutex_);
      owner_.counters_.matched_writers = status.current_count;
    }
    void on_requested_incompatible_qos(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.callback_mutex_);
      if (owner_.closing_) return;
      ReaderEvent event{ReaderEvent::Kind::kIncompatibleQos, owner_.topic_name_, 0,
                        "QoS policy id " + std::to_string(status.last_policy_id)};
      {
        std::lock_guard<std::mutex> counters_lock(owner_.mutex_);
        owner_.counters_.incompatible_qos = static_cast<std::uint64_t>(status.total_count);
        event.total = owner_.counters_.incompatible_qos;
      }
      owner_.emit({event});
    }

   private:
    Subscriber& owner_;
  };

  std::optional<T> guarded_take_next(std::vector<ReaderEvent>& events) {
    // Bounded so that a reader flooded with bad samples still returns to its caller.
    constexpr int kMaxTakesPerCall = 64;
    std::lock_guard<std::mutex> take_lock(take_mutex_);
    for (int attempt = 0; attempt < kMaxTakesPerCall; ++attempt) {
      T sample;
      eprosima::fastdds::dds::SampleInfo info;
      detail::DeserializeRecord& record = detail::deserialize_record();
      record = detail::DeserializeRecord{};
      eprosima::fastrtps::types::ReturnCode_t result;
      std::string thrown;
      try {
        result = reader_->take_next_sample(&sample, &info);
      } catch (const std::exception& error) {
        thrown = error.what();
      } catch (...) {
        thrown = "unknown exception";
      }
      const detail::DeserializeRecord seen = record;
      const std::optional<SampleGate::Now> now =
          options_.now ? options_.now() : std::optional<SampleGate::Now>{};
      std::lock_guard<std::mutex> lock(mutex_);
      // Deserialisations that failed inside this take (Fast DDS may have skipped them or
      // may hand us the failed sample: either way they are rejected).
      std::uint64_t undecodable = seen.failures;
      if (!thrown.empty() && undecodable == 0) undecodable = 1;
      if (undecodable > 0) {
        counters_.rejected_undecodable += undecodable;
        counters_.rejected_by[static_cast<std::size_t>(RejectKind::kUndecodable)] += undecodable;
        events.push_back({ReaderEvent::Kind::kRejected, topic_name_, counters_.rejected(),
                          "undecodable sample" + (thrown.empty() ? "" : ": " + thrown),
                          RejectKind::kUndecodable});
      }
      if (!thrown.empty()) continue;
      if (result == eprosima::fastrtps::types::ReturnCode_t::RETCODE_NO_DATA) return {};
      if (result != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return {};
      if (!info.valid_data) continue;           // dispose/unregister notice, no data
      if (seen.any && !seen.last_ok) continue;  // the sample handed to us is the bad one
      validation::Verdict verdict =
          options_.validate
              ? validation::Verdict{RejectKind::kOutOfRange, options_.validate(sample)}
              : validation::check(sample);
      if (verdict.ok()) {
        verdict = gate_.admit(writer_id(info), sample.stamp_ns(), sample.seq(), now);
      }
      if (!verdict.ok()) {
        ++counters_.rejected_invalid;
        ++counters_.rejected_by[static_cast<std::size_t>(verdict.kind)];
        events.push_back({ReaderEvent::Kind::kRejected, topic_name_, counters_.rejected(),
                          "invalid sample: " + verdict.reason, verdict.kind});
        continue;
      }
      ++counters_.accepted;
      ever_accepted_ = true;
      if (counters_.stale) {
        counters_.stale = false;
        events.push_back({ReaderEvent::Kind::kRecovered, topic_name_, counters_.accepted,
                          "samples arrive again"});
      }
      return sample;
    }
    return {};
  }

  /// The writer of a sample (FNV-1a of its GUID), for the per-writer seq check.
  static std::uint64_t writer_id(const eprosima::fastdds::dds::SampleInfo& info) {
    std::uint64_t hash = 14695981039346656037ull;
    constexpr std::size_t kGuidBytes = 16;
    for (std::size_t i = 0; i < kGuidBytes; ++i) {
      hash =
          (hash ^ static_cast<std::uint8_t>(info.publication_handle.value[i])) * 1099511628211ull;
    }
    return hash;
  }

  void emit(const std::vector<ReaderEvent>& events) const {
    if (!options_.on_event) return;
    for (const auto& event : events) options_.on_event(event);
  }

  Participant& participant_;
  std::string topic_name_;
  Options options_;
  Listener listener_;
  std::chrono::steady_clock::time_point created_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;

  mutable std::mutex mutex_;          // counters_, ever_accepted_, startup_fired_
  std::mutex take_mutex_;             // one take at a time
  std::mutex callback_mutex_;         // held while a listener callback runs
  std::atomic<bool> closing_{false};  // set by the destructor: callbacks do nothing
  ReaderCounters counters_;
  SampleGate gate_;  // under mutex_
  bool ever_accepted_ = false;
  bool startup_fired_ = false;
};

}  // namespace usv::dds
