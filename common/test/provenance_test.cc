// Gate lineage: what a downstream gate accepts, and the content hash an approver is shown.
#include "groundcell/provenance.hpp"

#include <gtest/gtest.h>

namespace groundcell {
namespace {

std::vector<groundcell::GatePass> UpToFreshness(uint64_t fresh_id) {
  return {MakePass(STAGE_PROPOSER, 11, "language_proposer"), MakePass(STAGE_SCHEMA, 12, "schema_gate"),
          MakePass(STAGE_GROUNDING, 13, "grounding_gate"), MakePass(STAGE_FRESHNESS, fresh_id, "freshness_gate")};
}

TEST(LineageGap, AWholeLineageEndingAtTheRecordPasses) {
  EXPECT_EQ(LineageGap(UpToFreshness(14), STAGE_PRECONDITION, 14), "");
  auto proposal = UpToFreshness(14);
  proposal.push_back(MakePass(STAGE_PRECONDITION, 15, "precondition_gate"));
  EXPECT_EQ(LineageGap(proposal, STAGE_GEOMETRY, 15), "");
}

TEST(LineageGap, ASkippedGateAWrongGateOrAForeignRecordIsAGap) {
  auto skipped = UpToFreshness(14);
  skipped.erase(skipped.begin() + 3);  // no freshness pass
  skipped.back().record(14);
  EXPECT_EQ(LineageGap(skipped, STAGE_PRECONDITION, 14), "no freshness_gate pass");
  auto impostor = UpToFreshness(14);
  impostor[2].gate("my_grounder");
  EXPECT_EQ(LineageGap(impostor, STAGE_PRECONDITION, 14), "lineage[2] names gate 'my_grounder', not grounding_gate");
  EXPECT_EQ(LineageGap(UpToFreshness(14), STAGE_PRECONDITION, 99), "the lineage does not end at the record itself");
  EXPECT_EQ(LineageGap(UpToFreshness(14), STAGE_FRESHNESS, 14), "the lineage has entries beyond the gates before this one");
  auto reordered = UpToFreshness(14);
  std::swap(reordered[1], reordered[2]);
  EXPECT_EQ(LineageGap(reordered, STAGE_PRECONDITION, 14), "expected a schema_gate pass at lineage[1]");
}

TEST(ProposalContentHash, CoversCallsGoalsAndProhibitionsOnly) {
  groundcell::Proposal p;
  p.parent_id(5);
  groundcell::SkillCall c;
  c.skill("grasp");
  c.version("2.1");
  p.skills().push_back(c);
  const std::string h = ProposalContentHash(p);
  EXPECT_EQ(h.size(), 64u);
  groundcell::Proposal q = p;
  q.id(77);  // its own ID, provenance and evidence are not content
  q.prov().use_time_s(3.0);
  EXPECT_EQ(ProposalContentHash(q), h);
  q.skills()[0].version("2.2");
  EXPECT_NE(ProposalContentHash(q), h);
  groundcell::Proposal r = p;
  groundcell::BoundProhibition avoid;
  avoid.entity(4);
  r.prohibitions().push_back(avoid);
  EXPECT_NE(ProposalContentHash(r), h);
}

}  // namespace
}  // namespace groundcell
