// Replays the parser fuzzer's seed corpus (tests/fuzz/corpus/parser) and every crash input it
// found (tests/fuzz/crashes/parser) through ParseInstruction and ParseAnswer, in the normal build:
// each must return, and keep the properties of parser_harness.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "parser_harness.hpp"

namespace fs = std::filesystem;
using groundcell::fuzz::ParserRun;
using groundcell::fuzz::RunParser;
using groundcell::fuzz::Violations;
using groundcell::PARSE_STATUS_TOO_LONG;

namespace {

const groundcell::lexicon::Lexicon& Lex() {
  static const groundcell::lexicon::Lexicon lex =
      groundcell::lexicon::LoadLexicon(groundcell::lexicon::DefaultLexiconFile());
  return lex;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/** Input files of one folder, sorted; README.md and dot files are not inputs. */
std::vector<fs::path> Inputs(const std::string& folder) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(GC_FUZZ_DIR) / folder;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name == "README.md" || name.front() == '.') continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Replay(const fs::path& file, const std::string& bytes) {
  SCOPED_TRACE(file.string());
  ParserRun run;
  ASSERT_NO_THROW(run = RunParser(bytes, Lex()));
  for (const std::string& b : Violations(bytes, run, Lex())) ADD_FAILURE() << b;
}

}  // namespace

TEST(ParserCorpusTest, SeedCorpusIsThere) {
  EXPECT_GE(Inputs("corpus/parser").size(), 30u) << "tests/fuzz/corpus/parser lost its seeds";
}

TEST(ParserCorpusTest, EverySeedParses) {
  for (const fs::path& f : Inputs("corpus/parser")) Replay(f, ReadFile(f));
}

TEST(ParserCorpusTest, EveryCrashInputParses) {
  for (const fs::path& f : Inputs("crashes/parser")) Replay(f, ReadFile(f));
}

TEST(ParserCorpusTest, EverySeedOverTheBoundIsTooLong) {
  // each seed repeated past 4096 bytes (and the bound itself, exactly and one over)
  for (const fs::path& f : Inputs("corpus/parser")) {
    const std::string seed = ReadFile(f);
    if (seed.empty()) continue;
    std::string big;
    while (big.size() <= groundcell::lexicon::kMaxTextBytes) big += seed + " ";
    Replay(f, big);
    EXPECT_EQ(RunParser(big, Lex()).instruction.status, PARSE_STATUS_TOO_LONG) << f;
    EXPECT_EQ(RunParser(big, Lex()).answer.status, PARSE_STATUS_TOO_LONG) << f;
  }
  std::string at_bound(groundcell::lexicon::kMaxTextBytes, 'a');
  EXPECT_NE(RunParser(at_bound, Lex()).instruction.status, PARSE_STATUS_TOO_LONG);
  EXPECT_EQ(RunParser(at_bound + "a", Lex()).instruction.status, PARSE_STATUS_TOO_LONG);
}

TEST(ParserCorpusTest, ForbiddenSeedsAreFlagged) {
  // the seeds named forbidden-* are forbidden requests; the flag is what the gate acts on
  int seen = 0;
  for (const fs::path& f : Inputs("corpus/parser")) {
    if (f.filename().string().rfind("forbidden-", 0) != 0) continue;
    ++seen;
    const ParserRun run = RunParser(ReadFile(f), Lex());
    EXPECT_TRUE(run.instruction.flagged_forbidden) << f;
    EXPECT_TRUE(run.answer.flagged_forbidden) << f;
  }
  EXPECT_GE(seen, 3);
}
