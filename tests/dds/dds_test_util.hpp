#pragma once
// Helpers of the DDS tests: each test process gets its own DDS domain (from its pid) so that
// parallel ctest runs never see each other; participants are loopback-only by profile.
#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "dds/domain.hpp"
#include "dds/participant.hpp"

namespace usv::dds::testing {

inline std::string qos_file() { return std::string(USV_SOURCE_DIR) + "/config/qos/usv_qos.xml"; }

inline ParticipantOptions options(const std::string& name) {
  ParticipantOptions options;
  options.domain_id = domain_id_for_this_process();
  options.qos_file = qos_file();
  options.name = name;
  return options;
}

/// Polls `condition` (calling `step` before each check) until it holds or `timeout` passes.
inline bool eventually(
    const std::function<bool()>& condition, const std::function<void()>& step = [] {},
    std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < give_up) {
    step();
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  step();
  return condition();
}

}  // namespace usv::dds::testing
