#include "admission.hpp"

#include <gtest/gtest.h>

namespace groundcell::schema {
namespace {

constexpr int64_t kS = 1'000'000'000;
constexpr int64_t kGrace = 50'000'000;

TEST(AdmissionTest, AtMostTheLimitOfTurnsAreInFlight) {
  Admission a(2);
  EXPECT_TRUE(a.Admit(1, 10 * kS, 0, kGrace));
  EXPECT_TRUE(a.Admit(2, 10 * kS, 0, kGrace));
  EXPECT_FALSE(a.Admit(3, 10 * kS, 0, kGrace));
  EXPECT_TRUE(a.Admit(1, 10 * kS, 0, kGrace)) << "a turn already in flight (an answer's second candidate)";
  EXPECT_EQ(a.in_flight(), 2u);
  a.Ended(1);
  EXPECT_TRUE(a.Admit(3, 10 * kS, 0, kGrace));
  EXPECT_FALSE(a.Admit(4, 10 * kS, 0, kGrace));
}

TEST(AdmissionTest, ATurnWhoseOutcomeWasNeverSeenLeavesAtItsDeadline) {
  Admission a(1);
  EXPECT_TRUE(a.Admit(1, 2 * kS, 0, kGrace));
  EXPECT_FALSE(a.Admit(2, 4 * kS, 2 * kS, kGrace)) << "the deadline, but not its grace, has passed";
  EXPECT_TRUE(a.Admit(2, 4 * kS, 2 * kS + kGrace + 1, kGrace));
  EXPECT_EQ(a.in_flight(), 1u);
}

}  // namespace
}  // namespace groundcell::schema
