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
