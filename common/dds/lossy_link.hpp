#pragma once
// A lossy link for tests of the stack (issue: 10 % loss, 20 ms jitter). The kernel's netem
// qdisc is the usual tool, but it is not always there (this project's CI kernel lacks it), so
// the same effect is made inside Fast DDS: a ChainingTransport over UDPv4 on loopback that
// drops each received datagram with probability `loss` and hands the others on after a delay
// drawn uniformly from [delay - jitter, delay + jitter] (clamped at 0), from its own thread,
// so datagrams may overtake each other as with netem. Every participant that reads
// USV_LOSSY_LINK uses it instead of the profile's transports: UDP only, no shared memory
// (shared memory would bypass any link emulation).
//
//   USV_LOSSY_LINK="LOSS,DELAY_MS,JITTER_MS[,TIME_SCALE[,SEED]]"   e.g. "0.1,20,20"
//
// TIME_SCALE multiplies the delays: the launcher passes 1/time-warp, so that the delays are
// of stack time (20 ms of stack time is 2 ms of wall time at time warp 10).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace eprosima::fastdds::rtps {
struct TransportDescriptorInterface;
}

namespace usv::dds {

struct LossyLinkSpec {
  static constexpr const char* kEnvironmentVariable = "USV_LOSSY_LINK";

  double loss = 0.0;        // probability that a datagram is dropped, 0..1
  double delay_ms = 0.0;    // mean one-way delay
  double jitter_ms = 0.0;   // the delay varies uniformly by +- this
  double time_scale = 1.0;  // delays are multiplied by this (1/time warp)
  std::uint64_t seed = 0;   // 0: drawn from the process id

  /// Parses "LOSS,DELAY_MS,JITTER_MS[,TIME_SCALE[,SEED]]"; throws std::invalid_argument naming
  /// the bad field.
  static LossyLinkSpec parse(const std::string& text);
  /// The spec in USV_LOSSY_LINK, if set and not empty (throws if it is malformed).
  static std::optional<LossyLinkSpec> from_environment();
  std::string describe() const;
};

/// A transport descriptor for a participant's user transports: the lossy link over UDPv4 on
/// 127.0.0.1 (discovery to the ports of participant ids 0..31, as the XML profile's).
std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> lossy_link_transport(
    const LossyLinkSpec& spec);

}  // namespace usv::dds
