#pragma once
// A CPU wake-up latency request (Linux PM QoS, /dev/cpu_dma_latency). While one is held, the
// kernel keeps every CPU out of the idle states whose exit latency exceeds the bound, so a
// thread that a sample wakes runs within that bound. The 10 Hz chain is six such wake-ups from
// a nav sample to the jets, and on a computer with deep C-states each can cost hundreds of
// microseconds (README, Performance: the machine's floor). cyclictest holds the same request
// while it measures. The request is system-wide and lasts while its file is open: it ends with
// the object, or with the process.
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace usv::core {

class CpuLatencyRequest {
 public:
  static constexpr const char* kDevice = "/dev/cpu_dma_latency";

  /// Requests wake-ups within `max_us` microseconds (0: no idle state deeper than polling).
  /// Throws std::runtime_error naming the device and the reason (no such device, not
  /// permitted: it is root's unless a udev rule gives it to a group).
  explicit CpuLatencyRequest(int max_us) : max_us_(max_us) {
    if (max_us < 0) throw std::runtime_error("CPU latency bound must be >= 0 us");
    fd_ = ::open(kDevice, O_WRONLY | O_CLOEXEC);
    if (fd_ < 0)
      throw std::runtime_error(std::string("cannot open ") + kDevice + ": " + std::strerror(errno));
    const std::int32_t value = max_us;
    if (::write(fd_, &value, sizeof value) != static_cast<ssize_t>(sizeof value)) {
      const std::string reason = std::strerror(errno);
      ::close(fd_);
      throw std::runtime_error(std::string("cannot write ") + kDevice + ": " + reason);
    }
  }
  ~CpuLatencyRequest() {
    if (fd_ >= 0) ::close(fd_);
  }
  CpuLatencyRequest(const CpuLatencyRequest&) = delete;
  CpuLatencyRequest& operator=(const CpuLatencyRequest&) = delete;

  int max_us() const { return max_us_; }

  /// The bound in effect now, the least over every request on the machine [us] (the kernel's
  /// default, 2e9, when there is none). Throws std::runtime_error when it cannot be read.
  static int current_us() {
    const int fd = ::open(kDevice, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
      throw std::runtime_error(std::string("cannot open ") + kDevice + ": " + std::strerror(errno));
    std::int32_t value = 0;
    const ssize_t got = ::read(fd, &value, sizeof value);
    ::close(fd);
    if (got != static_cast<ssize_t>(sizeof value))
      throw std::runtime_error(std::string("cannot read ") + kDevice);
    return value;
  }

 private:
  int max_us_;
  int fd_ = -1;
};

}  // namespace usv::core
