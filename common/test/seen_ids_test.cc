#include "groundcell/seen_ids.hpp"

#include "groundcell/dialogue_questions.hpp"

#include <gtest/gtest.h>

namespace groundcell {
namespace {

constexpr int64_t kS = 1'000'000'000;

TEST(SeenIdsTest, ARepeatWithinTheHorizonIsSeenAndAnOlderOneIsForgotten) {
  SeenIds seen(60 * kS, 1000);
  EXPECT_TRUE(seen.Insert(1, 0));
  EXPECT_FALSE(seen.Insert(1, 30 * kS)) << "a transient-local repeat 30 s later";
  EXPECT_TRUE(seen.Insert(2, 59 * kS));
  EXPECT_TRUE(seen.Insert(3, 61 * kS));  // prunes 1: older than the horizon
  EXPECT_EQ(seen.size(), 2u);
  EXPECT_TRUE(seen.Insert(1, 62 * kS)) << "forgotten after the horizon";
}

TEST(SeenIdsTest, AtMostMaxIdsAreKeptWhateverTheRate) {
  SeenIds seen(60 * kS, 100);
  for (uint64_t id = 0; id < 10000; ++id) EXPECT_TRUE(seen.Insert(id, static_cast<int64_t>(id)));
  EXPECT_LE(seen.size(), 100u);
  EXPECT_FALSE(seen.Insert(9999, 10000)) << "the newest are kept";
  EXPECT_TRUE(seen.Insert(0, 10001)) << "the oldest went first";
}

TEST(DialogueQuestionsTest, QuestionsAreCountedOnceAndForgottenByAgeAndCount) {
  DialogueQuestions q(3);
  q.Count("d1", 10, 0);
  q.Count("d1", 10, 1 * kS);  // the same verdict again (transient-local)
  q.Count("d1", 11, 2 * kS);
  EXPECT_EQ(q.Asked("d1"), 2u);
  q.Count("d2", 20, 3 * kS);
  q.Count("d3", 30, 4 * kS);
  q.Count("d4", 40, 5 * kS);  // a fourth dialogue: the oldest goes
  EXPECT_EQ(q.Asked("d1"), 0u);
  EXPECT_EQ(q.Asked("d4"), 1u);
  q.Count("d5", 50, 5 * kS + DialogueQuestions::kHorizonNs + 1);  // d2..d4 are past the horizon
  EXPECT_EQ(q.Asked("d2"), 0u);
  EXPECT_EQ(q.Asked("d4"), 0u);
  EXPECT_EQ(q.Asked("d5"), 1u);
}

TEST(DialogueQuestionsTest, AQuestionIsOpenUntilAnAnswerToItIsJudged) {
  DialogueQuestions q(2);
  EXPECT_FALSE(q.Open("d1", 10));  // never asked
  q.Count("d1", 10, 0);
  EXPECT_TRUE(q.Open("d1", 10));
  EXPECT_FALSE(q.Open("d1", 11));  // another question, not asked in d1
  EXPECT_FALSE(q.Open("d2", 10));
  q.Answered("d1", 10);
  EXPECT_FALSE(q.Open("d1", 10));
  q.Answered("d9", 90);  // a dialogue never asked anything keeps no state
  EXPECT_FALSE(q.Open("d9", 90));
  q.Count("d2", 20, 1 * kS);
  q.Count("d3", 30, 2 * kS);  // d1 is forgotten, its answers with it
  q.Count("d1", 10, 3 * kS);
  EXPECT_TRUE(q.Open("d1", 10));
}

}  // namespace
}  // namespace groundcell
