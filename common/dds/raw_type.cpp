#include "dds/raw_type.hpp"

#include <algorithm>
#include <cstring>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

namespace usv::dds {

using eprosima::fastrtps::rtps::SerializedPayload_t;

RawPayloadType::RawPayloadType(const std::string& type_name, std::uint32_t max_bytes, bool keyed) {
  setName(type_name.c_str());
  m_typeSize = max_bytes;
  m_isGetKeyDefined = keyed;
}

bool RawPayloadType::serialize(void* data, SerializedPayload_t* payload) {
  const auto* sample = static_cast<const RawSample*>(data);
  if (sample->bytes.size() > payload->max_size) return false;
  std::copy(sample->bytes.begin(), sample->bytes.end(), payload->data);
  payload->length = static_cast<std::uint32_t>(sample->bytes.size());
  payload->encapsulation = sample->bytes.size() >= 2 && sample->bytes[1] == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool RawPayloadType::deserialize(SerializedPayload_t* payload, void* data) {
  auto* sample = static_cast<RawSample*>(data);
  sample->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawPayloadType::getSerializedSizeProvider(void* data) {
  return [data]() {
    return static_cast<std::uint32_t>(static_cast<const RawSample*>(data)->bytes.size());
  };
}

void* RawPayloadType::createData() { return new RawSample(); }

void RawPayloadType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPayloadType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;
}

RawWriter::RawWriter(Participant& participant, const std::string& topic_name,
                     const std::string& type_name, const std::string& profile)
    : participant_(participant) {
  participant_.require_writer_profile(profile);
  participant_.register_type_support(
      type_name, eprosima::fastdds::dds::TypeSupport(new RawPayloadType(type_name, 65536)));
  auto* topic = participant_.topic(topic_name, type_name);
  writer_ = participant_.publisher()->create_datawriter_with_profile(topic, profile);
  if (writer_ == nullptr) {
    throw DdsError("cannot create a raw writer on topic '" + topic_name + "'");
  }
}

RawWriter::~RawWriter() { participant_.publisher()->delete_datawriter(writer_); }

bool RawWriter::write(const std::vector<std::uint8_t>& bytes) {
  RawSample sample{bytes};
  return writer_->write(&sample);
}

int RawWriter::matched_readers() const {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

}  // namespace usv::dds
