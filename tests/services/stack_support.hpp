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

#include "adapter/recording.hpp"
#include "dds/domain.hpp"
#include "mcap/mcap.hpp"
#include "support/child_process.hpp"
#include "usv_idl/types.hpp"

namespace usv::test {

using namespace std::chrono_literals;

inline const std::string kBin = std::string(USV_BINARY_DIR) + "/bin/";
inline const std::string kConfig = std::string(USV_SOURCE_DIR) + "/config/";

using adapter::decode;
using adapter::read_recording;
using adapter::Recording;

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
/// of the guidance/reference that demand came from (the reference of the demand's stamp); a
/// watchdog output (source_seq 0) within the bounds of the newest fresh one. Holds across
/// restarted services. Returns "" or the first violation.
std::string demands_outside_bounds(const Recording& recording, std::size_t& checked);

}  // namespace usv::test
