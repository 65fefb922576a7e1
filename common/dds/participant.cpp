#include "dds/participant.hpp"

#include <cstdlib>
#include <fstream>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/domain.hpp"
#include "dds/lossy_link.hpp"
#include "dds/stop_signal.hpp"

namespace usv::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string default_qos_file() {
  const char* from_env = std::getenv("USV_QOS_FILE");
  if (from_env != nullptr && *from_env != '\0') return from_env;
  return USV_DEFAULT_QOS_FILE;
}

Transport parse_transport(const std::string& text, const std::string& setting) {
  if (text.empty() || text == "profile") return Transport::kProfile;
  if (text == "udp") return Transport::kUdp;
  throw DdsError(setting + " = '" + text +
                 "' is not a transport: expected 'profile' (the QoS profile's: shared memory "
                 "and UDP on loopback) or 'udp' (UDP on loopback only, no shared memory)");
}

Transport transport_from_env() {
  const char* value = std::getenv("USV_DDS_TRANSPORT");
  return parse_transport(value == nullptr ? "" : value, "USV_DDS_TRANSPORT");
}

const char* to_string(Transport transport) {
  return transport == Transport::kUdp ? "udp" : "profile";
}

Participant::Participant(const ParticipantOptions& options)
    : qos_file_(options.qos_file.empty() ? default_qos_file() : options.qos_file),
      domain_id_(options.domain_id),
      name_(options.name) {
  if (domain_id_ < 0 || domain_id_ > kMaxDomainId) {
    throw DdsError("DDS domain id " + std::to_string(domain_id_) + " is outside 0.." +
                   std::to_string(kMaxDomainId));
  }
  if (!std::ifstream(qos_file_).good()) {
    throw DdsError("cannot read the QoS profile file '" + qos_file_ + "'");
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(qos_file_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile file '" + qos_file_ + "' is not valid Fast DDS XML");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile file '" + qos_file_ + "' has no participant profile '" +
                   options.participant_profile + "'");
  }
  qos.name(name_);
  if (!options.security.dir.empty()) {
    const std::string identity =
        options.security.identity.empty() ? name_ : options.security.identity;
    add_security_properties(options.security.dir, identity, qos.properties());
    secured_ = true;
  }
  // Transport::kUdp: loopback UDP only, no shared memory (why: participant.hpp).
  if ((options.transport ? *options.transport : transport_from_env()) == Transport::kUdp) {
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    udp->maxInitialPeersRange = 32;
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(udp);
    qos.transport().use_builtin_transports = false;
  }
  if (const auto link = LossyLinkSpec::from_environment()) {
    // Tests of a lossy link: UDP through the link emulation only, no shared memory.
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(lossy_link_transport(*link));
    qos.transport().use_builtin_transports = false;
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id_), qos);
  if (participant_ == nullptr) {
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(domain_id_) +
                   " with profile '" + options.participant_profile + "' of '" + qos_file_ + "'" +
                   (secured_ ? " with the DDS Security material of '" + options.security.dir +
                                   "' (Fast DDS logs why above)"
                             : std::string()));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the DDS publisher/subscriber of participant '" + name_ + "'");
  }
}

Participant::~Participant() {
  // Contained entities first (readers, writers, publisher, subscriber, topics), then the
  // participant itself.
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::string Participant::register_type_support(const std::string& type_name,
                                               fdds::TypeSupport support) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (types_.count(type_name) != 0) return type_name;
  if (support.get_type_name() != type_name) {
    throw DdsError("type support named '" + support.get_type_name() + "' registered as '" +
                   type_name + "'");
  }
  if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register DDS type '" + type_name + "'");
  }
  types_.emplace(type_name, support);
  return type_name;
}

fdds::Topic* Participant::topic(const std::string& name, const std::string& type_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = topics_.find(name);
  if (found != topics_.end()) {
    if (found->second->get_type_name() != type_name) {
      throw DdsError("topic '" + name + "' is of type '" + found->second->get_type_name() +
                     "', not '" + type_name + "'");
    }
    return found->second;
  }
  fdds::Topic* created = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) {
    throw DdsError("cannot create topic '" + name + "' of type '" + type_name + "'");
  }
  topics_.emplace(name, created);
  return created;
}

void Participant::require_writer_profile(const std::string& profile) const {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile file '" + qos_file_ + "' has no data_writer profile '" + profile +
                   "'");
  }
}

void Participant::require_reader_profile(const std::string& profile) const {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile file '" + qos_file_ + "' has no data_reader profile '" + profile +
                   "'");
  }
}

void Participant::notify_data() {
  {
    std::lock_guard<std::mutex> lock(data_mutex_);
    ++data_generation_;
  }
  data_cv_.notify_all();
}

bool Participant::wait_for_data(std::chrono::nanoseconds timeout, const StopSignal* stop) {
  // Waits in slices so that a stop request (set from a signal handler, which cannot notify
  // a condition variable) is seen within one slice.
  constexpr std::chrono::milliseconds kSlice{20};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(data_mutex_);
  while (data_generation_ == waited_generation_) {
    if (stop != nullptr && stop->requested()) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    data_cv_.wait_until(lock, std::min(deadline, now + kSlice));
  }
  waited_generation_ = data_generation_;
  return true;
}

}  // namespace usv::dds
