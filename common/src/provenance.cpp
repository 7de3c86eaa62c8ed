#include "groundcell/provenance.hpp"

#include "groundcell/clock.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"

namespace groundcell {

groundcell::Provenance MakeProvenance(const std::string& publisher, uint64_t root_id, const std::string& dialogue,
                                      const groundcell::VersionTuple& versions, double use_time_s) {
  groundcell::Provenance p;
  p.publisher(Bounded(publisher, 32));
  p.published_wall_ns(WallNowNs());
  p.use_time_s(use_time_s);
  p.root_id(root_id);
  p.dialogue(Bounded(dialogue, 64));
  p.versions(versions);
  return p;
}

groundcell::GatePass MakePass(Stage stage, uint64_t record, const std::string& gate) {
  groundcell::GatePass g;
  g.stage(stage);
  g.record(record);
  g.gate(Bounded(gate, 32));
  return g;
}

std::string LineageGap(const std::vector<groundcell::GatePass>& lineage, Stage stage, uint64_t parent) {
  static const std::vector<std::pair<Stage, const char*>> path{
      {STAGE_PROPOSER, ""},
      {STAGE_SCHEMA, "schema_gate"},
      {STAGE_GROUNDING, "grounding_gate"},
      {STAGE_FRESHNESS, "freshness_gate"},
      {STAGE_PRECONDITION, "precondition_gate"},
      {STAGE_GEOMETRY, "geometry_gate"},
      {STAGE_APPROVAL, "approval_gate"}};
  size_t at = 0;
  for (const auto& [want, gate] : path) {
    if (want >= stage) break;
    const std::string name = *gate == '\0' ? "proposer" : gate;
    if (at >= lineage.size()) return "no " + name + " pass";
    const groundcell::GatePass& p = lineage[at++];
    if (p.stage() != want) return "expected a " + name + " pass at lineage[" + std::to_string(at - 1) + "]";
    if (*gate != '\0' && p.gate().to_string() != gate)
      return "lineage[" + std::to_string(at - 1) + "] names gate '" + p.gate().to_string() + "', not " + gate;
  }
  if (at != lineage.size()) return "the lineage has entries beyond the gates before this one";
  if (lineage.empty() || lineage.back().record() != parent) return "the lineage does not end at the record itself";
  return "";
}

groundcell::SecurityEvent MakeLineageViolation(const std::string& gate, Stage stage, uint64_t input_id,
                                               const groundcell::Provenance& input_prov, const std::string& why) {
  groundcell::SecurityEvent e;
  e.parent_id(input_id);
  e.prov(MakeProvenance(gate, input_prov.root_id(), input_prov.dialogue().to_string(), input_prov.versions(),
                        input_prov.use_time_s()));
  e.kind(SECURITY_KIND_LINEAGE_VIOLATION);
  e.stage(stage);
  e.matched(Bounded(why, 128));
  e.id(DeriveRecordId("security", input_id, "lineage/" + why));
  return e;
}

std::string ProjectedContentHash(const groundcell::Projected& p) {
  groundcell::Projected c = p;
  c.id(0);
  c.prov(groundcell::Provenance{});
  c.lineage().clear();
  c.planning_time_ns(0);
  c.content_sha256("");
  return CanonicalRecordHash(c);
}

std::string ProposalContentHash(const groundcell::Proposal& p) {
  groundcell::Proposal c;
  c.parent_id(p.parent_id());
  c.skills(p.skills());
  c.goals(p.goals());
  c.prohibitions(p.prohibitions());
  return CanonicalRecordHash(c);
}

groundcell::DialogueState MakeDialogueState(const std::string& dialogue, Outcome outcome, QuestionKind kind,
                                            const std::string& ref, uint32_t asked_before, uint64_t verdict_id) {
  const bool clarify = outcome == OUTCOME_CLARIFY;
  groundcell::DialogueState ds;
  ds.dialogue(Bounded(dialogue, 64));
  ds.ref(Bounded(ref, 16));
  ds.questions_asked(asked_before + (clarify ? 1 : 0));
  ds.open_question(clarify ? kind : QUESTION_KIND_NONE);
  ds.question_id(clarify ? verdict_id : 0);
  return ds;
}

groundcell::Instruction MakeInstruction(const std::string& publisher, const std::string& dialogue,
                                        const std::string& speaker, const std::string& text, double said_at_s,
                                        const std::string& scene_ref) {
  groundcell::Instruction in;
  in.turn(1);
  in.speaker(Bounded(speaker, 32));
  in.language("en");
  in.text_sha256(Sha256Hex(text));
  in.text_bytes(static_cast<uint32_t>(text.size()));
  in.text(Bounded(text, 4096));
  in.said_at_s(said_at_s);
  in.scene_ref(Bounded(scene_ref, 256));
  // the scene joins the derivation only when there is one, so scene-less IDs stay as they were
  in.id(DeriveRecordId("instruction", 0,
                       dialogue + "\n" + speaker + "\n" + text + (scene_ref.empty() ? "" : "\n" + scene_ref)));
  in.prov(MakeProvenance(publisher, in.id(), dialogue, {}, said_at_s));
  in.prov().turn_id(in.id());  // the proposer sets the turn's deadline from its cell's budget
  return in;
}

std::string Bounded(std::string_view text, size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  size_t n = max_bytes;
  // back off continuation bytes so the cut lands on a character boundary
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xc0) == 0x80) --n;
  return std::string(text.substr(0, n));
}

}  // namespace groundcell
