#include "adapter/systemd_notify.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace usv::adapter {

SystemdNotifier::SystemdNotifier(std::string socket_path,
                                 std::chrono::microseconds watchdog_timeout)
    : socket_path_(std::move(socket_path)),
      watchdog_timeout_(watchdog_timeout.count() > 0 ? watchdog_timeout
                                                     : std::chrono::microseconds{0}) {}

SystemdNotifier SystemdNotifier::from_environment() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  if (socket == nullptr || *socket == '\0') return {};
  std::chrono::microseconds timeout{0};
  const char* usec = std::getenv("WATCHDOG_USEC");
  const char* pid = std::getenv("WATCHDOG_PID");
  const bool for_this_process =
      pid == nullptr || *pid == '\0' || std::strtoll(pid, nullptr, 10) == ::getpid();
  if (usec != nullptr && for_this_process) {
    char* end = nullptr;
    const long long value = std::strtoll(usec, &end, 10);
    if (end != usec && *end == '\0' && value > 0) timeout = std::chrono::microseconds{value};
  }
  return SystemdNotifier(socket, timeout);
}

bool SystemdNotifier::ready(const std::string& status) {
  return send(status.empty() ? "READY=1" : "READY=1\nSTATUS=" + status);
}

bool SystemdNotifier::stopping() { return send("STOPPING=1"); }

bool SystemdNotifier::keep_alive(Clock::time_point now) {
  if (!enabled() || watchdog_timeout_.count() == 0) return false;
  if (pinged_ && now - last_ping_ < watchdog_interval()) return false;
  // A failed ping is retried at the next call rather than an interval later.
  if (!send("WATCHDOG=1")) return false;
  pinged_ = true;
  last_ping_ = now;
  return true;
}

bool SystemdNotifier::send(const std::string& state) {
  if (!enabled()) return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  // "@name" is the abstract namespace: a leading NUL, and the length counts exactly the name.
  const bool abstract = socket_path_[0] == '@';
  if (socket_path_.size() >= sizeof(address.sun_path)) {
    last_error_ = "NOTIFY_SOCKET '" + socket_path_ + "' is longer than a socket address";
    return false;
  }
  if (socket_path_[0] != '/' && !abstract) {
    last_error_ = "NOTIFY_SOCKET '" + socket_path_ + "' is neither a path nor @abstract";
    return false;
  }
  std::memcpy(address.sun_path, socket_path_.data(), socket_path_.size());
  if (abstract) address.sun_path[0] = '\0';
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_path_.size() +
                                             (abstract ? 0 : 1));
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    last_error_ = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  const ssize_t sent = ::sendto(fd, state.data(), state.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                                reinterpret_cast<const sockaddr*>(&address), length);
  const int send_errno = errno;
  ::close(fd);
  if (sent != static_cast<ssize_t>(state.size())) {
    last_error_ = "sending to NOTIFY_SOCKET '" + socket_path_ +
                  "': " + (sent < 0 ? std::strerror(send_errno) : "short write");
    return false;
  }
  return true;
}

}  // namespace usv::adapter
