#include "dds/stop_signal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <stdexcept>

namespace usv::dds {

namespace {
std::atomic<StopSignal*> g_instance{nullptr};
}

StopSignal::StopSignal() {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("StopSignal: cannot create a pipe");
  pipe_read_ = fds[0];
  pipe_write_ = fds[1];
  ::fcntl(pipe_write_, F_SETFL, ::fcntl(pipe_write_, F_GETFL) | O_NONBLOCK);
  ::fcntl(pipe_read_, F_SETFD, FD_CLOEXEC);
  ::fcntl(pipe_write_, F_SETFD, FD_CLOEXEC);
}

StopSignal& StopSignal::install() {
  static StopSignal* instance = [] {
    auto* created = new StopSignal();  // lives until exit: handlers may fire at any time
    g_instance.store(created);
    struct sigaction action {};
    action.sa_handler = &StopSignal::handle;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    return created;
  }();
  return *instance;
}

void StopSignal::handle(int signal_number) {
  StopSignal* self = g_instance.load();
  if (self == nullptr) return;
  const int saved_errno = errno;
  self->signal_number_.store(signal_number);
  self->request();
  errno = saved_errno;
}

void StopSignal::request() {
  // The byte stays in the pipe, so every later wait_for() returns at once.
  if (!requested_.exchange(true)) {
    const char byte = 1;
    [[maybe_unused]] const auto written = ::write(pipe_write_, &byte, 1);
  }
}

bool StopSignal::wait_for(std::chrono::nanoseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!requested()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd descriptor{pipe_read_, POLLIN, 0};
    const int ready = ::poll(&descriptor, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno != EINTR) break;
  }
  return requested();
}

}  // namespace usv::dds
