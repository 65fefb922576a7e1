#pragma once
// A type support that cannot throw out of deserialisation.
//
// fastddsgen 2.3 deserialisers throw on malformed samples (a bad bool byte, a bad
// encapsulation header, a huge sequence length) and only catch NotEnoughMemoryException;
// Fast DDS 2.9 does not catch inside DataReader::take, so without this guard one bad sample
// on the wire kills the process, and the bad change stays in the reader's history to throw
// again on the next take (DESIGN.md section 5). GuardedPubSubType wraps the generated type:
// every exception becomes a failed deserialisation, recorded in a thread-local record that
// the guarded take of Subscriber<T> reads right after take returns (Fast DDS deserialises
// inside take, on the taking thread).
#include <cstdint>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace usv::dds {

namespace detail {

/// What the deserialisations on the current thread did since the last reset.
struct DeserializeRecord {
  std::uint64_t failures = 0;  ///< deserialisations that threw or reported failure
  bool last_ok = true;         ///< outcome of the most recent deserialisation
  bool any = false;            ///< at least one deserialisation happened
};

/// The record of the current thread; reset it before a take, read it after.
DeserializeRecord& deserialize_record();
void note_deserialize(bool ok);

}  // namespace detail

template <class GeneratedPubSubType>
class GuardedPubSubType : public GeneratedPubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool ok = false;
    try {
      ok = GeneratedPubSubType::deserialize(payload, data);
    } catch (...) {
      ok = false;
    }
    detail::note_deserialize(ok);
    return ok;
  }

  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override {
    try {
      return GeneratedPubSubType::getKey(data, handle, force_md5);
    } catch (...) {
      return false;
    }
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    try {
      return GeneratedPubSubType::serialize(data, payload);
    } catch (...) {
      return false;
    }
  }
};

}  // namespace usv::dds
