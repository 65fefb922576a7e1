#include "dds/domain.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace usv::dds {

int domain_id_from_env(int fallback) {
  const char* text = std::getenv("USV_DDS_DOMAIN");
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > kMaxDomainId) return fallback;
  return static_cast<int>(value);
}

int domain_id_for_this_process() { return 1 + static_cast<int>(::getpid() % 200); }

}  // namespace usv::dds
