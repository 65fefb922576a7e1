// Fuzz target: the CDR deserialisation of one IDL topic type, as the guarded take does it
// (dds::GuardedPubSubType: nothing may escape, see guarded_type.hpp), followed by the
// type's validation (dds::validation::check). The type is chosen by the environment
// variable USV_FUZZ_TYPE (e.g. "NavRaw"); each type has its own corpus in corpus/cdr/<type>.
// Properties checked beyond "no crash, no sanitizer report":
//   - a sample the validator accepts serialises again, and its bytes decode to an equal
//     sample (what a reader accepts it could forward unchanged);
//   - a sample the validator accepts has no NaN or infinity in the fields it checks (checked
//     by re-validating the round-tripped copy).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dds/guarded_type.hpp"
#include "dds/validation.hpp"
#include "fuzz_cdr_types.hpp"

namespace usv::fuzz {
namespace {

template <class T>
int fuzz_type(const std::uint8_t* data, std::size_t size) {
  using Type = dds::GuardedPubSubType<typename idl::TypeSupport<T>::PubSubType>;
  static Type type;
  // Fast DDS hands the deserialiser a payload of the received length; a payload larger
  // than the type's maximum never reaches it.
  if (size > type.m_typeSize) return 0;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  T sample;
  if (!type.deserialize(&payload, &sample)) return 0;
  const dds::validation::Verdict verdict = dds::validation::check(sample);
  if (!verdict.ok()) return 0;
  eprosima::fastrtps::rtps::SerializedPayload_t again(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &again)) {
    std::fprintf(stderr, "an accepted sample does not serialise again\n");
    std::abort();
  }
  T copy;
  if (!type.deserialize(&again, &copy) || !(copy == sample) || !dds::validation::check(copy).ok()) {
    std::fprintf(stderr, "an accepted sample does not survive a round trip\n");
    std::abort();
  }
  return 0;
}

using FuzzFunction = int (*)(const std::uint8_t*, std::size_t);
FuzzFunction selected = nullptr;

template <class T>
void select_if(const std::string& wanted, const char* name) {
  if (wanted == name) selected = &fuzz_type<T>;
}

}  // namespace
}  // namespace usv::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* env = std::getenv("USV_FUZZ_TYPE");
  const std::string wanted = env != nullptr ? env : "";
#define USV_FUZZ_SELECT(Type) usv::fuzz::select_if<usv::msg::Type>(wanted, #Type);
  USV_FUZZ_CDR_TYPES(USV_FUZZ_SELECT)
#undef USV_FUZZ_SELECT
  if (usv::fuzz::selected == nullptr) {
    std::fprintf(stderr, "set USV_FUZZ_TYPE to one of:");
#define USV_FUZZ_NAME(Type) std::fprintf(stderr, " %s", #Type);
    USV_FUZZ_CDR_TYPES(USV_FUZZ_NAME)
#undef USV_FUZZ_NAME
    std::fprintf(stderr, " (not '%s')\n", wanted.c_str());
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return usv::fuzz::selected(data, size);
}
