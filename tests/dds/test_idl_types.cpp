// The generated types and the embedded IDL text (the recorder's MCAP schemas).
#include <gtest/gtest.h>

#include <set>

#include "dds/topics.hpp"
#include "usv_idl/types.hpp"

namespace usv::idl {
namespace {

TEST(IdlText, EveryTopicTypeHasSelfContainedIdlText) {
  std::set<std::string> names;
  for (const auto& type : all_types()) names.insert(type.type_name);
  for (const auto& topic : dds::all_topics()) {
    SCOPED_TRACE(topic.name);
    ASSERT_EQ(names.count(topic.type_name), 1u);
    const std::string text = idl_text_for_type(topic.type_name);
    const std::string short_name = topic.type_name.substr(topic.type_name.rfind(':') + 1);
    EXPECT_NE(text.find("struct " + short_name), std::string::npos);
    EXPECT_EQ(text.find("#include"), std::string::npos) << "includes must be inlined";
    EXPECT_NE(text.find("int64 stamp_ns;"), std::string::npos);
    EXPECT_NE(text.find("uint64 seq;"), std::string::npos);
  }
}

TEST(IdlText, IncludedDefinitionsAreInlinedOnce) {
  const std::string text = idl_text_for_type("usv::msg::MissionState");
  const auto first = text.find("enum MissionPhase");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(text.find("enum MissionPhase", first + 1), std::string::npos);
  EXPECT_LT(first, text.find("struct MissionState"));
  EXPECT_TRUE(idl_text_for_type("usv::msg::NoSuchType").empty());
}

TEST(IdlTypes, TypeNamesAreTheGeneratedOnes) {
  msg::NavStatePubSubType generated;
  EXPECT_EQ(std::string(generated.getName()), TypeSupport<msg::NavState>::kTypeName);
  msg::HealthPubSubType health;
  EXPECT_TRUE(health.m_isGetKeyDefined) << "health is keyed by service name";
  msg::NavStatePubSubType nav;
  EXPECT_FALSE(nav.m_isGetKeyDefined);
}

TEST(IdlTypes, ThrustDemandCarriesPercentDemandsAsOnTheVessel) {
  msg::ThrustDemand demand;
  demand.surge_pct(-60.0);
  demand.sway_pct(30.0);
  demand.yaw_pct(-30.0);
  msg::ThrustDemandPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&demand, &payload));
  msg::ThrustDemand back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back, demand);
}

}  // namespace
}  // namespace usv::idl
