// Blind cases in the default ctest run: 6 nulls, 4 of every single effect, 8 pairs, on
// 360 s logs (both Stinger states twice). Each case must name the hidden effect(s) exactly
// and fit their parameters within the tolerances.
#include <gtest/gtest.h>

#include "blind_cases.hpp"

using namespace usv::simgap;

namespace {
constexpr int kNulls = 6;
constexpr int kSingles = 32;
constexpr int kPairs = 8;

class BlindCase : public ::testing::TestWithParam<int> {};

TEST_P(BlindCase, NamesTheHiddenEffectAndItsParameters) {
  static const auto vessel = usv::model::load_vessel(blind::kVesselFile);
  const blind::Case c = blind::make_case(1, GetParam(), kNulls, kSingles, 360.0);
  const blind::Outcome out = blind::run_case(vessel, c);
  EXPECT_TRUE(out.right) << "hidden " << out.truth << ", named " << out.named;
  EXPECT_TRUE(out.params_ok) << "hidden " << out.truth << ":" << out.param_detail;
  if (!c.hidden.empty() && out.right && out.deterministic) {
    EXPECT_LE(out.gap_ratio, 0.5) << out.truth;
  }
}

INSTANTIATE_TEST_SUITE_P(Campaign, BlindCase, ::testing::Range(0, kNulls + kSingles + kPairs));
}  // namespace
