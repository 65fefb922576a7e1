// Writes the seed corpus of the CDR fuzz targets: for each topic type, the serialised bytes
// (encapsulation header included, as on the wire) of a typical sample and of an edge sample
// (empty and full sequences, last enum values). Run it to regenerate corpus/cdr/ after an
// IDL change:  make_seeds <folder>   (the committed corpus lives in tests/fuzz/corpus/cdr).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_cdr_types.hpp"

namespace usv::fuzz {
namespace {

template <class T>
void write(const std::filesystem::path& folder, const char* type_name, const std::string& name,
           T sample) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) {
    std::fprintf(stderr, "cannot serialise %s/%s\n", type_name, name.c_str());
    std::exit(1);
  }
  const std::filesystem::path dir = folder / type_name;
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

msg::DemandBounds bounds(double surge, double sway, double yaw) {
  msg::DemandBounds b;
  b.surge_min_pct(-surge);
  b.surge_max_pct(surge);
  b.sway_min_pct(-sway);
  b.sway_max_pct(sway);
  b.yaw_min_pct(-yaw);
  b.yaw_max_pct(yaw);
  return b;
}

}  // namespace
}  // namespace usv::fuzz

int main(int argc, char** argv) {
  using namespace usv;
  using fuzz::write;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds <corpus/cdr folder>\n");
    return 2;
  }
  const std::filesystem::path out(argv[1]);
  const std::int64_t t = 123'400'000'000;
  {
    msg::NavRaw s;
    s.stamp_ns(t);
    s.seq(1234);
    s.latitude_deg(59.4312);
    s.longitude_deg(10.5021);
    s.heading_rad(-2.1);
    s.u_mps(2.5);
    s.v_mps(-0.1);
    s.r_radps(0.05);
    s.fix(msg::FIX_RTK);
    s.position_std_m(0.02);
    write(out, "NavRaw", "typical", s);
    s.fix(msg::FIX_NONE);
    s.seq(1);
    write(out, "NavRaw", "no_fix", s);
  }
  {
    msg::NavState s;
    s.stamp_ns(t);
    s.seq(1234);
    s.source_seq(1234);
    s.x_m(-85.0);
    s.y_m(40.5);
    s.psi_rad(3.1);
    s.u_mps(-0.8);
    s.position_valid(true);
    s.heading_valid(true);
    s.velocity_valid(true);
    s.origin_latitude_deg(59.43);
    s.origin_longitude_deg(10.5);
    write(out, "NavState", "typical", s);
  }
  {
    msg::AuvFix s;
    s.stamp_ns(t);
    s.seq(12);
    s.latitude_deg(59.4301);
    s.longitude_deg(10.5003);
    s.heading_rad(1.2);
    s.heading_valid(true);
    s.position_std_m(1.5);
    write(out, "AuvFix", "typical", s);
  }
  {
    msg::AuvState s;
    s.stamp_ns(t);
    s.seq(1234);
    s.pose().x_m(12.0);
    s.pose().y_m(-3.0);
    s.pose().psi_rad(0.7);
    s.velocity_north_mps(0.1);
    s.fix_age_ns(400'000'000);
    s.valid(true);
    s.pose_changed(true);
    write(out, "AuvState", "typical", s);
  }
  {
    msg::PlannedPath s;
    s.stamp_ns(t);
    s.seq(2);
    s.plan_id(2);
    s.source("waypoint_zones");
    for (int i = 0; i < 4; ++i) {
      msg::Waypoint w;
      w.x_m(-100.0 + 25.0 * i);
      w.y_m(30.0 - 5.0 * i);
      w.heading_rad(0.1 * i);
      s.waypoints().push_back(w);
    }
    s.length_m(105.0);
    write(out, "PlannedPath", "four_waypoints", s);
    s.waypoints().clear();
    s.length_m(0.0);
    s.source("");
    write(out, "PlannedPath", "empty", s);
  }
  {
    msg::MissionState s;
    s.stamp_ns(t);
    s.seq(40);
    s.phase(msg::RECOVERY_RUN);
    s.phase_since_ns(t - 5'000'000'000);
    s.attempt(1);
    s.max_attempts(3);
    s.reason("aligned on the RV line");
    s.bounds(fuzz::bounds(30.0, 30.0, 30.0));
    write(out, "MissionState", "typical", s);
    s.phase(msg::SAFE_STOP);
    s.reason("");
    write(out, "MissionState", "safe_stop", s);
  }
  {
    msg::GuidanceReference s;
    s.stamp_ns(t);
    s.seq(1234);
    s.source_seq(1234);
    s.phase(msg::APPROACH);
    s.guidance_law("approach");
    s.control_mode("pid_heading");
    s.heading_ref_rad(-1.4);
    s.surge_speed_ref_mps(1.5);
    s.cross_track_error_m(0.3);
    s.target().x_m(-20.0);
    s.target().y_m(4.0);
    s.bounds(fuzz::bounds(60.0, 30.0, 60.0));
    s.target_psi_rad(0.2);
    s.heading_ref_rate_radps(0.01);
    s.submerged_fraction(0.0);
    s.phase_sequence(3);
    write(out, "GuidanceReference", "typical", s);
  }
  {
    msg::ThrustDemand s;
    s.stamp_ns(t);
    s.seq(1234);
    s.source_seq(1234);
    s.surge_pct(-25.0);
    s.sway_pct(10.0);
    s.yaw_pct(-60.0);
    write(out, "ThrustDemand", "typical", s);
  }
  {
    msg::KeepAlive s;
    s.stamp_ns(t);
    s.seq(1234);
    write(out, "KeepAlive", "typical", s);
  }
  {
    msg::JetStatus s;
    s.stamp_ns(t);
    s.seq(1234);
    s.port().rpm(1200.0);
    s.port().nozzle_pct(-20.0);
    s.port().bucket_pct(50.0);
    s.starboard().rpm(1150.0);
    s.armed(true);
    s.reason("armed");
    write(out, "JetStatus", "typical", s);
  }
  {
    msg::StingerCommand s;
    s.stamp_ns(t);
    s.seq(1);
    s.request(msg::STINGER_LOWER);
    s.reason("lower for recovery");
    write(out, "StingerCommand", "typical", s);
  }
  {
    msg::StingerState s;
    s.stamp_ns(t);
    s.seq(90);
    s.position(msg::LOWERING);
    s.submerged_fraction(0.4);
    write(out, "StingerState", "typical", s);
  }
  {
    msg::SimTruth s;
    s.stamp_ns(t);
    s.seq(1234);
    s.usv_eta().x_m(-30.0);
    s.usv_eta().psi_rad(0.1);
    s.usv_u_mps(-0.9);
    s.auv_pose().psi_rad(0.05);
    s.stinger_tip().x_m(-2.0);
    s.stinger_submerged_fraction(1.0);
    msg::ContactEvent c;
    c.stamp_ns(t);
    c.lateral_error_m(0.12);
    c.closing_speed_mps(0.6);
    c.captured(true);
    s.contacts().push_back(c);
    write(out, "SimTruth", "one_contact", s);
  }
  {
    msg::SimClock s;
    s.stamp_ns(t);
    s.seq(1234);
    s.time_warp(10.0);
    write(out, "SimClock", "typical", s);
  }
  {
    msg::Health s;
    s.stamp_ns(t);
    s.seq(12);
    s.service("jet_gateway");
    s.level(msg::HEALTH_DEGRADED);
    s.deadline_misses(2);
    s.rejected_samples(5);
    for (const char* name : {"forwarded", "rej_nonfinite", "trips"}) {
      msg::HealthCounter counter;
      counter.name(name);
      counter.value(7);
      s.counters().push_back(counter);
    }
    s.text("tripped: no demand since startup");
    write(out, "Health", "typical", s);
  }
  std::printf("seeds written to %s\n", out.c_str());
  return 0;
}
