#include "groundcell/signed_lineage.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "groundcell/provenance.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

// A lineage built the way the gates build it, each pass sealed by its own gate's key, then
// broken the ways a participant with valid credentials would try.
class SignedLineageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_ + "/identities");
    for (const char* n : {"schema_gate", "grounding_gate", "freshness_gate", "precondition_gate", "geometry_gate"}) {
      MakeLineageKeys(dir_, n);
    }
    schema_ = LineageAuthority(dir_, "schema_gate");
    grounding_ = LineageAuthority(dir_, "grounding_gate");
    freshness_ = LineageAuthority(dir_, "freshness_gate");
    precondition_ = LineageAuthority(dir_, "precondition_gate");
    groundcell::ProposerCandidate c;
    c.parent_id(0x51);
    c.proposer("language_proposer");
    c.id(LineageRecordId(STAGE_PROPOSER, c.parent_id(), LineageHashesOf(c).stable));
    groundcell::IntentRecord intent;
    intent.parent_id(c.id());
    intent.speaker("operator");
    intent.lineage().push_back(schema_.Pass(STAGE_PROPOSER, c.id(), c.parent_id(), LineageHashesOf(c), "language_proposer"));
    schema_.Seal(intent, STAGE_SCHEMA, c.id(), "schema_gate");
    grounded_.parent_id(intent.id());
    grounded_.snapshot_id(7);
    grounded_.contract_sha256("contract");
    grounded_.prov().expires_wall_ns(1000);
    grounded_.lineage(intent.lineage());
    grounding_.Seal(grounded_, STAGE_GROUNDING, intent.id(), "grounding_gate");
    fresh_ = grounded_;
    fresh_.parent_id(grounded_.id());
    freshness_.Seal(fresh_, STAGE_FRESHNESS, grounded_.id(), "freshness_gate");
  }
  std::string Judge(const groundcell::GroundedTask& t) const {
    return precondition_.CheckRecord(t, STAGE_PRECONDITION, t.parent_id());
  }
  testing::ScratchDir scratch_{"gc-signed-lineage-"};
  const std::string dir_ = scratch_.path();
  LineageAuthority schema_, grounding_, freshness_, precondition_;
  groundcell::GroundedTask grounded_, fresh_;
};

TEST_F(SignedLineageTest, ALineageSealedByEachGateIsWhole) {
  EXPECT_EQ(Judge(fresh_), "");
  EXPECT_EQ(fresh_.lineage().size(), 4u);
  for (const auto& p : fresh_.lineage()) EXPECT_EQ(p.signature().size(), 128u) << p.gate();
  // the ID follows from content and parent: the same record sealed again has the same ID
  groundcell::GroundedTask again = grounded_;
  again.parent_id(grounded_.id());
  again.lineage(grounded_.lineage());
  freshness_.Seal(again, STAGE_FRESHNESS, grounded_.id(), "freshness_gate");
  EXPECT_EQ(again.id(), fresh_.id());
}

TEST_F(SignedLineageTest, ARecordChangedAfterItsGateSignedItIsRefused) {
  groundcell::GroundedTask retargeted = fresh_;
  retargeted.snapshot_id(8);
  EXPECT_NE(Judge(retargeted).find("not what its gate signed"), std::string::npos) << Judge(retargeted);
  groundcell::GroundedTask later = fresh_;
  later.prov().expires_wall_ns(fresh_.prov().expires_wall_ns() + 60'000'000'000);  // a wall-clock field
  EXPECT_NE(Judge(later).find("not what its gate signed"), std::string::npos) << "an extended expiry is caught";
}

TEST_F(SignedLineageTest, AReplayUnderANewIdFailsEvenResignedByItsOwnGate) {
  groundcell::GroundedTask replay = fresh_;
  replay.id(0x0bad000000000001ull);
  replay.lineage().erase(replay.lineage().end() - 1);
  replay.lineage().push_back(
      freshness_.Pass(STAGE_FRESHNESS, replay.id(), replay.parent_id(), LineageHashesOf(replay), "freshness_gate"));
  EXPECT_NE(Judge(replay).find("ID is not derived"), std::string::npos) << Judge(replay);
}

TEST_F(SignedLineageTest, AGateCannotSignAnotherGatesPass) {
  groundcell::GroundedTask forged = fresh_;
  forged.lineage().erase(forged.lineage().end() - 1);
  groundcell::GatePass& g = forged.lineage()[2];
  g = freshness_.Pass(STAGE_GROUNDING, g.record(), g.parent(), {"x", g.content_sha256().to_string()}, "grounding_gate");
  freshness_.Seal(forged, STAGE_FRESHNESS, forged.parent_id(), "freshness_gate");
  EXPECT_EQ(Judge(forged), "lineage[2] (grounding_gate): the signature is not grounding_gate's");

  groundcell::GroundedTask unsigned_pass = fresh_;
  unsigned_pass.lineage()[1].signature("");
  EXPECT_EQ(Judge(unsigned_pass), "lineage[1] (schema_gate): the pass is not signed");

  groundcell::GroundedTask unknown = fresh_;
  unknown.lineage()[0].stage(STAGE_SCHEMA);  // structure first: the proposer's pass is missing
  EXPECT_NE(Judge(unknown), "");
}

TEST_F(SignedLineageTest, APassMustLinkToThePassBefore) {
  groundcell::GroundedTask spliced = fresh_;
  // grounding's real pass, but over a record whose parent is not the intent before it
  spliced.lineage()[2].parent(0x77);
  EXPECT_NE(Judge(spliced), "");
}

TEST_F(SignedLineageTest, APlainMeshChecksTheStructureOnly) {
  const LineageAuthority plain;
  EXPECT_FALSE(plain.secure());
  groundcell::GroundedTask unsigned_chain = fresh_;
  for (auto& p : unsigned_chain.lineage()) p.signature("");
  EXPECT_EQ(plain.CheckRecord(unsigned_chain, STAGE_PRECONDITION, unsigned_chain.parent_id()), "");
  unsigned_chain.lineage().erase(unsigned_chain.lineage().begin() + 3);
  EXPECT_EQ(plain.CheckRecord(unsigned_chain, STAGE_PRECONDITION, unsigned_chain.parent_id()), "no freshness_gate pass");
}

TEST_F(SignedLineageTest, AVerdictSpeaksOnlyForItsSignersStage) {
  groundcell::GateVerdict v;
  v.id(0x71);
  v.parent_id(fresh_.id());
  v.stage(STAGE_GROUNDING);
  v.outcome(OUTCOME_REJECT);
  v.reason(REASON_OBJECT_NOT_FOUND);
  v.lineage(grounded_.lineage());
  grounding_.SignAsPublisher(v);
  EXPECT_EQ(v.prov().publisher(), "grounding_gate");
  EXPECT_EQ(precondition_.CheckVerdict(v), "");
  groundcell::GateVerdict other = v;
  other.stage(STAGE_GEOMETRY);  // changed after signing
  EXPECT_EQ(precondition_.CheckVerdict(other), "its signature is not its publisher grounding_gate's");
  grounding_.SignAsPublisher(other);  // signed as itself, for another gate's stage
  EXPECT_EQ(precondition_.CheckVerdict(other), "a verdict of stage geometry published by grounding_gate");
  groundcell::GateVerdict claimed = other;
  claimed.prov().publisher("geometry_gate");  // naming the stage's gate, with grounding's signature
  EXPECT_EQ(precondition_.CheckVerdict(claimed), "its signature is not its publisher geometry_gate's");
  groundcell::GateVerdict bare = v;
  bare.signature("");
  EXPECT_EQ(precondition_.CheckVerdict(bare), "it is not signed by the identity that published it");
  EXPECT_EQ(LineageAuthority().CheckVerdict(bare), "") << "a plain mesh has no keys to check";
}

TEST_F(SignedLineageTest, SignaturesAndFullHashesStayOutOfCanonicalJson) {
  const nlohmann::json c = idl::ToJson(fresh_.lineage()[3], /*canonical=*/true);
  EXPECT_FALSE(c.contains("signature"));
  EXPECT_FALSE(c.contains("content_sha256"));
  EXPECT_TRUE(c.contains("parent"));
  const nlohmann::json full = idl::ToJson(fresh_.lineage()[3], /*canonical=*/false);
  EXPECT_EQ(full.at("signature").get<std::string>().size(), 128u);
}

}  // namespace
}  // namespace groundcell
