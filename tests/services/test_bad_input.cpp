// Bad input at every reader of every service (issue: reliability). Each service runs alone as
// a process on the wall clock; this test puts raw CDR on each topic the service reads, as a
// buggy or hostile writer would: malformed CDR (truncated, wrong encapsulation, absurd
// string/sequence lengths), NaN and infinities, out-of-range values, stamps from the future
// and the far past, repeated and decreasing sequence numbers, and position / AUV-fix jumps.
// The service's health report must count each kind (rej_* counters, jump counters), the
// service must keep reporting afterwards, and it must stop cleanly (exit 0) on SIGTERM.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "dds/clock.hpp"
#include "dds/participant.hpp"
#include "dds/publisher.hpp"
#include "dds/raw_type.hpp"
#include "dds/reader_status.hpp"
#include "dds/subscriber.hpp"
#include "dds/topics.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr core::TimeNs kHour = 3600 * core::kNsPerSecond;

template <class T>
std::vector<std::uint8_t> serialized(T sample) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

/// What to break in a sample of type T. Offsets are into the CDR body (after the 4-byte
/// encapsulation header) of a string or sequence length; -1 = the type has none.
template <class T>
struct Breakage {
  std::vector<std::function<void(T&)>> non_finite;
  std::vector<std::function<void(T&)>> out_of_range;
  int length_offset = -1;
  bool time_checked = true;  // the reader checks stamps against its clock
  bool age_checked = true;   // ... also their age (control topics)
};

/// The health reports of one service, as the test sees them.
class HealthWatch {
 public:
  HealthWatch(dds::Participant& participant, std::string service) : service_(std::move(service)) {
    dds::Subscriber<msg::Health>::Options o;
    o.on_sample = [this](const msg::Health& h) {
      if (h.service().to_string() != service_) return;
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = h;
      ++reports_;
    };
    reader_ = std::make_unique<dds::Subscriber<msg::Health>>(participant, dds::topics::kHealth, o);
  }
  std::uint64_t counter(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!latest_) return 0;
    for (const auto& c : latest_->counters()) {
      if (c.name().to_string() == name) return c.value();
    }
    return 0;
  }
  std::uint64_t rejected() {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_ ? latest_->rejected_samples() : 0;
  }
  std::uint64_t reports() {
    std::lock_guard<std::mutex> lock(mutex_);
    return reports_;
  }
  std::string summary() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!latest_) return "no health report";
    std::string out = "rejected " + std::to_string(latest_->rejected_samples()) + ":";
    for (const auto& c : latest_->counters()) {
      out += " " + c.name().to_string() + "=" + std::to_string(c.value());
    }
    return out;
  }

 private:
  std::string service_;
  std::mutex mutex_;
  std::optional<msg::Health> latest_;
  std::uint64_t reports_ = 0;
  std::unique_ptr<dds::Subscriber<msg::Health>> reader_;
};

class BadInputTest : public ::testing::Test {
 protected:
  void start(const std::string& service, std::vector<std::string> extra = {}) {
    service_ = service;
    domain_ = dds::domain_id_for_this_process();
    std::vector<std::string> args{kBin + "usv-" + dashed(service),
                                  "--scenario",
                                  kConfig + "scenarios/calm.yaml",
                                  "--config",
                                  kConfig + "services/stack.yaml",
                                  "--qos",
                                  kConfig + "qos/usv_qos.xml",
                                  "--domain",
                                  std::to_string(domain_),
                                  "--clock",
                                  "wall"};
    args.insert(args.end(), extra.begin(), extra.end());
    process_ = std::make_unique<Process>(args);
    injector_ = std::make_unique<dds::Participant>(
        dds::ParticipantOptions{domain_, kConfig + "qos/usv_qos.xml", "usv_participant", "bad"});
    observer_ = std::make_unique<dds::Participant>(
        dds::ParticipantOptions{domain_, kConfig + "qos/usv_qos.xml", "usv_participant", "obs"});
    health_ = std::make_unique<HealthWatch>(*observer_, service);
    ASSERT_TRUE(eventually([&] { return health_->reports() > 0; }, 30s)) << process_->output();
  }

  /// Writes every breakage of `good` onto `topic` (three rounds), expecting each kind.
  template <class T>
  void inject(const dds::TopicSpec<T>& topic, T good, const Breakage<T>& breakage,
              const std::function<core::TimeNs()>& now) {
    const dds::TopicInfo* info = nullptr;
    for (const auto& t : dds::all_topics()) {
      if (t.name == topic.name) info = &t;
    }
    ASSERT_NE(info, nullptr);
    dds::RawWriter writer(*injector_, info->name, info->type_name, dds::writer_profile(info->qos),
                          info->keyed);
    ASSERT_TRUE(eventually([&] { return writer.matched_readers() >= 1; }, 20s))
        << "the service does not read " << topic.name;
    std::this_thread::sleep_for(200ms);  // let the service's side see the match too
    for (int round = 0; round < 3; ++round) {
      // Each payload with the kind it must be counted as (none: a good sample).
      std::vector<std::pair<std::vector<std::uint8_t>, std::optional<dds::RejectKind>>> payloads;
      auto fresh = [&] {
        T s = good;
        s.stamp_ns(now());
        s.seq(next_seq_++);
        return s;
      };
      // A good sample first (it starts a simulated clock), then malformed CDR.
      payloads.push_back({serialized(fresh()), std::nullopt});
      const std::vector<std::uint8_t> bytes = serialized(fresh());
      payloads.push_back({{bytes.begin(), bytes.begin() + 7}, dds::RejectKind::kUndecodable});
      std::vector<std::uint8_t> encapsulation = serialized(fresh());
      encapsulation[0] = 0x7f;
      encapsulation[1] = 0x7f;
      payloads.push_back({encapsulation, dds::RejectKind::kUndecodable});
      if (breakage.length_offset >= 0) {
        std::vector<std::uint8_t> length = serialized(fresh());
        const std::size_t at = 4 + static_cast<std::size_t>(breakage.length_offset);
        std::uint32_t original = 0;
        std::memcpy(&original, &length[at], 4);
        EXPECT_LT(original, 600u) << "not a length field at " << at;
        const std::uint32_t huge = 0xfffffff0u;
        std::memcpy(&length[at], &huge, 4);
        payloads.push_back({length, dds::RejectKind::kUndecodable});
      }
      // Values.
      for (const auto& breaker : breakage.non_finite) {
        T s = fresh();
        breaker(s);
        payloads.push_back({serialized(s), dds::RejectKind::kNonFinite});
      }
      for (const auto& breaker : breakage.out_of_range) {
        T s = fresh();
        breaker(s);
        payloads.push_back({serialized(s), dds::RejectKind::kOutOfRange});
      }
      // Stamps.
      if (breakage.time_checked) {
        T s = fresh();
        s.stamp_ns(now() + kHour);
        payloads.push_back({serialized(s), dds::RejectKind::kStampFuture});
      }
      if (breakage.age_checked) {
        T s = fresh();
        s.stamp_ns(now() - kHour);
        payloads.push_back({serialized(s), dds::RejectKind::kStampPast});
      }
      // Sequence numbers: a good sample, the same again, an older one.
      T accepted = fresh();
      payloads.push_back({serialized(accepted), std::nullopt});
      payloads.push_back({serialized(accepted), dds::RejectKind::kSeqRepeated});
      T older = accepted;
      older.seq(accepted.seq() - 1);
      payloads.push_back({serialized(older), dds::RejectKind::kSeqDecreasing});
      for (const auto& [payload, kind] : payloads) {
        ASSERT_TRUE(writer.write(payload));
        if (kind) expected_.insert(*kind);
        // Keep-last-1 readers: give the service time to take each sample.
        std::this_thread::sleep_for(pacing_);
      }
    }
  }

  /// Waits until health counts every expected kind and the named counters, then checks
  /// that the service lives on and stops cleanly.
  void expect_counted_and_alive(const std::map<std::string, std::uint64_t>& more = {}) {
    auto counted = [&] {
      for (const dds::RejectKind kind : expected_) {
        if (health_->counter(dds::to_string(kind)) == 0) return false;
      }
      for (const auto& [name, at_least] : more) {
        if (health_->counter(name) < at_least) return false;
      }
      return health_->rejected() > 0;
    };
    EXPECT_TRUE(eventually(counted, 15s)) << health_->summary() << "\n" << process_->output();
    for (const dds::RejectKind kind : expected_) {
      EXPECT_GT(health_->counter(dds::to_string(kind)), 0u)
          << dds::to_string(kind) << " not counted: " << health_->summary();
    }
    const std::uint64_t reports = health_->reports();
    EXPECT_TRUE(eventually([&] { return health_->reports() > reports + 1; }, 10s))
        << "no more health reports: the service died?\n"
        << process_->output();
    process_->signal(SIGTERM);
    EXPECT_EQ(process_->wait(15s), 0) << process_->output();
    std::printf("%s: %s\n", service_.c_str(), health_->summary().c_str());
  }

  static bool eventually(const std::function<bool()>& condition,
                         std::chrono::milliseconds timeout) {
    const auto give_up = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < give_up) {
      if (condition()) return true;
      std::this_thread::sleep_for(20ms);
    }
    return condition();
  }
  static std::string dashed(std::string name) {
    for (char& c : name) {
      if (c == '_') c = '-';
    }
    return name;
  }
  core::TimeNs wall_now() const { return clock_.now_ns(); }

  std::string service_;
  int domain_ = 0;
  std::uint64_t next_seq_ = 1000;
  std::chrono::milliseconds pacing_{25};
  std::set<dds::RejectKind> expected_;
  dds::WallClock clock_;
  std::unique_ptr<Process> process_;
  std::unique_ptr<dds::Participant> injector_;
  std::unique_ptr<dds::Participant> observer_;
  std::unique_ptr<HealthWatch> health_;
};

// ---- good samples and what to break in them, per type ----

msg::NavRaw good_nav_raw() {
  msg::NavRaw s;
  s.latitude_deg(59.4301);
  s.longitude_deg(10.5001);
  s.heading_rad(0.3);
  s.u_mps(1.0);
  s.fix(msg::FIX_RTK);
  s.position_std_m(0.02);
  return s;
}
Breakage<msg::NavRaw> nav_raw_breakage() {
  Breakage<msg::NavRaw> b;
  b.non_finite = {[](msg::NavRaw& s) { s.latitude_deg(kNaN); },
                  [](msg::NavRaw& s) { s.u_mps(kInf); }, [](msg::NavRaw& s) { s.r_radps(-kInf); }};
  b.out_of_range = {[](msg::NavRaw& s) { s.latitude_deg(91.0); },
                    [](msg::NavRaw& s) { s.v_mps(400.0); },
                    [](msg::NavRaw& s) { s.fix(static_cast<msg::FixStatus>(77)); }};
  return b;
}
msg::NavState good_nav_state() {
  msg::NavState s;
  s.x_m(-80.0);
  s.y_m(20.0);
  s.u_mps(1.0);
  s.position_valid(true);
  s.heading_valid(true);
  s.velocity_valid(true);
  s.origin_latitude_deg(59.43);
  s.origin_longitude_deg(10.5);
  return s;
}
Breakage<msg::NavState> nav_state_breakage() {
  Breakage<msg::NavState> b;
  b.non_finite = {[](msg::NavState& s) { s.x_m(kNaN); }, [](msg::NavState& s) { s.psi_rad(kInf); }};
  b.out_of_range = {[](msg::NavState& s) { s.y_m(-5.0e7); },
                    [](msg::NavState& s) { s.r_radps(30.0); }};
  return b;
}
msg::AuvFix good_auv_fix() {
  msg::AuvFix s;
  s.latitude_deg(59.43);
  s.longitude_deg(10.5);
  s.heading_valid(true);
  return s;
}
Breakage<msg::AuvFix> auv_fix_breakage() {
  Breakage<msg::AuvFix> b;
  b.non_finite = {[](msg::AuvFix& s) { s.longitude_deg(kNaN); },
                  [](msg::AuvFix& s) { s.heading_rad(-kInf); }};
  b.out_of_range = {[](msg::AuvFix& s) { s.latitude_deg(-100.0); }};
  b.age_checked = false;  // event topic
  return b;
}
msg::AuvState good_auv_state() {
  msg::AuvState s;
  s.pose().x_m(1.0);
  s.valid(true);
  return s;
}
Breakage<msg::AuvState> auv_state_breakage() {
  Breakage<msg::AuvState> b;
  b.non_finite = {[](msg::AuvState& s) { s.pose().psi_rad(kNaN); },
                  [](msg::AuvState& s) { s.velocity_north_mps(kInf); }};
  b.out_of_range = {[](msg::AuvState& s) { s.fix_age_ns(-5); },
                    [](msg::AuvState& s) { s.pose().x_m(1e9); }};
  return b;
}
msg::DemandBounds near_auv_bounds() {
  msg::DemandBounds d;
  d.surge_min_pct(-60);
  d.surge_max_pct(60);
  d.sway_min_pct(-30);
  d.sway_max_pct(30);
  d.yaw_min_pct(-60);
  d.yaw_max_pct(60);
  return d;
}
msg::GuidanceReference good_reference() {
  msg::GuidanceReference s;
  s.phase(msg::APPROACH);
  s.guidance_law("approach");
  s.control_mode("pid_heading");
  s.surge_speed_ref_mps(1.0);
  s.bounds(near_auv_bounds());
  return s;
}
Breakage<msg::GuidanceReference> reference_breakage() {
  Breakage<msg::GuidanceReference> b;
  b.non_finite = {[](msg::GuidanceReference& s) { s.heading_ref_rad(kNaN); },
                  [](msg::GuidanceReference& s) { s.target_psi_rad(kInf); },
                  [](msg::GuidanceReference& s) { s.bounds().yaw_max_pct(kNaN); }};
  b.out_of_range = {[](msg::GuidanceReference& s) { s.bounds().surge_max_pct(250.0); },
                    [](msg::GuidanceReference& s) { s.submerged_fraction(3.0); },
                    [](msg::GuidanceReference& s) { s.phase(static_cast<msg::MissionPhase>(99)); }};
  b.length_offset = 28;  // guidance_law (after stamp, seq, source_seq, phase)
  return b;
}
msg::MissionState good_mission_state() {
  msg::MissionState s;
  s.phase(msg::APPROACH);
  s.reason("test");
  s.bounds(near_auv_bounds());
  return s;
}
Breakage<msg::MissionState> mission_state_breakage() {
  Breakage<msg::MissionState> b;
  b.non_finite = {[](msg::MissionState& s) { s.bounds().sway_min_pct(-kInf); }};
  b.out_of_range = {[](msg::MissionState& s) { s.phase(static_cast<msg::MissionPhase>(10)); },
                    [](msg::MissionState& s) { s.bounds().yaw_min_pct(-101.0); }};
  b.length_offset = 40;  // reason (after stamp, seq, phase, phase_since_ns, attempts)
  b.age_checked = false;
  return b;
}
msg::ThrustDemand good_demand() {
  msg::ThrustDemand s;
  s.surge_pct(10.0);
  return s;
}
Breakage<msg::ThrustDemand> demand_breakage() {
  Breakage<msg::ThrustDemand> b;
  b.non_finite = {[](msg::ThrustDemand& s) { s.surge_pct(kNaN); },
                  [](msg::ThrustDemand& s) { s.sway_pct(kInf); },
                  [](msg::ThrustDemand& s) { s.yaw_pct(-kInf); }};
  b.out_of_range = {[](msg::ThrustDemand& s) { s.surge_pct(180.0); }};
  return b;
}
msg::StingerState good_stinger_state() {
  msg::StingerState s;
  s.position(msg::RAISED);
  return s;
}
Breakage<msg::StingerState> stinger_state_breakage() {
  Breakage<msg::StingerState> b;
  b.non_finite = {[](msg::StingerState& s) { s.submerged_fraction(kNaN); }};
  b.out_of_range = {[](msg::StingerState& s) { s.submerged_fraction(2.0); },
                    [](msg::StingerState& s) { s.position(static_cast<msg::StingerPosition>(4)); }};
  b.age_checked = false;
  return b;
}
msg::PlannedPath good_path() {
  msg::PlannedPath s;
  s.plan_id(1);
  s.source("test");
  msg::Waypoint w;
  w.x_m(-50.0);
  s.waypoints().push_back(w);
  s.length_m(50.0);
  return s;
}
Breakage<msg::PlannedPath> path_breakage() {
  Breakage<msg::PlannedPath> b;
  b.non_finite = {[](msg::PlannedPath& s) { s.waypoints()[0].y_m(kNaN); },
                  [](msg::PlannedPath& s) { s.length_m(kInf); }};
  b.out_of_range = {[](msg::PlannedPath& s) { s.waypoints()[0].x_m(4e7); }};
  b.length_offset = 20;  // source (after stamp, seq, plan_id)
  b.age_checked = false;
  return b;
}

// ---- one test per service: every reader it has ----

TEST_F(BadInputTest, NavIngestCountsEveryKindOnNavRawAndRejectsPositionJumps) {
  start("nav_ingest");
  inject(dds::topics::kNavRaw, good_nav_raw(), nav_raw_breakage(), [this] { return wall_now(); });
  // A position jump: steady samples, then one 200 m away (the velocities cannot explain it).
  dds::Publisher<msg::NavRaw> nav(*observer_, dds::topics::kNavRaw);
  ASSERT_TRUE(nav.wait_for_readers(1, 10s));
  for (int i = 0; i < 6; ++i) {
    msg::NavRaw s = good_nav_raw();
    s.u_mps(0.0);
    s.stamp_ns(wall_now());
    if (i == 5) s.latitude_deg(s.latitude_deg() + 0.002);  // ~220 m north
    nav.publish(s);
    std::this_thread::sleep_for(100ms);
  }
  expect_counted_and_alive({{"jumps_rejected", 1}});
}

TEST_F(BadInputTest, AuvTrackerCountsEveryKindOnFixesAndNavAndRejectsFixJumps) {
  start("auv_tracker");
  inject(dds::topics::kAuvFix, good_auv_fix(), auv_fix_breakage(), [this] { return wall_now(); });
  inject(dds::topics::kNavState, good_nav_state(), nav_state_breakage(),
         [this] { return wall_now(); });
  dds::Publisher<msg::AuvFix> fixes(*observer_, dds::topics::kAuvFix);
  ASSERT_TRUE(fixes.wait_for_readers(1, 10s));
  for (int i = 0; i < 4; ++i) {
    msg::AuvFix f = good_auv_fix();
    f.stamp_ns(wall_now());
    if (i == 3) f.longitude_deg(f.longitude_deg() + 0.002);  // ~110 m east in a second
    fixes.publish(f);
    std::this_thread::sleep_for(300ms);
  }
  expect_counted_and_alive({{"fix_jumps_rejected", 1}});
}

TEST_F(BadInputTest, ControllerCountsEveryKindOnReferencesAndNav) {
  start("controller");
  inject(dds::topics::kGuidanceReference, good_reference(), reference_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kNavState, good_nav_state(), nav_state_breakage(),
         [this] { return wall_now(); });
  expect_counted_and_alive();
}

TEST_F(BadInputTest, GuidanceCountsEveryKindOnAllFourInputs) {
  start("guidance");
  inject(dds::topics::kNavState, good_nav_state(), nav_state_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kAuvState, good_auv_state(), auv_state_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kStingerState, good_stinger_state(), stinger_state_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kPlanPath, good_path(), path_breakage(), [this] { return wall_now(); });
  expect_counted_and_alive();
}

TEST_F(BadInputTest, PlannerCountsEveryKindOnMissionNavAndAuv) {
  start("planner");
  inject(dds::topics::kMissionState, good_mission_state(), mission_state_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kNavState, good_nav_state(), nav_state_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kAuvState, good_auv_state(), auv_state_breakage(),
         [this] { return wall_now(); });
  expect_counted_and_alive();
}

TEST_F(BadInputTest, JetGatewayCountsEveryKindOnDemandsReferencesAndMission) {
  start("jet_gateway");
  inject(dds::topics::kControlThrustDemand, good_demand(), demand_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kGuidanceReference, good_reference(), reference_breakage(),
         [this] { return wall_now(); });
  inject(dds::topics::kMissionState, good_mission_state(), mission_state_breakage(),
         [this] { return wall_now(); });
  expect_counted_and_alive();
}

TEST_F(BadInputTest, SimulatorCountsEveryKindOnJetDemandsKeepAlivesStingerAndHealth) {
  // The simulator's readers check stamps against simulated time, which starts at 0.
  start("simulator", {"--duration", "600", "--settle", "0.2"});
  // It takes its inputs once per 0.1 s tick (keep-last 1): one sample per tick at most.
  pacing_ = 150ms;
  dds::Subscriber<msg::NavRaw> nav(*observer_, dds::topics::kNavRaw);  // lets it start ticking
  auto sim_now = [] { return core::TimeNs{0}; };
  inject(dds::topics::kJetThrustDemand, good_demand(), demand_breakage(), sim_now);
  Breakage<msg::KeepAlive> keep_alive;
  inject(dds::topics::kJetKeepAlive, msg::KeepAlive{}, keep_alive, sim_now);
  Breakage<msg::StingerCommand> stinger;
  stinger.out_of_range = {
      [](msg::StingerCommand& s) { s.request(static_cast<msg::StingerRequest>(5)); }};
  stinger.length_offset = 20;  // reason (after stamp, seq, request)
  stinger.age_checked = false;
  inject(dds::topics::kStingerCommand, msg::StingerCommand{}, stinger, sim_now);
  Breakage<msg::Health> health;
  health.out_of_range = {[](msg::Health& s) { s.level(static_cast<msg::HealthLevel>(12)); }};
  health.length_offset = 16;                         // service
  health.time_checked = health.age_checked = false;  // services stamp with their own clocks
  msg::Health report;
  report.service("intruder");
  inject(dds::topics::kHealth, report, health, sim_now);
  expect_counted_and_alive();
}

TEST_F(BadInputTest, RecorderCountsBadHealthReports) {
  const std::string output =
      std::string(USV_BINARY_DIR) + "/tests/bad_input_" + std::to_string(::getpid()) + ".mcap";
  start("recorder", {"--output", output});
  Breakage<msg::Health> health;
  health.out_of_range = {[](msg::Health& s) { s.level(static_cast<msg::HealthLevel>(12)); }};
  health.length_offset = 16;
  health.time_checked = health.age_checked = false;
  msg::Health report;
  report.service("intruder");
  inject(dds::topics::kHealth, report, health, [this] { return wall_now(); });
  expect_counted_and_alive();
  std::remove(output.c_str());
}

TEST_F(BadInputTest, SimulatedClockReaderCountsBadClockSamples) {
  // Every service on the simulated clock reads sim/clock; nav_ingest stands for all of them.
  service_ = "nav_ingest";
  domain_ = dds::domain_id_for_this_process();
  process_ = std::make_unique<Process>(std::vector<std::string>{
      kBin + "usv-nav-ingest", "--scenario", kConfig + "scenarios/calm.yaml", "--config",
      kConfig + "services/stack.yaml", "--qos", kConfig + "qos/usv_qos.xml", "--domain",
      std::to_string(domain_), "--clock", "sim"});
  injector_ = std::make_unique<dds::Participant>(
      dds::ParticipantOptions{domain_, kConfig + "qos/usv_qos.xml", "usv_participant", "bad"});
  observer_ = std::make_unique<dds::Participant>(
      dds::ParticipantOptions{domain_, kConfig + "qos/usv_qos.xml", "usv_participant", "obs"});
  health_ = std::make_unique<HealthWatch>(*observer_, service_);
  ASSERT_TRUE(eventually([&] { return health_->reports() > 0; }, 30s)) << process_->output();
  Breakage<msg::SimClock> clock;
  clock.non_finite = {[](msg::SimClock& s) { s.time_warp(kNaN); }};
  clock.out_of_range = {[](msg::SimClock& s) { s.time_warp(1e6); }};
  clock.age_checked = false;  // the clock never goes back anyway
  msg::SimClock tick;
  tick.time_warp(1.0);
  // Stamps near 10 s of simulated time: the clock starts with the first good one.
  inject(dds::topics::kSimClock, tick, clock, [] { return 10 * core::kNsPerSecond; });
  expect_counted_and_alive();
}

}  // namespace
}  // namespace usv::test
