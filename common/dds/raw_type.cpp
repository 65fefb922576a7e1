#include "dds/raw_type.hpp"

#include <algorithm>
#include <cstring>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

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

namespace {
// Large enough for the largest bounded type (a 512-waypoint path is about 12 KiB).
constexpr std::uint32_t kMaxRawBytes = 65536;
}  // namespace

RawWriter::RawWriter(Participant& participant, const std::string& topic_name,
                     const std::string& type_name, const std::string& profile, bool keyed)
    : participant_(participant) {
  participant_.require_writer_profile(profile);
  participant_.register_type_support(
      type_name,
      eprosima::fastdds::dds::TypeSupport(new RawPayloadType(type_name, kMaxRawBytes, keyed)));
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

RawReader::RawReader(Participant& participant, const std::string& topic_name,
                     const std::string& type_name, const std::string& profile, bool keyed)
    : participant_(participant), listener_(participant) {
  participant_.require_reader_profile(profile);
  participant_.register_type_support(
      type_name,
      eprosima::fastdds::dds::TypeSupport(new RawPayloadType(type_name, kMaxRawBytes, keyed)));
  auto* topic = participant_.topic(topic_name, type_name);
  reader_ = participant_.subscriber()->create_datareader_with_profile(
      topic, profile, &listener_, eprosima::fastdds::dds::StatusMask::data_available());
  if (reader_ == nullptr) {
    throw DdsError("cannot create a raw reader on topic '" + topic_name + "'");
  }
}

RawReader::~RawReader() {
  reader_->set_listener(nullptr);
  participant_.subscriber()->delete_datareader(reader_);
}

std::vector<RawSample> RawReader::take(std::size_t max_samples) {
  std::vector<RawSample> samples;
  while (samples.size() < max_samples) {
    RawSample sample;
    eprosima::fastdds::dds::SampleInfo info;
    if (reader_->take_next_sample(&sample, &info) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      break;
    }
    if (!info.valid_data) continue;
    sample.source_stamp_ns = static_cast<std::int64_t>(info.source_timestamp.to_ns());
    samples.push_back(std::move(sample));
  }
  return samples;
}

int RawReader::matched_writers() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace usv::dds
