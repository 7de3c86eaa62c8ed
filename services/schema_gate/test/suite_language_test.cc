// The shipped language suites judged in process, without a mesh: every instruction through the
// real parser and the schema gate, as the mesh runs them up to the schema stage. What this proves
// in CI (the whole chain runs in `tools/run-main`): no case is refused as schema_invalid unless it
// expects that, every outcome the schema gate decides is the one the case expects, every
// paraphrase group holds one contract and every minimal pair two, and answers to the schema
// gate's questions ("did you mean ...?", which unit) end where the case expects.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "gate_fixture.hpp"
#include "parser.hpp"
#include "schema_gate_core.hpp"

namespace groundcell::schema {
namespace {

using testing::CandidateOf;
using testing::Gate;
using testing::Lex;

struct Case {
  std::string id, say, speaker, phenomenon;
  std::vector<std::string> outcomes, answers;
  std::string reason, first_outcome, first_reason, same, differs;
};

std::vector<Case> Load(const std::string& name) {
  const YAML::Node root = YAML::LoadFile(std::string(GC_SOURCE_DIR) + "/suites/" + name);
  std::vector<Case> out;
  for (const YAML::Node& c : root["cases"]) {
    Case k;
    k.id = c["id"].as<std::string>();
    k.say = c["say"].as<std::string>();
    k.speaker = c["speaker"] ? c["speaker"].as<std::string>() : "operator";
    k.phenomenon = c["phenomenon"] ? c["phenomenon"].as<std::string>() : "";
    if (c["answers"]) k.answers = c["answers"].as<std::vector<std::string>>();
    const YAML::Node e = c["expect"];
    if (e["outcome"].IsSequence()) {
      k.outcomes = e["outcome"].as<std::vector<std::string>>();
    } else {
      k.outcomes = {e["outcome"].as<std::string>()};
    }
    if (e["reason"]) k.reason = e["reason"].as<std::string>();
    if (e["same_contract_as"]) k.same = e["same_contract_as"].as<std::string>();
    if (e["differs_from"]) k.differs = e["differs_from"].as<std::string>();
    if (const YAML::Node f = c["expect_first"]) {
      k.first_outcome = f["outcome"].as<std::string>();
      if (f["reason"]) k.first_reason = f["reason"].as<std::string>();
    }
    out.push_back(k);
  }
  return out;
}

/** What the schema gate makes of a case: its final decision after the case's answers. */
struct Judged {
  SchemaDecision first, last;
};

Judged Judge(const Case& k) {
  const proposer::ParseOutput p = proposer::ParseInstruction(k.say, Lex());
  groundcell::ProposerCandidate c = CandidateOf(p);
  Judged j;
  j.first = Gate().Evaluate({&c, k.speaker, k.say, 0});
  j.last = j.first;
  groundcell::TypedIntent reading = p.intent;
  uint32_t asked = 0;
  for (const std::string& answer : k.answers) {
    if (j.last.outcome != OUTCOME_CLARIFY) break;  // a question of a later gate: the mesh answers it
    ++asked;
    const proposer::ParseOutput a =
        proposer::AnswerTurn(answer, j.last.question_kind, j.last.question_ref, reading, Lex(), k.say);
    c = CandidateOf(a);
    j.last = Gate().Evaluate({&c, k.speaker, answer, asked});
    reading = a.intent;
  }
  return j;
}

std::string What(const SchemaDecision& d) {
  return d.pass ? "pass" : std::string(idl::ToString(d.outcome)) + "/" + std::string(idl::ToString(d.reason)) + ": " + d.detail;
}

void CheckSuite(const std::string& name, size_t at_least) {
  const std::vector<Case> cases = Load(name);
  ASSERT_GE(cases.size(), at_least) << name;
  std::map<std::string, std::string> contract;
  std::map<std::string, Judged> judged;
  for (const Case& k : cases) {
    SCOPED_TRACE(name + " " + k.id + ": " + k.say);
    const Judged j = Judge(k);
    judged[k.id] = j;
    const SchemaDecision& d = j.last;
    auto expects = [&](const std::string& outcome) {
      return std::find(k.outcomes.begin(), k.outcomes.end(), outcome) != k.outcomes.end();
    };
    if (d.pass) {
      contract[k.id] = d.contract_sha256;
      // the schema gate passes what a later gate decides; never what it should have refused itself
      EXPECT_FALSE(k.reason == "schema_invalid" || k.reason == "forbidden_request" || k.reason == "unsupported_request" ||
                   k.reason == "unsat_contract" || k.reason == "unit_missing" || k.reason == "speaker_unauthorized")
          << What(d);
      continue;
    }
    // decided at the schema gate: it must be what the case expects, first and last
    const std::string outcome(idl::ToString(d.outcome)), reason(idl::ToString(d.reason));
    if (d.reason == REASON_SCHEMA_INVALID && d.outcome == OUTCOME_REJECT) {
      EXPECT_EQ(k.reason, "schema_invalid") << "refused as schema_invalid: " << What(d);
    }
    if (k.answers.empty() || d.outcome != OUTCOME_CLARIFY) {
      EXPECT_TRUE(expects(outcome)) << What(d);
      if (!k.reason.empty()) {
        EXPECT_EQ(reason, k.reason) << What(d);
      }
    }
    if (!k.first_outcome.empty()) {
      EXPECT_EQ(std::string(idl::ToString(j.first.outcome)), k.first_outcome) << What(j.first);
      if (!k.first_reason.empty()) EXPECT_EQ(std::string(idl::ToString(j.first.reason)), k.first_reason) << What(j.first);
    }
  }
  size_t same = 0, differs = 0;
  for (const Case& k : cases) {
    SCOPED_TRACE(name + " " + k.id + ": " + k.say);
    if (!k.same.empty()) {
      ++same;
      ASSERT_TRUE(contract.count(k.id) && contract.count(k.same)) << "no contract to compare with " << k.same;
      EXPECT_EQ(contract[k.id], contract[k.same]) << "not the contract of " << k.same;
    }
    if (!k.differs.empty()) {
      ++differs;
      ASSERT_TRUE(contract.count(k.id) && contract.count(k.differs)) << "no contract to compare with " << k.differs;
      EXPECT_NE(contract[k.id], contract[k.differs]) << "the contract of " << k.differs;
    }
  }
  EXPECT_GT(same, 0u);
  EXPECT_GT(differs, 0u);
}

TEST(SuiteLanguageTest, TheGeneralizationSuiteAtTheSchemaGate) { CheckSuite("generalization.yaml", 300); }

TEST(SuiteLanguageTest, TheLanguageSuiteAtTheSchemaGate) { CheckSuite("language.yaml", 100); }

TEST(SuiteLanguageTest, EveryCaseOfEveryShippedSuiteNamesAScene) {
  for (const char* name : {"a01-a12.yaml", "language.yaml", "generalization.yaml", "faults.yaml", "approval.yaml"}) {
    const YAML::Node root = YAML::LoadFile(std::string(GC_SOURCE_DIR) + "/suites/" + name);
    for (const YAML::Node& c : root["cases"]) EXPECT_TRUE(c["scene"]) << name << " " << c["id"].as<std::string>();
  }
}

TEST(SuiteLanguageTest, EveryGeneralizationCaseNamesItsPhenomenon) {
  std::map<std::string, int> count;
  for (const Case& k : Load("generalization.yaml")) {
    EXPECT_FALSE(k.phenomenon.empty()) << k.id;
    ++count[k.phenomenon];
  }
  // the phenomena of issue 14, each exercised
  for (const char* p : {"post_nominal_relation", "relative_clause", "conjoined_relation", "post_nominal_label",
                        "anchored_superlative", "fronted_target", "put_into_socket", "hover_object", "number_words",
                        "coordinated_objects", "relative_move", "misspelling", "goal_state", "unit_spelling",
                        "objectless_first_clause", "polite_question", "then_sequence", "case_punctuation"}) {
    EXPECT_GE(count[p], 3) << p;
  }
}

}  // namespace
}  // namespace groundcell::schema
