// The systemd notification client (services/adapter/systemd_notify.hpp) against a datagram
// socket the test creates in systemd's place: the datagrams it sends, its watchdog pacing,
// the environment it reads, failures that must not throw; and a real service under it: READY,
// watchdog pings from the compute loop that stop while the fault-injection trap holds the
// loop (so systemd would restart the hung service) and resume when released, STOPPING on a
// clean stop. And the transport setting the units pass (USV_DDS_TRANSPORT) is validated.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "adapter/systemd_notify.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

using adapter::SystemdNotifier;
using Clock = SystemdNotifier::Clock;

/// A bound AF_UNIX datagram socket, as systemd's notification socket: a file in a fresh
/// temporary folder, or a name in the abstract namespace.
class NotifySocket {
 public:
  explicit NotifySocket(bool abstract) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    socklen_t length = 0;
    if (abstract) {
      name_ = "@usv-notify-test-" + std::to_string(::getpid());
      std::memcpy(address.sun_path + 1, name_.data() + 1, name_.size() - 1);
      length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + name_.size());
    } else {
      std::string folder = (std::filesystem::temp_directory_path() / "usv-notify-XXXXXX").string();
      if (::mkdtemp(folder.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
      folder_ = folder;
      name_ = folder + "/notify";
      std::memcpy(address.sun_path, name_.c_str(), name_.size() + 1);
      length = static_cast<socklen_t>(sizeof(address));
    }
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), length) != 0) {
      throw std::runtime_error("cannot bind the notification socket " + name_);
    }
  }
  ~NotifySocket() {
    ::close(fd_);
    if (!folder_.empty()) std::filesystem::remove_all(folder_);
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  /// What NOTIFY_SOCKET holds.
  const std::string& address() const { return name_; }
  /// Removes the socket file: nobody listens at the address any more.
  void unlink() { std::filesystem::remove(name_); }

  /// The next datagram, or nullopt after `timeout`.
  std::optional<std::string> receive(std::chrono::milliseconds timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    char buffer[4096];
    const ssize_t got = ::recv(fd_, buffer, sizeof buffer, 0);
    if (got < 0) return std::nullopt;
    return std::string(buffer, static_cast<std::size_t>(got));
  }
  /// Every datagram that arrives within `window`.
  std::vector<std::string> receive_for(std::chrono::milliseconds window) {
    std::vector<std::string> all;
    const auto end = std::chrono::steady_clock::now() + window;
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      if (auto datagram = receive(left)) all.push_back(*datagram);
    }
    return all;
  }

 private:
  int fd_ = -1;
  std::string name_;
  std::string folder_;
};

/// Sets environment variables for the lifetime of the object (restored after).
class ScopedEnvironment {
 public:
  void set(const std::string& name, const std::string& value) {
    remember(name);
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  void unset(const std::string& name) {
    remember(name);
    ::unsetenv(name.c_str());
  }
  ~ScopedEnvironment() {
    for (const auto& [name, value] : saved_) {
      if (value)
        ::setenv(name.c_str(), value->c_str(), 1);
      else
        ::unsetenv(name.c_str());
    }
  }

 private:
  void remember(const std::string& name) {
    const char* old = std::getenv(name.c_str());
    saved_.emplace_back(name, old ? std::optional<std::string>(old) : std::nullopt);
  }
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

std::size_t count(const std::vector<std::string>& datagrams, const std::string& text) {
  std::size_t n = 0;
  for (const auto& d : datagrams) n += d.find(text) != std::string::npos ? 1 : 0;
  return n;
}

TEST(SystemdNotifier, DoesNothingWithoutNotifySocket) {
  ScopedEnvironment env;
  env.unset("NOTIFY_SOCKET");
  env.set("WATCHDOG_USEC", "1000000");
  SystemdNotifier notifier = SystemdNotifier::from_environment();
  EXPECT_FALSE(notifier.enabled());
  EXPECT_FALSE(notifier.ready());
  EXPECT_FALSE(notifier.keep_alive(Clock::now()));
  EXPECT_EQ(notifier.last_error(), "");
}

TEST(SystemdNotifier, SendsReadyStatusAndStoppingToAFilesystemSocket) {
  NotifySocket socket(false);
  SystemdNotifier notifier(socket.address(), std::chrono::microseconds{0});
  ASSERT_TRUE(notifier.ready("controller: compute loop running"));
  EXPECT_EQ(socket.receive(1000ms).value_or(""),
            "READY=1\nSTATUS=controller: compute loop running");
  ASSERT_TRUE(notifier.stopping());
  EXPECT_EQ(socket.receive(1000ms).value_or(""), "STOPPING=1");
  // No watchdog configured: no pings at all.
  EXPECT_FALSE(notifier.keep_alive(Clock::now()));
  EXPECT_FALSE(socket.receive(50ms));
}

TEST(SystemdNotifier, ReachesAnAbstractNamespaceSocket) {
  NotifySocket socket(true);
  ASSERT_EQ(socket.address()[0], '@');
  SystemdNotifier notifier(socket.address(), std::chrono::microseconds{0});
  ASSERT_TRUE(notifier.ready()) << notifier.last_error();
  EXPECT_EQ(socket.receive(1000ms).value_or(""), "READY=1");
}

TEST(SystemdNotifier, PingsTheWatchdogAtAQuarterOfItsTimeout) {
  NotifySocket socket(false);
  SystemdNotifier notifier(socket.address(), std::chrono::microseconds{2'000'000});
  EXPECT_EQ(notifier.watchdog_interval(), 500ms);
  const Clock::time_point t0{};
  EXPECT_TRUE(notifier.keep_alive(t0 + 10s));  // the first call pings
  EXPECT_FALSE(notifier.keep_alive(t0 + 10s + 499ms));
  EXPECT_TRUE(notifier.keep_alive(t0 + 10s + 500ms));
  EXPECT_FALSE(notifier.keep_alive(t0 + 10s + 600ms));
  EXPECT_TRUE(notifier.keep_alive(t0 + 12s));
  const auto datagrams = socket.receive_for(200ms);
  EXPECT_EQ(datagrams, std::vector<std::string>(3, "WATCHDOG=1"));
}

TEST(SystemdNotifier, ReadsTheWatchdogOfThisProcessFromTheEnvironment) {
  NotifySocket socket(false);
  ScopedEnvironment env;
  env.set("NOTIFY_SOCKET", socket.address());
  env.set("WATCHDOG_USEC", "3000000");
  env.set("WATCHDOG_PID", std::to_string(::getpid()));
  SystemdNotifier mine = SystemdNotifier::from_environment();
  EXPECT_TRUE(mine.enabled());
  EXPECT_EQ(mine.socket_path(), socket.address());
  EXPECT_EQ(mine.watchdog_timeout(), 3s);
  // The variables inherited from a parent that systemd watches: notify, but never ping.
  env.set("WATCHDOG_PID", std::to_string(::getpid() + 1));
  SystemdNotifier inherited = SystemdNotifier::from_environment();
  EXPECT_TRUE(inherited.enabled());
  EXPECT_EQ(inherited.watchdog_timeout().count(), 0);
  EXPECT_FALSE(inherited.keep_alive(Clock::now()));
  // A malformed timeout is no watchdog rather than a random one.
  env.set("WATCHDOG_PID", std::to_string(::getpid()));
  env.set("WATCHDOG_USEC", "3s");
  EXPECT_EQ(SystemdNotifier::from_environment().watchdog_timeout().count(), 0);
}

TEST(SystemdNotifier, FailuresAreReportedNotThrown) {
  NotifySocket socket(false);
  SystemdNotifier notifier(socket.address(), std::chrono::microseconds{1'000'000});
  socket.unlink();  // nobody listens any more
  EXPECT_FALSE(notifier.keep_alive(Clock::now()));
  EXPECT_NE(notifier.last_error().find(socket.address()), std::string::npos)
      << notifier.last_error();
  SystemdNotifier too_long("/" + std::string(200, 'x'), std::chrono::microseconds{0});
  EXPECT_FALSE(too_long.ready());
  EXPECT_NE(too_long.last_error().find("longer than a socket address"), std::string::npos);
  SystemdNotifier relative("notify", std::chrono::microseconds{0});
  EXPECT_FALSE(relative.ready());
  EXPECT_NE(relative.last_error(), "");
}

// A real service under "systemd": usv-jet-gateway alone on the wall clock, with a watchdog
// of 0.4 s (pings every 0.1 s). The trap (SIGUSR1) holds its compute loop: the pings stop
// (systemd would kill and restart it after WatchdogSec) until SIGUSR2 releases it.
TEST(SystemdNotifyService, WatchdogPingsComeFromTheComputeLoopAndStopWhileItIsTrapped) {
  NotifySocket socket(false);
  ScopedEnvironment env;
  env.set("NOTIFY_SOCKET", socket.address());
  env.set("WATCHDOG_USEC", "400000");
  env.unset("WATCHDOG_PID");  // as systemd sets it for the main process, which we cannot know
  Process gateway(
      {kBin + "usv-jet-gateway", "--scenario", kConfig + "scenarios/calm.yaml", "--config",
       kConfig + "services/stack.yaml", "--qos", kConfig + "qos/usv_qos.xml", "--domain",
       std::to_string(dds::domain_id_for_this_process()), "--clock", "wall", "--fault-injection"});
  std::optional<std::string> first;
  for (int i = 0; i < 50 && !first; ++i) first = socket.receive(200ms);
  ASSERT_TRUE(first) << gateway.output();
  EXPECT_EQ(first->rfind("READY=1\nSTATUS=jet_gateway", 0), 0u) << *first;
  // Running: about ten pings a second (one a 0.1 s), never a gap near the 0.4 s timeout.
  const auto running = socket.receive_for(1000ms);
  EXPECT_GE(count(running, "WATCHDOG=1"), 5u);

  gateway.signal(SIGUSR1);
  ASSERT_TRUE(gateway.wait_for_output("FAULT INJECTION: compute loop held", 2s));
  socket.receive_for(150ms);  // a ping already on its way when the trap closed
  const auto trapped = socket.receive_for(1500ms);
  EXPECT_EQ(count(trapped, "WATCHDOG=1"), 0u) << "pings while the compute loop is held";

  gateway.signal(SIGUSR2);
  const auto released = socket.receive_for(1000ms);
  EXPECT_GE(count(released, "WATCHDOG=1"), 5u);

  gateway.signal(SIGTERM);
  EXPECT_EQ(gateway.wait(10s), 0);
  const auto after = socket.receive_for(200ms);
  EXPECT_EQ(count(after, "STOPPING=1"), 1u);
}

// The units' other setting: a bad USV_DDS_TRANSPORT stops a service at startup with an error
// naming the setting and the value (systemd logs it; no participant on a guessed transport).
TEST(ServiceTransportSetting, ABadValueStopsTheServiceWithAClearError) {
  ScopedEnvironment env;
  env.set("USV_DDS_TRANSPORT", "shm-only");
  Process gateway({kBin + "usv-jet-gateway", "--scenario", kConfig + "scenarios/calm.yaml",
                   "--config", kConfig + "services/stack.yaml", "--qos",
                   kConfig + "qos/usv_qos.xml", "--domain",
                   std::to_string(dds::domain_id_for_this_process()), "--clock", "wall"});
  EXPECT_EQ(gateway.wait(20s), 1);
  const std::string output = gateway.output();
  EXPECT_NE(output.find("configuration error"), std::string::npos) << output;
  EXPECT_NE(output.find("USV_DDS_TRANSPORT"), std::string::npos) << output;
  EXPECT_NE(output.find("'shm-only'"), std::string::npos) << output;
}

}  // namespace
}  // namespace usv::test
