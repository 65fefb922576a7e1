// DDS Security with Fast DDS's built-in plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC) on
// a secured domain where usv-jet-gateway runs as itself (--security): who may write what, and
// that nobody else can read from or inject into the domain. The gateway reports every demand
// it received as a jet/thrust_demand with source_seq != 0 ("fresh"); a secured reader with
// the recorder's identity watches those. One gateway and one PKI serve the whole suite
// (security handshakes are slow).
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>

#include "adapter/convert.hpp"
#include "dds/clock.hpp"
#include "dds/error.hpp"
#include "dds/publisher.hpp"
#include "dds/raw_type.hpp"
#include "dds/subscriber.hpp"
#include "dds/topics.hpp"
#include "security_support.hpp"
#include "support/hang_watchdog.hpp"

namespace usv::test {
namespace {

using Clock = std::chrono::steady_clock;

// How long an attacker gets to reach the gateway. A genuine controller identity joining the
// domain reaches it well within this (AuthorisedControllerReachesTheGateway checks it).
constexpr auto kAttackWindow = 6s;

template <class T>
int matched_writers(dds::Subscriber<T>& reader) {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  reader.native()->get_subscription_matched_status(status);
  return status.total_count;
}

struct Output {
  Clock::time_point received;
  msg::ThrustDemand demand;
};

class SecuredDomain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = new std::string(make_test_pki("access"));
    domain_ = dds::domain_id_for_this_process();
    gateway_ = new Process({kBin + "usv-jet-gateway", "--scenario", kConfig + "scenarios/calm.yaml",
                            "--config", kConfig + "services/stack.yaml", "--qos",
                            kConfig + "qos/usv_qos.xml", "--domain", std::to_string(domain_),
                            "--clock", "wall", "--security", *pki_});
    monitor_ = new dds::Participant(secured_options(domain_, *pki_, "recorder"));
    dds::Subscriber<msg::ThrustDemand>::Options o;
    o.on_sample = [](const msg::ThrustDemand& d) {
      std::lock_guard<std::mutex> lock(mutex_);
      outputs_.push_back({Clock::now(), d});
    };
    jets_ = new dds::Subscriber<msg::ThrustDemand>(*monitor_, dds::topics::kJetThrustDemand, o);
  }
  static void TearDownTestSuite() {
    test::HangWatchdog watchdog(60s);
    watchdog.stage("suite teardown");
    delete jets_;
    delete monitor_;
    delete gateway_;
    delete pki_;
  }
  void SetUp() override {
    ASSERT_TRUE(gateway_->wait_for_output("TRIPPED: no demand since startup", 30s))
        << gateway_->output();
    // The secured monitor hears the gateway's 10 Hz output: the domain works.
    const auto deadline = Clock::now() + 30s;
    while (outputs_since(Clock::now() - 1s).empty() && Clock::now() < deadline) {
      std::this_thread::sleep_for(100ms);
    }
    ASSERT_FALSE(outputs_since(Clock::now() - 1s).empty())
        << "the secured monitor hears nothing from the secured gateway\n"
        << gateway_->output();
  }

  static std::vector<Output> outputs_since(Clock::time_point since) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Output> out;
    for (const auto& o : outputs_) {
      if (o.received >= since) out.push_back(o);
    }
    return out;
  }
  static std::size_t fresh_since(Clock::time_point since) {
    std::size_t n = 0;
    for (const auto& o : outputs_since(since)) n += o.demand.source_seq() != 0 ? 1 : 0;
    return n;
  }
  /// Publishes demands at 10 Hz for `duration` (or until `until` holds).
  static void inject(dds::Publisher<msg::ThrustDemand>& writer, std::chrono::milliseconds duration,
                     const std::function<bool()>& until = {}) {
    dds::WallClock clock;
    const auto end = Clock::now() + duration;
    while (Clock::now() < end && !(until && until())) {
      msg::ThrustDemand d = adapter::to_msg(control::Vector3(25.0, 0.0, 5.0), clock.now_ns(), 0);
      writer.publish(d);
      std::this_thread::sleep_for(100ms);
    }
  }

  static std::string* pki_;
  static int domain_;
  static Process* gateway_;
  static dds::Participant* monitor_;
  static dds::Subscriber<msg::ThrustDemand>* jets_;
  static std::mutex mutex_;
  static std::vector<Output> outputs_;
};

std::string* SecuredDomain::pki_ = nullptr;
int SecuredDomain::domain_ = 0;
Process* SecuredDomain::gateway_ = nullptr;
dds::Participant* SecuredDomain::monitor_ = nullptr;
dds::Subscriber<msg::ThrustDemand>* SecuredDomain::jets_ = nullptr;
std::mutex SecuredDomain::mutex_;
std::vector<Output> SecuredDomain::outputs_;

TEST_F(SecuredDomain, AuthorisedControllerReachesTheGateway) {
  const auto start = Clock::now();
  dds::Participant controller(secured_options(domain_, *pki_, "controller"));
  dds::Publisher<msg::ThrustDemand> demands(controller, dds::topics::kControlThrustDemand);
  inject(demands, 20s, [&] { return fresh_since(start) >= 5; });
  const auto reached = outputs_since(start);
  ASSERT_GE(fresh_since(start), 5u) << gateway_->output();
  Clock::time_point first = reached.back().received;
  for (const auto& o : reached) {
    if (o.demand.source_seq() != 0) first = std::min(first, o.received);
  }
  const double join_s = std::chrono::duration<double>(first - start).count();
  std::printf("a genuine controller identity reached the gateway %.2f s after joining\n", join_s);
  EXPECT_LT(join_s, std::chrono::duration<double>(kAttackWindow).count());
  EXPECT_TRUE(gateway_->wait_for_output("RE-ARMED", 5s));
}

TEST_F(SecuredDomain, UnauthenticatedParticipantCanNeitherReadNorInject) {
  const auto start = Clock::now();
  dds::Participant plain(plain_options(domain_, "unauthenticated"));
  std::atomic<int> heard{0};
  dds::Subscriber<msg::ThrustDemand>::Options o;
  o.on_sample = [&](const msg::ThrustDemand&) { ++heard; };
  dds::Subscriber<msg::ThrustDemand> jets(plain, dds::topics::kJetThrustDemand, o);
  dds::Subscriber<msg::Health> health(plain, dds::topics::kHealth);
  dds::Subscriber<msg::KeepAlive> keep_alive(plain, dds::topics::kJetKeepAlive);
  dds::Publisher<msg::ThrustDemand> demands(plain, dds::topics::kControlThrustDemand);
  inject(demands, kAttackWindow);
  EXPECT_EQ(heard.load(), 0) << "an unauthenticated reader got jet/thrust_demand";
  EXPECT_TRUE(health.take_all().empty()) << "an unauthenticated reader got health";
  EXPECT_TRUE(keep_alive.take_all().empty()) << "an unauthenticated reader got jet/keep_alive";
  EXPECT_EQ(demands.counters().matched_readers, 0);
  EXPECT_EQ(matched_writers(jets), 0);
  EXPECT_EQ(fresh_since(start), 0u) << "the gateway received an unauthenticated demand";
  // Meanwhile the gateway kept talking to the secured monitor.
  EXPECT_GE(outputs_since(start).size(), 30u);
}

// Identities of the test PKI and what each may write besides health (DESIGN.md section 2);
// every identity may read every topic.
const std::map<std::string, std::set<std::string>> kWriteRights{
    {"nav_ingest", {"nav/state"}},
    {"auv_tracker", {"auv/state"}},
    {"planner", {"plan/path"}},
    {"guidance", {"mission/state", "guidance/reference", "stinger/command"}},
    {"controller", {"control/thrust_demand"}},
    {"jet_gateway", {"jet/thrust_demand", "jet/keep_alive"}},
    {"simulator",
     {"sim/nav_raw", "sim/auv_fix", "jet/status", "stinger/state", "sim/truth", "sim/clock"}},
    {"vessel_nav", {"sim/nav_raw"}},
    {"recorder", {}},
    {"usv_stack", {}},
    {"intruder", {}},
};

TEST_F(SecuredDomain, EachIdentityMayWriteOnlyItsOwnTopicsAndReadAll) {
  // On a domain of its own (no handshakes): the local permission checks of each identity.
  const int domain = 201 + domain_ % 15;  // outside the per-process ids 1..200
  int writers = 0, refused = 0;
  for (const auto& [identity, rights] : kWriteRights) {
    SCOPED_TRACE(identity);
    dds::Participant p(secured_options(domain, *pki_, identity));
    for (const dds::TopicInfo& topic : dds::all_topics()) {
      const bool allowed = topic.name == "health" || rights.count(topic.name) != 0;
      bool created = true;
      try {
        dds::RawWriter w(p, topic.name, topic.type_name, dds::writer_profile(topic.qos),
                         topic.keyed);
      } catch (const dds::DdsError&) {
        created = false;
      }
      EXPECT_EQ(created, allowed) << identity << " writing " << topic.name;
      created ? ++writers : ++refused;
      EXPECT_NO_THROW({
        dds::RawReader r(p, topic.name, topic.type_name, dds::recorder_reader_profile(topic.qos),
                         topic.keyed);
      }) << identity
         << " reading " << topic.name;
    }
  }
  std::printf("%d writers allowed, %d refused over %zu identities\n", writers, refused,
              kWriteRights.size());
  // The rights that matter most, said once more: nobody but the controller writes the demand.
  int demand_writers = 0;
  for (const auto& [identity, rights] : kWriteRights) {
    demand_writers += rights.count("control/thrust_demand") != 0 ? 1 : 0;
  }
  EXPECT_EQ(demand_writers, 1);
}

TEST_F(SecuredDomain, AuthenticatedIdentitiesWithoutTheRightCannotWriteTheThrustDemand) {
  for (const std::string identity : {"intruder", "guidance", "jet_gateway"}) {
    SCOPED_TRACE(identity);
    dds::Participant p(secured_options(domain_, *pki_, identity));
    // The identity is genuine (its health writer is allowed) ...
    EXPECT_NO_THROW({ dds::Publisher<msg::Health> health(p, dds::topics::kHealth); });
    // ... but Fast DDS refuses it a writer on control/thrust_demand.
    EXPECT_THROW(
        { dds::Publisher<msg::ThrustDemand> demands(p, dds::topics::kControlThrustDemand); },
        dds::DdsError);
  }
}

TEST_F(SecuredDomain, GenuineIdentityWithForgedPermissionsCannotMakeTheGatewayReceive) {
  // The intruder's own certificate, but permissions to write everything signed by a rogue
  // permissions CA: its library lets it create the writer; the gateway must refuse it.
  const auto start = Clock::now();
  dds::Participant forged(secured_options(domain_, *pki_ + "/forged", "intruder"));
  dds::Publisher<msg::ThrustDemand> demands(forged, dds::topics::kControlThrustDemand);
  std::atomic<int> heard{0};
  dds::Subscriber<msg::ThrustDemand>::Options o;
  o.on_sample = [&](const msg::ThrustDemand&) { ++heard; };
  dds::Subscriber<msg::ThrustDemand> jets(forged, dds::topics::kJetThrustDemand, o);
  inject(demands, kAttackWindow);
  EXPECT_EQ(demands.counters().matched_readers, 0);
  EXPECT_EQ(fresh_since(start), 0u) << "the gateway received a demand under forged permissions";
  EXPECT_EQ(heard.load(), 0) << "forged permissions let it read jet/thrust_demand";
}

TEST_F(SecuredDomain, CertificateFromAnotherCaIsRejected) {
  // A complete kit from an unrelated CA (identity, governance, permissions to write all).
  const auto start = Clock::now();
  dds::Participant foreign(secured_options(domain_, *pki_ + "/foreign", "foreign"));
  dds::Publisher<msg::ThrustDemand> demands(foreign, dds::topics::kControlThrustDemand);
  std::atomic<int> heard{0};
  dds::Subscriber<msg::ThrustDemand>::Options o;
  o.on_sample = [&](const msg::ThrustDemand&) { ++heard; };
  dds::Subscriber<msg::ThrustDemand> jets(foreign, dds::topics::kJetThrustDemand, o);
  inject(demands, kAttackWindow);
  EXPECT_EQ(demands.counters().matched_readers, 0) << "the foreign writer matched a reader";
  EXPECT_EQ(matched_writers(jets), 0) << "the foreign reader matched a writer";
  EXPECT_EQ(heard.load(), 0);
  EXPECT_EQ(fresh_since(start), 0u) << "the gateway received a demand from a foreign identity";
}

TEST_F(SecuredDomain, PayloadsAreEncryptedOnTheWire) {
  // A demand with a recognisable value goes to the gateway and comes back from it
  // (jet/thrust_demand carries the same double) across processes. Its 8 bytes must appear
  // neither in the shared-memory segments nor in the loopback packets, while on a plain domain
  // the same check finds them (so the check can see plaintext).
  auto exchange = [&](dds::Participant& guidance, dds::Participant& controller,
                      double surge) -> std::pair<bool, bool> {
    const std::string pattern = bytes_of(surge);
    LoopbackCapture capture;
    dds::Publisher<msg::GuidanceReference> references(guidance, dds::topics::kGuidanceReference);
    dds::Publisher<msg::ThrustDemand> demands(controller, dds::topics::kControlThrustDemand);
    dds::WallClock clock;
    bool in_shm = false;
    const auto start = Clock::now();
    while (Clock::now() - start < 10s) {
      control::Reference reference;
      reference.stamp_ns = clock.now_ns();
      reference.limits = control::DemandLimits{60.0, 30.0, 60.0};
      msg::GuidanceReference r =
          adapter::to_msg(reference, mission::Phase::kApproach, mission::MissionDiagnostics{}, 0);
      references.publish(r);
      msg::ThrustDemand d =
          adapter::to_msg(control::Vector3(surge, 0.0, 0.0), reference.stamp_ns, r.seq());
      demands.publish(d);
      std::this_thread::sleep_for(100ms);
      in_shm = in_shm || shm_contains(pattern);
      if (Clock::now() - start > 3s && in_shm) break;
    }
    if (!capture.available()) std::printf("no packet capture (needs CAP_NET_RAW)\n");
    return {in_shm, capture.available() && capture.contains(pattern)};
  };

  // Secured: the stack's identities. Each stage says when it is done, and the watchdog prints
  // the stacks if the test is still running after 120 s (it takes ~15 s), so that a run that
  // stops somewhere (three did, once each, under load, at an unknown point) shows where.
  const auto start = Clock::now();
  test::HangWatchdog watchdog(120s);
  auto stage = [&watchdog](const char* what) { watchdog.stage(what); };
  dds::Participant guidance(secured_options(domain_, *pki_, "guidance"));
  dds::Participant controller(secured_options(domain_, *pki_, "controller"));
  stage("secured participants created");
  const double secret = 41.2345678901234;  // within the 60 % surge bound
  const auto [secured_shm, secured_udp] = exchange(guidance, controller, secret);
  stage("secured exchange done");
  bool echoed = false;
  for (const auto& o : outputs_since(start)) echoed = echoed || o.demand.surge_pct() == secret;
  EXPECT_TRUE(echoed) << "the gateway did not pass the demand on (nothing was exchanged)";
  EXPECT_FALSE(secured_shm) << "plaintext payload in a shared-memory segment";
  EXPECT_FALSE(secured_udp) << "plaintext payload in a loopback packet";

  // Plain: a gateway without security on another domain, the same check.
  const int plain_domain = 216 + domain_ % 15;
  Process plain_gateway({kBin + "usv-jet-gateway", "--scenario", kConfig + "scenarios/calm.yaml",
                         "--config", kConfig + "services/stack.yaml", "--qos",
                         kConfig + "qos/usv_qos.xml", "--domain", std::to_string(plain_domain),
                         "--clock", "wall"});
  ASSERT_TRUE(plain_gateway.wait_for_output("TRIPPED: no demand since startup", 30s));
  stage("plain gateway up");
  dds::Participant plain_guidance(plain_options(plain_domain, "plain_guidance"));
  dds::Participant plain_controller(plain_options(plain_domain, "plain_controller"));
  stage("plain participants created");
  const auto [plain_shm, plain_udp] = exchange(plain_guidance, plain_controller, 43.2109876543219);
  stage("plain exchange done");
  EXPECT_TRUE(plain_shm || plain_udp)
      << "on a plain domain the payload must be visible (else the check proves nothing)";
  std::printf("payload visible: secured shm %d udp %d; plain shm %d udp %d\n", secured_shm,
              secured_udp, plain_shm, plain_udp);
  stage("checks done; stopping the plain gateway and deleting the participants");
}

}  // namespace
}  // namespace usv::test
