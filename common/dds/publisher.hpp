#pragma once
// Publisher<T>: a typed DataWriter on one topic. publish() numbers the samples (seq = 1, 2,
// ...) so that every message carries its writer's sequence number; the caller sets
// stamp_ns from its Clock.
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "dds/participant.hpp"
#include "dds/reader_status.hpp"
#include "dds/stop_signal.hpp"
#include "dds/topics.hpp"

namespace usv::dds {

template <class T>
class Publisher {
 public:
  /// A writer with the topic's default profile (writer_profile(topic.qos)) or `profile`.
  Publisher(Participant& participant, const TopicSpec<T>& topic, const std::string& profile = "")
      : Publisher(participant, std::string(topic.name),
                  profile.empty() ? std::string(writer_profile(topic.qos)) : profile) {}

  /// A writer with an explicit topic name and profile (tests, tools).
  Publisher(Participant& participant, const std::string& topic_name, const std::string& profile)
      : participant_(participant), topic_name_(topic_name), listener_(*this) {
    participant_.require_writer_profile(profile);
    auto* topic = participant_.topic(topic_name_, participant_.register_type<T>());
    writer_ = participant_.publisher()->create_datawriter_with_profile(
        topic, profile, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr) {
      throw DdsError("cannot create a writer on topic '" + topic_name_ + "' with profile '" +
                     profile + "' of '" + participant_.qos_file() + "'" +
                     (participant_.secured()
                          ? " (or its DDS Security permissions do not let it write this topic)"
                          : ""));
    }
  }

  ~Publisher() {
    writer_->set_listener(nullptr);
    participant_.publisher()->delete_datawriter(writer_);
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  /// Sets sample.seq to the next sequence number and writes it. False (and counted) if
  /// the write failed, e.g. a sequence longer than its IDL bound.
  bool publish(T& sample) {
    // write_mutex_ (not mutex_) is held across write(): Fast DDS calls the listener below
    // with the writer's own lock held (e.g. an offered-deadline miss on its event thread),
    // and the listener takes mutex_; holding mutex_ here while write() waits for that lock
    // deadlocked the simulator in a soak run.
    std::lock_guard<std::mutex> write_lock(write_mutex_);
    sample.seq(next_seq_);
    bool written = false;
    try {
      written = writer_->write(&sample);
    } catch (...) {
      written = false;
    }
    if (written) ++next_seq_;
    std::lock_guard<std::mutex> lock(mutex_);
    if (written) {
      ++counters_.published;
    } else {
      ++counters_.write_failures;
    }
    return written;
  }
  bool publish(const T& sample) {
    T copy = sample;
    return publish(copy);
  }

  /// Blocks until at least `readers` readers are matched, `timeout` passes or `stop` is
  /// requested. Returns whether they are matched.
  bool wait_for_readers(int readers, std::chrono::nanoseconds timeout,
                        const StopSignal* stop = nullptr) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (counters().matched_readers < readers) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      if (stop != nullptr && stop->requested()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }

  WriterCounters counters() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_;
  }
  const std::string& topic_name() const { return topic_name_; }
  eprosima::fastdds::dds::DataWriter* native() { return writer_; }
  /// The QoS in effect on the created writer (read back from it).
  eprosima::fastdds::dds::DataWriterQos qos() const { return writer_->get_qos(); }

 private:
  class Listener : public eprosima::fastdds::dds::DataWriterListener {
   public:
    explicit Listener(Publisher& owner) : owner_(owner) {}
    void on_publication_matched(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::PublicationMatchedStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      owner_.counters_.matched_readers = status.current_count;
    }
    void on_offered_deadline_missed(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      owner_.counters_.deadline_missed = static_cast<std::uint64_t>(status.total_count);
    }
    void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                            const eprosima::fastdds::dds::LivelinessLostStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      owner_.counters_.liveliness_lost = static_cast<std::uint64_t>(status.total_count);
    }
    void on_offered_incompatible_qos(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& status) override {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      owner_.counters_.incompatible_qos = static_cast<std::uint64_t>(status.total_count);
    }

   private:
    Publisher& owner_;
  };

  Participant& participant_;
  std::string topic_name_;
  Listener listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::mutex write_mutex_;    // one write at a time; next_seq_. Never taken by the listener.
  mutable std::mutex mutex_;  // counters_ only; never held while calling into Fast DDS
  WriterCounters counters_;
  std::uint64_t next_seq_ = 1;
};

}  // namespace usv::dds
