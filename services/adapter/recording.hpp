#pragma once
// A recording of the stack (an MCAP file written by usv-recorder) read back into typed
// messages. One reader for everything that opens recordings: usv-log, usv-report,
// usv-sim-gap and the integration tests.
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "mcap/mcap.hpp"
#include "usv_idl/types.hpp"

namespace usv::adapter {

/// Decodes one CDR message (as recorded, encapsulation header included) into T. False for
/// bytes that do not deserialise.
template <class T>
bool decode(const std::string& bytes, T& out) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}

/// A decoded message with the recorder's timestamps (stack clock, ns).
template <class T>
struct Logged {
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  T sample;
};

/// All messages of a recording, by topic, in file order.
struct Recording {
  mcap::ReadSummary summary;
  std::map<std::string, std::vector<mcap::Message>> messages;

  /// Every sample of `topic` that decodes as T (a malformed one is skipped).
  template <class T>
  std::vector<T> all(const std::string& topic) const {
    std::vector<T> out;
    for (auto& logged_sample : logged<T>(topic)) out.push_back(std::move(logged_sample.sample));
    return out;
  }

  /// Like all(), with the timestamps.
  template <class T>
  std::vector<Logged<T>> logged(const std::string& topic) const {
    std::vector<Logged<T>> out;
    const auto it = messages.find(topic);
    if (it == messages.end()) return out;
    out.reserve(it->second.size());
    for (const mcap::Message& m : it->second) {
      Logged<T> entry;
      entry.log_time_ns = m.log_time_ns;
      entry.publish_time_ns = m.publish_time_ns;
      if (decode(m.data, entry.sample)) out.push_back(std::move(entry));
    }
    return out;
  }
};

/// Reads a recording (a file cut short by a kill is read up to its last complete chunk; see
/// summary.truncated). Throws std::runtime_error when the file is not MCAP.
inline Recording read_recording(const std::string& path) {
  Recording r;
  // Channel records precede their messages in the data section, but the channel table is
  // only complete after the scan: keep messages by channel id, then name them.
  std::map<std::uint16_t, std::vector<mcap::Message>> by_channel;
  r.summary =
      mcap::read(path, [&](const mcap::Message& m) { by_channel[m.channel_id].push_back(m); });
  for (auto& [id, list] : by_channel) {
    const auto channel = r.summary.channels.find(id);
    const std::string topic = channel == r.summary.channels.end() ? "channel-" + std::to_string(id)
                                                                  : channel->second.topic;
    auto& target = r.messages[topic];
    target.insert(target.end(), std::make_move_iterator(list.begin()),
                  std::make_move_iterator(list.end()));
  }
  return r;
}

}  // namespace usv::adapter
