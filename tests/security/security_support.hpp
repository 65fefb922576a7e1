#pragma once
// Support for the DDS Security tests: test PKI made by deploy/security/make-test-pki.sh in
// the build tree, participant options for an identity, and two ways to look for a payload
// on the wire: in Fast DDS's shared-memory segments (/dev/shm/fastrtps_*) and in the packets
// on the loopback interface (a packet socket; needs CAP_NET_RAW, else reported unavailable).
#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.hpp"
#include "stack_support.hpp"

namespace usv::test {

/// Makes a fresh test PKI in the build tree (build/tests/security/pki-<tag>) and returns its
/// folder; throws if the script fails.
inline std::string make_test_pki(const std::string& tag) {
  const std::string dir = std::string(USV_BINARY_DIR) + "/tests/security/pki-" + tag;
  std::filesystem::remove_all(dir);
  Process script(
      {"/bin/bash", std::string(USV_SOURCE_DIR) + "/deploy/security/make-test-pki.sh", dir});
  const int code = script.wait(180s);
  if (code != 0 || !std::filesystem::exists(dir + "/permissions.smime")) {
    throw std::runtime_error("make-test-pki.sh failed (" + std::to_string(code) +
                             "): " + script.output());
  }
  return dir;
}

inline dds::ParticipantOptions secured_options(int domain, const std::string& dir,
                                               const std::string& identity) {
  return dds::ParticipantOptions{domain, kConfig + "qos/usv_qos.xml", "usv_participant",
                                 identity + "_test", dds::SecurityOptions{dir, identity}};
}
inline dds::ParticipantOptions plain_options(int domain, const std::string& name) {
  return dds::ParticipantOptions{domain, kConfig + "qos/usv_qos.xml", "usv_participant", name};
}

/// The 8 bytes of a double as they go into little-endian CDR.
inline std::string bytes_of(double value) {
  std::string b(sizeof value, '\0');
  std::memcpy(b.data(), &value, sizeof value);
  return b;
}

/// Whether any of Fast DDS's shared-memory files holds `pattern`.
inline bool shm_contains(const std::string& pattern) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it("/dev/shm", ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->path().filename().string().rfind("fastrtps_", 0) != 0) continue;
    // One read of the whole segment (a byte-wise stream iterator took ~1 s per call once the
    // suite's other tests had left a few hundred megabytes of segments).
    std::ifstream in(it->path(), std::ios::binary | std::ios::ate);
    const std::streamoff size = in.tellg();
    if (size <= 0) continue;
    std::string content(static_cast<std::size_t>(size), '\0');
    in.seekg(0);
    in.read(content.data(), size);
    content.resize(static_cast<std::size_t>(in.gcount()));
    if (content.find(pattern) != std::string::npos) return true;
  }
  return false;
}

/// Captures every packet on the loopback interface while it lives (bounded to 64 MB).
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) return;
    sockaddr_ll address{};
    address.sll_family = AF_PACKET;
    address.sll_protocol = htons(ETH_P_ALL);
    address.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
    timeval timeout{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (address.sll_ifindex == 0 ||
        ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    thread_ = std::thread([this] {
      std::vector<char> packet(65536);
      while (!stop_) {
        const ssize_t got = ::recv(fd_, packet.data(), packet.size(), 0);
        if (got <= 0) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        if (captured_.size() < (64u << 20)) captured_.append(packet.data(), got);
        ++packets_;
      }
    });
  }
  ~LoopbackCapture() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  LoopbackCapture(const LoopbackCapture&) = delete;
  LoopbackCapture& operator=(const LoopbackCapture&) = delete;

  bool available() const { return fd_ >= 0; }
  bool contains(const std::string& pattern) {
    std::lock_guard<std::mutex> lock(mutex_);
    return captured_.find(pattern) != std::string::npos;
  }
  std::size_t packets() {
    std::lock_guard<std::mutex> lock(mutex_);
    return packets_;
  }

 private:
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::string captured_;
  std::size_t packets_ = 0;
};

}  // namespace usv::test
