// SampleGate: stamps too far ahead of or behind the reader's clock, and repeated or
// decreasing sequence numbers of one writer, are rejected by kind; other writers and
// accepted samples are unaffected.
#include <gtest/gtest.h>

#include <limits>

#include "dds/sample_gate.hpp"

namespace usv::dds {
namespace {

constexpr core::TimeNs kSecond = core::kNsPerSecond;
const SampleGate::Limits kLimits{5 * kSecond, 60 * kSecond, true};
constexpr std::uint64_t kWriterA = 1, kWriterB = 2;

SampleGate::Now at(core::TimeNs now_ns, double scale = 1.0) { return {now_ns, scale}; }

TEST(SampleGate, StampsWithinTheWindowPass) {
  SampleGate gate(kLimits);
  EXPECT_TRUE(gate.admit(kWriterA, 100 * kSecond, 1, at(100 * kSecond)).ok());
  EXPECT_TRUE(gate.admit(kWriterA, 104 * kSecond, 2, at(100 * kSecond)).ok());
  EXPECT_TRUE(gate.admit(kWriterA, 41 * kSecond, 3, at(100 * kSecond)).ok());
}

TEST(SampleGate, StampFromTheFutureIsRejected) {
  SampleGate gate(kLimits);
  const auto verdict = gate.admit(kWriterA, 106 * kSecond, 1, at(100 * kSecond));
  EXPECT_EQ(verdict.kind, RejectKind::kStampFuture);
  EXPECT_FALSE(verdict.ok());
  // The largest stamp there is: no overflow, still the future.
  EXPECT_EQ(gate.admit(kWriterA, std::numeric_limits<core::TimeNs>::max(), 1, at(-kSecond)).kind,
            RejectKind::kStampFuture);
}

TEST(SampleGate, StampFromTheFarPastIsRejected) {
  SampleGate gate(kLimits);
  EXPECT_EQ(gate.admit(kWriterA, 39 * kSecond, 1, at(100 * kSecond)).kind, RejectKind::kStampPast);
  EXPECT_EQ(gate.admit(kWriterA, std::numeric_limits<core::TimeNs>::min(), 1, at(kSecond)).kind,
            RejectKind::kStampPast);
}

TEST(SampleGate, TimeWarpStretchesTheWindow) {
  SampleGate gate(kLimits);
  // 20 s ahead: too far at warp 1, within 5 s x 10 at warp 10.
  EXPECT_FALSE(gate.admit(kWriterA, 120 * kSecond, 1, at(100 * kSecond, 1.0)).ok());
  EXPECT_TRUE(gate.admit(kWriterA, 120 * kSecond, 1, at(100 * kSecond, 10.0)).ok());
  // A warp below 1 (or not finite) never narrows it.
  EXPECT_TRUE(gate.admit(kWriterA, 104 * kSecond, 2, at(100 * kSecond, 0.0)).ok());
  EXPECT_TRUE(gate.admit(kWriterA, 104 * kSecond, 3,
                         at(100 * kSecond, std::numeric_limits<double>::quiet_NaN()))
                  .ok());
}

TEST(SampleGate, WithoutAClockOnlyTheSequenceIsChecked) {
  SampleGate gate(kLimits);
  EXPECT_TRUE(gate.admit(kWriterA, std::numeric_limits<core::TimeNs>::max(), 1, {}).ok());
  EXPECT_EQ(gate.admit(kWriterA, 0, 1, {}).kind, RejectKind::kSeqRepeated);
}

TEST(SampleGate, RepeatedAndDecreasingSequenceNumbersAreRejectedPerWriter) {
  SampleGate gate(kLimits);
  const auto now = at(0);
  EXPECT_TRUE(gate.admit(kWriterA, 0, 5, now).ok());
  EXPECT_EQ(gate.admit(kWriterA, 0, 5, now).kind, RejectKind::kSeqRepeated);
  EXPECT_EQ(gate.admit(kWriterA, 0, 4, now).kind, RejectKind::kSeqDecreasing);
  // A rejected sample does not move the writer's newest seq: 6 still passes.
  EXPECT_TRUE(gate.admit(kWriterA, 0, 6, now).ok());
  // Another writer (a restarted process) starts at 1 without being held back.
  EXPECT_TRUE(gate.admit(kWriterB, 0, 1, now).ok());
  EXPECT_TRUE(gate.admit(kWriterB, 0, 2, now).ok());
  // Gaps are fine (best-effort topics lose samples).
  EXPECT_TRUE(gate.admit(kWriterA, 0, 60, now).ok());
}

TEST(SampleGate, RejectedStampDoesNotConsumeTheSequenceNumber) {
  SampleGate gate(kLimits);
  EXPECT_EQ(gate.admit(kWriterA, 200 * kSecond, 1, at(0)).kind, RejectKind::kStampFuture);
  EXPECT_TRUE(gate.admit(kWriterA, 0, 1, at(0)).ok());
}

TEST(SampleGate, SequenceCheckCanBeOffAndTimeChecksToo) {
  SampleGate gate(SampleGate::Limits{0, 0, false});
  EXPECT_TRUE(gate.admit(kWriterA, std::numeric_limits<core::TimeNs>::max(), 1, at(0)).ok());
  EXPECT_TRUE(gate.admit(kWriterA, std::numeric_limits<core::TimeNs>::min(), 1, at(0)).ok());
}

TEST(SampleGate, RemembersAtMostABoundedNumberOfWriters) {
  SampleGate gate(kLimits);
  for (std::uint64_t writer = 0; writer < 3 * SampleGate::kMaxWriters; ++writer) {
    EXPECT_TRUE(gate.admit(writer, 0, 1, at(0)).ok());
  }
  EXPECT_EQ(gate.writers(), SampleGate::kMaxWriters);
  // The newest writer is still remembered.
  EXPECT_EQ(gate.admit(3 * SampleGate::kMaxWriters - 1, 0, 1, at(0)).kind,
            RejectKind::kSeqRepeated);
}

}  // namespace
}  // namespace usv::dds
