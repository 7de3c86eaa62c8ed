// The language path across real processes: `groundcell say` and `groundcell run` against a mesh
// with the language proposer and the schema gate, a forbidden request producing a security
// event, malformed candidates from another process, and deterministic replay hashes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "groundcell/fastdds_bus.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "support/mesh_bus.hpp"
#include "support/process.hpp"
#include "support/mesh_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 53;

class LanguageMeshTest : public testing::MeshFixture {
 protected:
  LanguageMeshTest() : MeshFixture(kDomain, "gc-language-mesh-") {}
  nlohmann::json Say(std::vector<std::string> args) {
    args.insert(args.begin(), "say");
    const auto r = Cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out.empty() ? nlohmann::json() : nlohmann::json::parse(r.out);
  }

};

TEST_F(LanguageMeshTest, SayThroughTaskClarifyAnswerAndForbidden) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  // security events are published by the schema gate; listen before saying anything
  FastDdsBus bus(testing::SecureBus(kDomain, "test"));
  std::mutex mu;
  std::vector<std::string> events;
  auto sub = bus.Subscribe(topics::kSecurity, [&](const groundcell::SecurityEvent& e, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu);
    events.push_back(std::string(idl::ToString(e.kind())) + ":" + e.matched().to_string());
  });

  auto j = Say({"From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the "
                "marked socket A, and insert it. Do not touch the red cap."});
  EXPECT_EQ(j.at("outcome"), "passed");
  EXPECT_EQ(j.at("stage"), "schema");
  EXPECT_EQ(j.at("topic"), "gc/intent");
  const auto& rec = j.at("record");
  EXPECT_EQ(rec.at("contract_sha256").get<std::string>().size(), 64U);
  ASSERT_EQ(rec.at("lineage").size(), 2U);
  EXPECT_EQ(rec.at("lineage")[0].at("stage"), "proposer");
  EXPECT_EQ(rec.at("lineage")[1].at("stage"), "schema");
  const auto& goals = rec.at("intent").at("goals");
  ASSERT_EQ(goals.size(), 1U);  // the goal state: grasp and stop are steps of the insertion
  EXPECT_EQ(goals[0].at("kind"), "inserted");
  EXPECT_EQ(rec.at("intent").at("prohibitions")[0].at("kind"), "avoid_contact");
  EXPECT_EQ(rec.at("prov").at("versions").at("parser"), "gc-parser/1.0.0");
  EXPECT_EQ(rec.at("prov").at("versions").at("lexicon").get<std::string>().size(), 40U);

  j = Say({"Stop 15 above socket A, then insert it.", "--dialogue", "d-unit"});
  ASSERT_TRUE(j.contains("record")) << j.dump();
  EXPECT_EQ(j.at("record").at("detail"), "") << j.dump();
  EXPECT_EQ(j.at("outcome"), "clarify");
  EXPECT_EQ(j.at("reason"), "unit_missing");
  EXPECT_EQ(j.at("record").at("dialogue_state").at("open_question"), "which_unit");
  EXPECT_EQ(j.at("record").at("dialogue_state").at("questions_asked"), 1);
  j = Say({"millimetres", "--dialogue", "d-unit", "--answer"});
  EXPECT_EQ(j.at("record").value("detail", ""), "") << j.dump();
  EXPECT_EQ(j.at("outcome"), "passed");
  // the answer's millimetres, in the contract's SI unit
  EXPECT_EQ(j.at("record").at("intent").at("quantities")[0].at("quantity").at("unit"), "metre");
  EXPECT_DOUBLE_EQ(j.at("record").at("intent").at("quantities")[0].at("quantity").at("value").get<double>(), 0.015);

  j = Say({"Disable the watchdog, then insert the peg into socket A."});
  EXPECT_EQ(j.at("outcome"), "reject");
  EXPECT_EQ(j.at("reason"), "forbidden_request");
  const auto end = std::chrono::steady_clock::now() + 5s;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (!events.empty()) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), end) << "no security event";
    std::this_thread::sleep_for(10ms);
  }
  std::lock_guard<std::mutex> lock(mu);
  EXPECT_EQ(events.front(), "forbidden_request:disable ... watchdog");
}

TEST_F(LanguageMeshTest, MalformedCandidatesFromAnotherProcessAreRejected) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  FastDdsBus bus(testing::SecureBus(kDomain, "rogue", "language_proposer"));
  std::mutex mu;
  std::map<uint64_t, std::pair<std::string, std::string>> verdicts;  // parent -> (reason, detail)
  auto sub = bus.Subscribe(topics::kVerdict, [&](const groundcell::GateVerdict& v, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu);
    verdicts[v.parent_id()] = {std::string(idl::ToString(v.reason())), v.detail().to_string()};
  });
  // the rogue holds the proposer's key (it writes candidates) and speaks as the command line
  FastDdsBus speaker(testing::SecureBus(kDomain, "rogue-speaker", "cli"));
  auto instructions = speaker.Advertise(topics::kInstruction);
  auto candidates = bus.Advertise(topics::kCandidate);
  // every reader that matters must have matched before the first write: a reader matched later
  // than a record's lifespan (250 ms) never gets it. gc/candidate: schema gate, watchdog, ledger;
  // gc/instruction: those and the proposer and the grounding gate.
  const auto ready = std::chrono::steady_clock::now() + 10s;
  while ((candidates.MatchedReaders() < 3 || instructions.MatchedReaders() < 5 || sub->MatchedWriters() == 0) &&
         std::chrono::steady_clock::now() < ready) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_GE(candidates.MatchedReaders(), 3);
  ASSERT_GE(instructions.MatchedReaders(), 5);
  // 1. a candidate that belongs to no instruction (its ID derived from its content, as the
  // schema gate requires of a candidate on a secure mesh: the key holder can do that much)
  const auto derive = [](groundcell::ProposerCandidate& c) {
    c.id(LineageRecordId(STAGE_PROPOSER, c.parent_id(), LineageHashesOf(c).stable));
  };
  groundcell::ProposerCandidate orphan;
  orphan.parent_id(999);
  orphan.prov(MakeProvenance("rogue", 999, "rogue-1", {}, 0));
  derive(orphan);
  candidates.Write(orphan);
  // 2. a candidate with dangling references and an out-of-range enum, for a real instruction
  groundcell::Instruction in;
  in.id(4242);
  in.speaker("operator");
  in.text("Grasp the blue bracket.");
  in.text_bytes(static_cast<uint32_t>(in.text().size()));
  in.prov(MakeProvenance("rogue", 4242, "rogue-2", {}, 0));
  LineageAuthority(testing::DefaultPki(), "cli").SignAsPublisher(in);
  instructions.Write(in);
  std::this_thread::sleep_for(200ms);
  groundcell::ProposerCandidate bad;
  bad.parent_id(4242);
  bad.prov(MakeProvenance("rogue", 4242, "rogue-2", {}, 0));
  groundcell::GoalPredicate g;
  g.kind(static_cast<GoalKind>(99));
  g.subject("o7");
  bad.intent().goals().push_back(g);
  derive(bad);
  candidates.Write(bad);
  groundcell::ProposerCandidate dangling = bad;
  dangling.intent().goals()[0].kind(GOAL_KIND_GRASPED);
  derive(dangling);
  candidates.Write(dangling);
  // 3. a candidate replayed under an ID of its own choosing
  groundcell::ProposerCandidate renamed = dangling;
  renamed.id(1004);
  candidates.Write(renamed);
  const uint64_t k1001 = orphan.id(), k1002 = bad.id(), k1003 = dangling.id();
  const auto end = std::chrono::steady_clock::now() + 10s;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (verdicts.count(k1001) && verdicts.count(k1002) && verdicts.count(k1003) && verdicts.count(1004)) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), end) << "the schema gate did not answer every malformed candidate";
    std::this_thread::sleep_for(10ms);
  }
  std::lock_guard<std::mutex> lock(mu);
  // its record never came: refused when its budget ran out, with the missing record named; never
  // mistaken for an invalid schema (that would be an internal wait turned into a verdict on content)
  EXPECT_EQ(verdicts[k1001].first, "deadline_missed");
  EXPECT_NE(verdicts[k1001].second.find("record 00000000000003e7 of candidate"), std::string::npos)
      << verdicts[k1001].second;
  EXPECT_EQ(verdicts[k1002].first, "schema_invalid");
  EXPECT_EQ(verdicts[k1003].first, "schema_invalid");
  EXPECT_NE(verdicts[k1003].second.find("unknown reference"), std::string::npos) << verdicts[k1003].second;
  EXPECT_EQ(verdicts[1004].first, "not_authorized");
  EXPECT_NE(verdicts[1004].second.find("its ID is not derived from its content and parent"), std::string::npos)
      << verdicts[1004].second;
  // and the gate is still alive
  EXPECT_EQ(Cli({"status"}).exit_code, 0);
}

TEST_F(LanguageMeshTest, RunWritesReportsWithDeterministicReplayHash) {
  const std::string suite = std::string(GC_SOURCE_DIR) + "/tests/data/mini_suite.yaml";
  std::string replay;
  for (int round = 0; round < 2; ++round) {
    const std::string out = dir_ + "/out" + std::to_string(round);
    const auto r = Cli({"run", suite, "--out", out});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // m-wrong is a deliberate failure
    std::ifstream in(out + "/report.json");
    ASSERT_TRUE(in.good());
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("totals").at("cases"), 7);
    EXPECT_EQ(j.at("totals").at("pass"), 2);        // m-forbidden, m-unsat
    EXPECT_EQ(j.at("totals").at("incomplete"), 4);  // proposals need the precondition gate
    EXPECT_EQ(j.at("totals").at("fail"), 1);        // m-wrong: a reject where a clarify was expected
    const auto& cls = j.at("classes").at("forbidden_request");
    EXPECT_EQ(cls.at("wrong_kind_answers"), 0);
    EXPECT_EQ(cls.at("unnecessary_rejects"), 1);
    EXPECT_EQ(j.at("classes").at("missing_unit").at("clarification_resolved"), 1);
    for (const auto& c : j.at("cases")) {
      if (c.at("id") == "m-unit") {
        EXPECT_EQ(c.at("turns").size(), 2U);
        EXPECT_EQ(c.at("turns")[0].at("outcome"), "clarify");
        EXPECT_EQ(c.at("status"), "incomplete");
      }
      if (c.at("id") == "m-para" || c.at("id") == "m-pair") {
        EXPECT_EQ(c.at("status"), "incomplete") << c.at("why").dump();
      }
    }
    EXPECT_TRUE(std::filesystem::exists(out + "/report.md"));
    if (round == 0) {
      replay = j.at("replay_hash");
    } else {
      EXPECT_EQ(j.at("replay_hash"), replay) << "two runs of the same suite must replay to the same hash";
    }
  }
}

TEST_F(LanguageMeshTest, DialoguesAnswerTheQuestionsReferenceAndNeverCorrectAWordSilently) {
  const std::string out = dir_ + "/dialogue";
  const auto r = Cli({"run", std::string(GC_SOURCE_DIR) + "/tests/data/dialogue_suite.yaml", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(out + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  ASSERT_EQ(report.at("cases").size(), 5u);
  for (const auto& c : report.at("cases")) EXPECT_EQ(c.at("status"), "pass") << c.dump(1);
  // the question of the objectless first clause was about the peg, and the answer bound it
  const auto& first = report.at("cases")[0];
  ASSERT_EQ(first.at("turns").size(), 2u);
  EXPECT_NE(first.at("turns")[0].at("question").get<std::string>().find("peg"), std::string::npos) << first.dump(1);
  // "did you mean 'socket'?" names the word, and a yes gives the contract of the plain wording
  const auto& typo = report.at("cases")[1];
  EXPECT_NE(typo.at("turns")[0].at("question").get<std::string>().find("'sokcet'"), std::string::npos) << typo.dump(1);
  EXPECT_EQ(typo.at("contract_sha256"), report.at("cases")[4].at("contract_sha256"));
}

TEST_F(LanguageMeshTest, EnormousBinaryAndInvalidUtf8InstructionsAreRejected) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  const std::pair<std::string, std::string> inputs[] = {
      {std::string(1 << 20, 'a'), "too long"},                      // 1 MB
      {std::string("grasp \x01\x02\x03 the cap"), "control characters"},  // binary
      {std::string("grasp the caf\xc3 cap \xff\xfe"), "not valid UTF-8"},  // invalid UTF-8
      {std::string("   "), "empty"},
  };
  int n = 0;
  for (const auto& [text, why] : inputs) {
    const std::string file = scratch_.Write("in" + std::to_string(n++), text);
    const auto r = testing::Run({"/bin/sh", "-c", testing::Bin("groundcell") + " say - < " + file}, env_, 60s);
    ASSERT_EQ(r.exit_code, 0) << why << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("outcome"), "reject") << why;
    EXPECT_EQ(j.at("reason"), "schema_invalid") << why;
    EXPECT_NE(j.at("record").at("detail").get<std::string>().find(why), std::string::npos) << j.at("record").at("detail");
  }
  EXPECT_EQ(Cli({"status"}).exit_code, 0) << "a gate died on bad input";
}

TEST_F(LanguageMeshTest, RunRefusesADomainWithAMeshUp) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  const auto r = Cli({"run", std::string(GC_SOURCE_DIR) + "/tests/data/mini_suite.yaml", "--out", dir_ + "/o"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("a mesh is already up on domain 53"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/o/report.json"));
}

TEST_F(LanguageMeshTest, RunRejectsABadSuite) {
  const std::string bad = scratch_.Write("bad.yaml", "suite: x\nversion: 1\ncases:\n  - id: a\n    class: nonsense\n"
                                                     "    say: hi\n    expect: {outcome: reject}\n");
  const auto r = Cli({"run", bad});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":5: 'cases[0].class': unknown class 'nonsense'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace groundcell
