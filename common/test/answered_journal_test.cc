#include "groundcell/answered_journal.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

constexpr int64_t kS = 1'000'000'000;

TEST(AnsweredJournalTest, AnswersSurviveARestartOfTheService) {
  testing::ScratchDir dir("gc-journal-");
  const std::string file = dir.path() + "/state/schema_gate.answered";
  {
    AnsweredJournal j(file, 60 * kS, 100 * kS);
    EXPECT_TRUE(j.loaded().problem.empty());
    EXPECT_TRUE(j.Record(0xabc, 100 * kS));
    EXPECT_FALSE(j.Record(0xabc, 101 * kS)) << "an input is recorded once";
    EXPECT_TRUE(j.Record(0xdef, 102 * kS));
    EXPECT_TRUE(j.write_problem().empty());
  }  // the process ends (or is killed: every entry was written before Record returned)
  AnsweredJournal again(file, 60 * kS, 110 * kS);
  EXPECT_EQ(again.loaded().entries, 2u);
  EXPECT_TRUE(again.Answered(0xabc));
  EXPECT_TRUE(again.Answered(0xdef));
  EXPECT_FALSE(again.Answered(0x123));
}

TEST(AnsweredJournalTest, EntriesOlderThanTheHorizonAreForgotten) {
  testing::ScratchDir dir("gc-journal-");
  const std::string file = dir.path() + "/j.answered";
  {
    AnsweredJournal j(file, 60 * kS, 0);
    j.Record(1, 0);
    j.Record(2, 50 * kS);
    // in memory too: a record past the horizon is dropped as time goes on
    j.Record(3, 70 * kS);
    EXPECT_FALSE(j.Answered(1));
    EXPECT_TRUE(j.Answered(2));
  }
  AnsweredJournal later(file, 60 * kS, 120 * kS);
  EXPECT_FALSE(later.Answered(2));
  EXPECT_TRUE(later.Answered(3));
  EXPECT_EQ(later.loaded().entries, 1u);
  EXPECT_EQ(later.loaded().expired, 2u);  // the file still held the entry forgotten in memory
  // loading compacted the file: header plus the one live entry
  EXPECT_EQ(std::filesystem::file_size(file), 32u);
}

TEST(AnsweredJournalTest, TheFileStaysBoundedUnderSustainedLoad) {
  testing::ScratchDir dir("gc-journal-");
  const std::string file = dir.path() + "/j.answered";
  AnsweredJournal j(file, 10 * kS, 0);
  // 1000 answers a second for 100 s: only the last 10 s are live
  for (uint64_t i = 0; i < 100000; ++i) j.Record(i + 1, static_cast<int64_t>(i) * kS / 1000);
  EXPECT_LE(j.size(), 10001u);
  EXPECT_LE(std::filesystem::file_size(file), 16u + 16u * (3 * 10001u + 4096u));
  EXPECT_TRUE(j.Answered(100000));
  EXPECT_FALSE(j.Answered(1));
}

TEST(AnsweredJournalTest, ADamagedFileIsSetAsideAndSaidSo) {
  testing::ScratchDir dir("gc-journal-");
  const std::string file = dir.Write("j.answered", "this is not a journal");
  AnsweredJournal j(file, 60 * kS, 0);
  EXPECT_NE(j.loaded().problem.find("not an answered-inputs journal"), std::string::npos) << j.loaded().problem;
  EXPECT_TRUE(std::filesystem::exists(file + ".damaged"));
  EXPECT_EQ(j.size(), 0u);
  EXPECT_TRUE(j.Record(7, 1));
  AnsweredJournal again(file, 60 * kS, 2);
  EXPECT_TRUE(again.loaded().problem.empty()) << again.loaded().problem;
  EXPECT_TRUE(again.Answered(7));
}

TEST(AnsweredJournalTest, APartialLastEntryIsDroppedAndTheRestKept) {
  testing::ScratchDir dir("gc-journal-");
  const std::string file = dir.path() + "/j.answered";
  {
    AnsweredJournal j(file, 60 * kS, 0);
    j.Record(41, 1);
    j.Record(42, 2);
  }
  std::ofstream(file, std::ios::app | std::ios::binary) << "abcde";
  AnsweredJournal j(file, 60 * kS, 3);
  EXPECT_NE(j.loaded().problem.find("partial last entry (5 bytes)"), std::string::npos) << j.loaded().problem;
  EXPECT_TRUE(j.Answered(41));
  EXPECT_TRUE(j.Answered(42));
  EXPECT_EQ(std::filesystem::file_size(file), 48u);
}

TEST(AnsweredJournalTest, WithoutAFileItRemembersInMemory) {
  AnsweredJournal j;
  EXPECT_TRUE(j.Record(5, 0));
  EXPECT_TRUE(j.Answered(5));
  EXPECT_FALSE(j.Record(5, 1));
}

}  // namespace
}  // namespace groundcell
