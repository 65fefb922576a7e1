#include "dds/lossy_link.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "core/random.hpp"

namespace usv::dds {

namespace frtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::octet;

LossyLinkSpec LossyLinkSpec::parse(const std::string& text) {
  std::vector<std::string> fields;
  std::stringstream in(text);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (fields.size() < 3 || fields.size() > 5) {
    throw std::invalid_argument("lossy link '" + text +
                                "': expected LOSS,DELAY_MS,JITTER_MS[,TIME_SCALE[,SEED]]");
  }
  auto number = [&](std::size_t i, const char* name, double lo, double hi) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(fields[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != fields[i].size() || !(value >= lo && value <= hi)) {
      throw std::invalid_argument("lossy link '" + text + "': " + name + " '" + fields[i] +
                                  "' is not a number in " + std::to_string(lo) + ".." +
                                  std::to_string(hi));
    }
    return value;
  };
  LossyLinkSpec spec;
  spec.loss = number(0, "LOSS", 0.0, 1.0);
  spec.delay_ms = number(1, "DELAY_MS", 0.0, 10000.0);
  spec.jitter_ms = number(2, "JITTER_MS", 0.0, 10000.0);
  if (fields.size() > 3) spec.time_scale = number(3, "TIME_SCALE", 1e-6, 1.0e3);
  if (fields.size() > 4) spec.seed = static_cast<std::uint64_t>(number(4, "SEED", 0.0, 1e15));
  return spec;
}

std::optional<LossyLinkSpec> LossyLinkSpec::from_environment() {
  const char* value = std::getenv(kEnvironmentVariable);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return parse(value);
}

std::string LossyLinkSpec::describe() const {
  char text[160];
  std::snprintf(text, sizeof(text), "loss %.3g, delay %.3g ms +- %.3g ms (x %.3g wall)", loss,
                delay_ms, jitter_ms, time_scale);
  return text;
}

namespace {

struct LossyLinkDescriptor final : public frtps::ChainingTransportDescriptor {
  LossyLinkDescriptor(std::shared_ptr<frtps::TransportDescriptorInterface> low,
                      const LossyLinkSpec& link)
      : ChainingTransportDescriptor(std::move(low)), spec(link) {}
  frtps::TransportInterface* create_transport() const override;
  LossyLinkSpec spec;
};

/// Drops and delays received datagrams; the survivors are handed on from one thread.
class LossyLinkTransport final : public frtps::ChainingTransport {
 public:
  explicit LossyLinkTransport(const LossyLinkDescriptor& descriptor)
      : ChainingTransport(descriptor),
        descriptor_(descriptor),
        spec_(descriptor.spec),
        random_(spec_.seed != 0 ? spec_.seed : static_cast<std::uint64_t>(::getpid()), 0x11a7),
        deliverer_([this] { deliver(); }) {}

  ~LossyLinkTransport() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    deliverer_.join();
  }

  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource, const octet* buffer,
            uint32_t size, eprosima::fastrtps::rtps::LocatorsIterator* begin,
            eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low_sender_resource->send(buffer, size, begin, end, timeout);
  }

  void receive(frtps::TransportReceiverInterface* next, const octet* buffer, uint32_t size,
               const Locator_t& local, const Locator_t& remote) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ || random_.uniform() < spec_.loss) return;
    const double delay_ms =
        std::max(0.0, spec_.delay_ms + random_.uniform(-spec_.jitter_ms, spec_.jitter_ms));
    Datagram d;
    d.due = std::chrono::steady_clock::now() +
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double, std::milli>(delay_ms * spec_.time_scale));
    d.order = next_order_++;
    d.receiver = next;
    d.bytes.assign(buffer, buffer + size);
    d.local = local;
    d.remote = remote;
    queue_.push(std::move(d));
    wake_.notify_all();
  }

  bool CloseInputChannel(const Locator_t& locator) override {
    // Nothing may be handed to a receiver that is going away: wait for a delivery in progress,
    // drop the channel's queued datagrams, and close it before the next delivery (which checks
    // that its channel is still open).
    std::lock_guard<std::mutex> delivering(deliver_mutex_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      std::priority_queue<Datagram, std::vector<Datagram>, Later> kept;
      while (!queue_.empty()) {
        Datagram d = queue_.top();
        queue_.pop();
        if (!(d.local == locator)) kept.push(std::move(d));
      }
      queue_.swap(kept);
    }
    return ChainingTransport::CloseInputChannel(locator);
  }

 private:
  struct Datagram {
    std::chrono::steady_clock::time_point due;
    std::uint64_t order = 0;
    frtps::TransportReceiverInterface* receiver = nullptr;
    std::vector<octet> bytes;
    Locator_t local, remote;
  };
  struct Later {
    bool operator()(const Datagram& a, const Datagram& b) const {
      return a.due != b.due ? a.due > b.due : a.order > b.order;
    }
  };

  void deliver() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopping_) {
      if (queue_.empty()) {
        wake_.wait(lock);
        continue;
      }
      const auto due = queue_.top().due;
      if (std::chrono::steady_clock::now() < due) {
        wake_.wait_until(lock, due);
        continue;
      }
      Datagram d = queue_.top();
      queue_.pop();
      lock.unlock();
      {
        std::lock_guard<std::mutex> delivering(deliver_mutex_);
        // Closed meanwhile (this datagram was taken before CloseInputChannel purged the rest).
        if (ChainingTransport::IsInputChannelOpen(d.local)) {
          d.receiver->OnDataReceived(d.bytes.data(), static_cast<uint32_t>(d.bytes.size()), d.local,
                                     d.remote);
        }
      }
      lock.lock();
    }
  }

  LossyLinkDescriptor descriptor_;
  LossyLinkSpec spec_;
  std::mutex mutex_;  // queue_, random_, stopping_
  std::mutex deliver_mutex_;
  std::condition_variable wake_;
  std::priority_queue<Datagram, std::vector<Datagram>, Later> queue_;
  std::uint64_t next_order_ = 0;
  core::RandomStream random_;
  bool stopping_ = false;
  std::thread deliverer_;
};

frtps::TransportInterface* LossyLinkDescriptor::create_transport() const {
  return new LossyLinkTransport(*this);
}

}  // namespace

std::shared_ptr<frtps::TransportDescriptorInterface> lossy_link_transport(
    const LossyLinkSpec& spec) {
  auto udp = std::make_shared<frtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = 32;
  return std::make_shared<LossyLinkDescriptor>(udp, spec);
}

}  // namespace usv::dds
