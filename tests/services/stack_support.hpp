#pragma once
// Support for the integration tests of the process stack: run a program with its output
// collected, and read a recording back into typed messages.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/domain.hpp"
#include "mcap/mcap.hpp"
#include "support/child_process.hpp"
#include "usv_idl/types.hpp"

namespace usv::test {

using namespace std::chrono_literals;

inline const std::string kBin = std::string(USV_BINARY_DIR) + "/bin/";
inline const std::string kConfig = std::string(USV_SOURCE_DIR) + "/config/";

/// Decodes one CDR message (as recorded) into T.
template <class T>
bool decode(const std::string& bytes, T& out) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}

/// All messages of a recording, by topic, in file order.
struct Recording {
  mcap::ReadSummary summary;
  std::map<std::string, std::vector<std::string>> messages;

  template <class T>
  std::vector<T> all(const std::string& topic) const {
    std::vector<T> out;
    const auto it = messages.find(topic);
    if (it == messages.end()) return out;
    for (const std::string& bytes : it->second) {
      T sample;
      if (decode(bytes, sample)) out.push_back(sample);
    }
    return out;
  }
};

inline Recording read_recording(const std::string& path) {
  Recording r;
  std::map<std::uint16_t, std::string> topic_of;
  r.summary = mcap::read(
      path, [&](const mcap::Message& m) { r.messages[topic_of[m.channel_id]].push_back(m.data); });
  // Channels come before their messages in the data section, but the callback runs during
  // the scan: re-read with the channel map complete.
  for (const auto& [id, channel] : r.summary.channels) topic_of[id] = channel.topic;
  r.messages.clear();
  mcap::read(path,
             [&](const mcap::Message& m) { r.messages[topic_of[m.channel_id]].push_back(m.data); });
  return r;
}

/// The usv-stack command line of a test: its own domain, its own recording.
inline std::vector<std::string> stack_command(const std::string& scenario,
                                              const std::vector<std::string>& extra) {
  std::vector<std::string> args{kBin + "usv-stack",
                                "--scenario",
                                kConfig + "scenarios/" + scenario + ".yaml",
                                "--config",
                                kConfig + "services/stack.yaml",
                                "--qos",
                                kConfig + "qos/usv_qos.xml",
                                "--domain",
                                std::to_string(dds::domain_id_for_this_process())};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// Checks that every jet/thrust_demand of a recording lies within the bounds of the phase it
/// was made for: a fresh output (source_seq = control/thrust_demand seq) within the bounds
/// of the guidance/reference that demand came from; a watchdog output (source_seq 0) within
/// the bounds of the newest fresh one. Returns "" or the first violation.
std::string demands_outside_bounds(const Recording& recording, std::size_t& checked);

}  // namespace usv::test
