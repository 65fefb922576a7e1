#pragma once
// Participant: owns one DomainParticipant and the entities it contains (one DDS Publisher,
// one DDS Subscriber, the topics, the registered types), all built from the Fast DDS XML
// profiles in config/qos/. Each creation is checked (DdsError names the file and profile);
// teardown deletes the contained entities, then the participant.
//
//   dds::Participant participant({.domain_id = 7, .qos_file = qos_path, .name = "nav_ingest"});
//   dds::Subscriber<msg::NavRaw> raw(participant, dds::topics::kNavRaw);
//   dds::Publisher<msg::NavState> state(participant, dds::topics::kNavState);
//
// Publisher<T> and Subscriber<T> must be destroyed before their Participant.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/error.hpp"
#include "dds/guarded_type.hpp"
#include "dds/security.hpp"
#include "usv_idl/types.hpp"

namespace usv::dds {

class StopSignal;

/// Which transports a participant uses (setting USV_DDS_TRANSPORT, services' --transport).
///   kProfile ("profile", the default): those of the QoS profile - for usv_participant shared
///            memory and UDPv4 on 127.0.0.1.
///   kUdp ("udp"): UDPv4 on 127.0.0.1 only, no shared memory. In Fast DDS 2.9 a process killed
///            with SIGKILL (or by systemd's watchdog) can leave its shared-memory port a zombie
///            that the other participants keep delivering to, so that its restarted successor,
///            which reuses the port, never receives a sample (upstream eProsima/Fast-DDS#2811,
///            #5053). Over UDP a restarted process is reached afresh. usv-stack starts a
///            restarted service so; the systemd units use it always (deploy/systemd).
enum class Transport { kProfile, kUdp };

/// "profile" or "udp"; empty is "profile". Anything else: DdsError naming `setting` (e.g.
/// "USV_DDS_TRANSPORT"), the value and the choices.
Transport parse_transport(const std::string& text, const std::string& setting);
/// The transport $USV_DDS_TRANSPORT names (unset or empty: kProfile); DdsError when bad.
Transport transport_from_env();
const char* to_string(Transport transport);

struct ParticipantOptions {
  int domain_id = 0;
  /// Fast DDS XML profile file; empty = default_qos_file().
  std::string qos_file;
  /// Participant profile in that file.
  std::string participant_profile = "usv_participant";
  /// Participant name seen in discovery (the service name).
  std::string name = "usv";
  /// DDS Security (dds/security.hpp): off when `security.dir` is empty; the identity
  /// defaults to `name`.
  SecurityOptions security{};
  /// Unset: transport_from_env().
  std::optional<Transport> transport{};
};

/// The QoS file to use when none is given: $USV_QOS_FILE if set, else the source tree's
/// config/qos/usv_qos.xml.
std::string default_qos_file();

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// Registers the guarded type support of T (once) and returns its DDS type name.
  template <class T>
  std::string register_type() {
    using Support = idl::TypeSupport<T>;
    return register_type_support(
        Support::kTypeName,
        eprosima::fastdds::dds::TypeSupport(new GuardedPubSubType<typename Support::PubSubType>()));
  }
  /// Registers a type support under its own name (once); returns the name.
  std::string register_type_support(const std::string& type_name,
                                    eprosima::fastdds::dds::TypeSupport support);

  /// The topic `name` of type `type_name`, created on first use. DdsError if the name is
  /// already used with another type.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, const std::string& type_name);

  /// Checks that `profile` exists in the loaded XML as a data_writer / data_reader profile.
  void require_writer_profile(const std::string& profile) const;
  void require_reader_profile(const std::string& profile) const;

  eprosima::fastdds::dds::DomainParticipant* native() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  const std::string& qos_file() const { return qos_file_; }
  int domain_id() const { return domain_id_; }
  const std::string& name() const { return name_; }
  /// True when the participant runs with DDS Security.
  bool secured() const { return secured_; }

  /// Wakes wait_for_data(); called by every Subscriber on data arrival.
  void notify_data();
  /// Blocks until some subscriber of this participant got data since the previous call,
  /// `timeout` passes, or `stop` (if given) is requested. Returns true on data.
  bool wait_for_data(std::chrono::nanoseconds timeout, const StopSignal* stop = nullptr);

 private:
  std::string qos_file_;
  int domain_id_ = 0;
  std::string name_;
  bool secured_ = false;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::TypeSupport> types_;
  std::mutex mutex_;

  std::mutex data_mutex_;
  std::condition_variable data_cv_;
  std::uint64_t data_generation_ = 0;
  std::uint64_t waited_generation_ = 0;
};

}  // namespace usv::dds
