#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <map>
#include <string>

#include "omgidl/omgidl.hpp"
#include "usv_idl/types.hpp"

namespace {

using usv::omgidl::Field;
using usv::omgidl::Schema;

/// The CDR bytes of a typed message as the wire (and the recorder) carries them.
template <class T>
std::string serialize(T message) {
  typename usv::idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  EXPECT_TRUE(type.serialize(&message, &payload));
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

template <class T>
std::map<std::string, std::string> fields_of(const T& message, std::size_t max_elements = 16) {
  const std::string type = usv::idl::TypeSupport<T>::kTypeName;
  const Schema schema = Schema::parse(usv::idl::idl_text_for_type(type));
  std::map<std::string, std::string> out;
  for (const Field& f : usv::omgidl::flatten(schema, type, serialize(message), max_elements)) {
    EXPECT_EQ(out.count(f.path), 0u) << f.path;
    out[f.path] = f.value;
  }
  return out;
}

double number(const std::map<std::string, std::string>& fields, const std::string& path) {
  const auto it = fields.find(path);
  if (it == fields.end()) {
    ADD_FAILURE() << "no field " << path;
    return 0.0;
  }
  return std::stod(it->second);
}

TEST(OmgIdlSchema, EveryRecordedTypeParsesFromItsEmbeddedIdl) {
  for (const char* type :
       {"usv::msg::NavRaw", "usv::msg::NavState", "usv::msg::AuvFix", "usv::msg::AuvState",
        "usv::msg::PlannedPath", "usv::msg::MissionState", "usv::msg::GuidanceReference",
        "usv::msg::ThrustDemand", "usv::msg::KeepAlive", "usv::msg::JetStatus",
        "usv::msg::StingerCommand", "usv::msg::StingerState", "usv::msg::SimTruth",
        "usv::msg::SimClock", "usv::msg::Health"}) {
    const Schema schema = Schema::parse(usv::idl::idl_text_for_type(type));
    EXPECT_TRUE(schema.has_struct(type)) << type;
  }
}

TEST(OmgIdlFlatten, NestedStructsAndSequencesOfStructsMatchTheGeneratedSerialiser) {
  usv::msg::SimTruth t;
  t.stamp_ns(123456789012345);
  t.seq(42);
  t.usv_eta().x_m(-12.5);
  t.usv_eta().y_m(3.25);
  t.usv_eta().psi_rad(-3.0);
  t.usv_u_mps(1.5);
  t.usv_r_radps(-0.015625);
  t.stinger_tip().y_m(7.0);
  t.stinger_submerged_fraction(0.375);
  for (int i = 0; i < 3; ++i) {
    usv::msg::ContactEvent c;
    c.stamp_ns(1000 + i);
    c.lateral_error_m(0.1 * i);
    c.captured(i == 1);
    c.closing_speed_mps(-0.5);
    t.contacts().push_back(c);
  }
  const auto f = fields_of(t);
  EXPECT_EQ(f.at("stamp_ns"), "123456789012345");
  EXPECT_EQ(f.at("seq"), "42");
  EXPECT_DOUBLE_EQ(number(f, "usv_eta.x_m"), -12.5);
  EXPECT_DOUBLE_EQ(number(f, "usv_eta.psi_rad"), -3.0);
  EXPECT_DOUBLE_EQ(number(f, "usv_r_radps"), -0.015625);
  EXPECT_DOUBLE_EQ(number(f, "stinger_tip.y_m"), 7.0);
  EXPECT_DOUBLE_EQ(number(f, "stinger_submerged_fraction"), 0.375);
  EXPECT_EQ(f.at("contacts.size"), "3");
  EXPECT_EQ(f.at("contacts[2].stamp_ns"), "1002");
  EXPECT_EQ(f.at("contacts[1].captured"), "1");
  EXPECT_EQ(f.at("contacts[2].captured"), "0");
  EXPECT_DOUBLE_EQ(number(f, "contacts[2].lateral_error_m"), 0.2);
  EXPECT_DOUBLE_EQ(number(f, "contacts[2].closing_speed_mps"), -0.5);
}

TEST(OmgIdlFlatten, StringsEnumsAndFieldsAfterThemStayAligned) {
  // Odd string lengths move every later field off its natural alignment unless the decoder
  // pads as CDR does.
  usv::msg::Health h;
  h.stamp_ns(-5);
  h.service("abc");
  h.level(usv::msg::HEALTH_DEGRADED);
  h.deadline_misses(77);
  h.rejected_samples(18446744073709551615ull);
  for (const char* name : {"x", "nav_samples"}) {
    usv::msg::HealthCounter c;
    c.name(name);
    c.value(9);
    h.counters().push_back(c);
  }
  h.text("stale, 3 s");
  const auto f = fields_of(h);
  EXPECT_EQ(f.at("stamp_ns"), "-5");
  EXPECT_EQ(f.at("service"), "abc");
  EXPECT_EQ(f.at("level"), "HEALTH_DEGRADED");
  EXPECT_EQ(f.at("deadline_misses"), "77");
  EXPECT_EQ(f.at("rejected_samples"), "18446744073709551615");
  EXPECT_EQ(f.at("counters[1].name"), "nav_samples");
  EXPECT_EQ(f.at("counters[1].value"), "9");
  EXPECT_EQ(f.at("text"), "stale, 3 s");

  usv::msg::GuidanceReference g;
  g.phase(usv::msg::RECOVERY_RUN);
  g.guidance_law("ilos");
  g.control_mode("smc_heading_x");
  g.heading_ref_rad(1.25);
  g.target().x_m(-4.0);
  g.bounds().yaw_max_pct(30.0);
  g.submerged_fraction(1.0);
  g.phase_sequence(6);
  const auto gf = fields_of(g);
  EXPECT_EQ(gf.at("phase"), "RECOVERY_RUN");
  EXPECT_EQ(gf.at("control_mode"), "smc_heading_x");
  EXPECT_DOUBLE_EQ(number(gf, "heading_ref_rad"), 1.25);
  EXPECT_DOUBLE_EQ(number(gf, "target.x_m"), -4.0);
  EXPECT_DOUBLE_EQ(number(gf, "bounds.yaw_max_pct"), 30.0);
  EXPECT_EQ(gf.at("phase_sequence"), "6");
}

TEST(OmgIdlFlatten, LongSequencesAreCountedButOnlyTheFirstElementsExported) {
  usv::msg::PlannedPath p;
  p.plan_id(3);
  p.source("ompl");
  for (int i = 0; i < 40; ++i) {
    usv::msg::Waypoint w;
    w.x_m(i);
    p.waypoints().push_back(w);
  }
  p.length_m(99.5);
  const auto f = fields_of(p, 4);
  EXPECT_EQ(f.at("waypoints.size"), "40");
  EXPECT_DOUBLE_EQ(number(f, "waypoints[3].x_m"), 3.0);
  EXPECT_EQ(f.count("waypoints[4].x_m"), 0u);
  EXPECT_DOUBLE_EQ(number(f, "length_m"), 99.5);

  const Schema schema = Schema::parse(usv::idl::idl_text_for_type("usv::msg::PlannedPath"));
  const auto columns = usv::omgidl::columns(schema, "usv::msg::PlannedPath", {{"waypoints", 2}});
  const std::vector<std::string> expected{"stamp_ns",
                                          "seq",
                                          "plan_id",
                                          "source",
                                          "length_m",
                                          "waypoints.size",
                                          "waypoints[0].x_m",
                                          "waypoints[0].y_m",
                                          "waypoints[0].heading_rad",
                                          "waypoints[1].x_m",
                                          "waypoints[1].y_m",
                                          "waypoints[1].heading_rad",
                                          "dense_path.size"};  // no elements asked for
  EXPECT_EQ(columns, expected);
}

TEST(OmgIdlFlatten, BytesThatEndEarlyAreAnErrorNotACrash) {
  usv::msg::NavState n;
  n.x_m(1.0);
  const std::string bytes = serialize(n);
  const Schema schema = Schema::parse(usv::idl::idl_text_for_type("usv::msg::NavState"));
  EXPECT_THROW(usv::omgidl::flatten(schema, "usv::msg::NavState", bytes.substr(0, 30)),
               usv::omgidl::Error);
  EXPECT_THROW(usv::omgidl::flatten(schema, "usv::msg::NavState", "\x00\x02\x00\x00xxxx"),
               usv::omgidl::Error);
}

TEST(OmgIdlSchema, ProblemsNameTheLine) {
  try {
    Schema::parse("module m {\n struct S {\n  Unknown x;\n };\n};");
    FAIL() << "no error";
  } catch (const usv::omgidl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Unknown"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Schema::parse("union U switch (long) { case 1: long a; };"), usv::omgidl::Error);
}

TEST(OmgIdlSchema, TypedefsArraysAndScopedNamesResolve) {
  const Schema schema = Schema::parse(
      "module a { enum E { X, Y }; struct P { double v[2]; }; };\n"
      "module b { typedef sequence<a::P, 4> Ps; struct S { @key uint32 id; Ps ps; a::E e; "
      "unsigned long long big; }; };");
  const auto& s = schema.structure("b::S");
  ASSERT_EQ(s.members.size(), 4u);
  EXPECT_TRUE(s.members[0].key);
  EXPECT_EQ(s.members[1].type.kind, usv::omgidl::Kind::kSequence);
  EXPECT_EQ(s.members[1].type.bound, 4u);
  EXPECT_EQ(s.members[2].type.name, "a::E");
  EXPECT_EQ(s.members[3].type.kind, usv::omgidl::Kind::kUInt64);
  const auto columns = usv::omgidl::columns(schema, "b::S", {{"ps", 1}});
  const std::vector<std::string> expected{"id", "ps.size", "ps[0].v[0]", "ps[0].v[1]", "e", "big"};
  EXPECT_EQ(columns, expected);
}

}  // namespace
