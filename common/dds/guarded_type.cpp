#include "dds/guarded_type.hpp"

namespace usv::dds::detail {

DeserializeRecord& deserialize_record() {
  thread_local DeserializeRecord record;
  return record;
}

void note_deserialize(bool ok) {
  DeserializeRecord& record = deserialize_record();
  record.any = true;
  record.last_ok = ok;
  if (!ok) ++record.failures;
}

}  // namespace usv::dds::detail
