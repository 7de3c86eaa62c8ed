#include "controller_core.hpp"

#include <set>

#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/signed_lineage.hpp"

namespace groundcell::controller {

namespace {

template <class Seq>
std::string Canonical(const Seq& items) {
  std::string out;
  for (const auto& x : items) out += CanonicalDump(idl::ToJson(x, true)) + "\n";
  return out;
}

}  // namespace

bool Simulates(const std::string& skill_name) {
  static const std::set<std::string> kSimulated{"grasp", "transport", "precontact", "insert",
                                                "place", "release",   "retreat"};
  return kSimulated.count(skill_name) != 0;
}

std::string Refusal(const groundcell::Sent& sent, const groundcell::Projected* projected,
                    const skills::SkillLibrary& library, const LineageAuthority& authority) {
  const std::vector<groundcell::GatePass> lineage(sent.lineage().begin(), sent.lineage().end());
  if (const std::string gap = authority.CheckRecord(sent, STAGE_CONTROLLER, sent.projected_id()); !gap.empty()) {
    return "its lineage does not show every gate: " + gap;
  }
  if (projected == nullptr) return "the projection it names (" + HexU64(sent.projected_id()) + ") never reached the stub";
  uint64_t geometry_pass = 0;
  for (const auto& g : lineage) {
    if (g.stage() == STAGE_GEOMETRY) geometry_pass = g.record();
  }
  if (geometry_pass != projected->id()) return "its lineage names another projection than the one it carries";
  if (authority.secure()) {
    // the projection it names is the one the geometry gate signed, not one rewritten since
    for (const auto& g : lineage) {
      if (g.stage() == STAGE_GEOMETRY && g.content_sha256().to_string() != LineageHashesOf(*projected).full) {
        return "the projection it names is not what geometry_gate signed";
      }
    }
  }
  if (ProjectedContentHash(*projected) != projected->content_sha256().to_string()) {
    return "the projection it names does not match its own content hash";
  }
  if (sent.content_sha256() != projected->content_sha256()) {
    return "its content hash " + sent.content_sha256().to_string() + " is not the approved projection's " +
           projected->content_sha256().to_string();
  }
  if (Canonical(sent.skills()) != Canonical(projected->skills())) return "its skill chain is not the approved one";
  if (Canonical(sent.path()) != Canonical(projected->path())) return "its joint path is not the approved one";
  if (sent.path().empty()) return "it carries no joint path";
  for (const auto& c : sent.skills()) {
    const std::string id = c.skill().to_string() + "@" + c.version().to_string();
    if (library.Find(id) == nullptr) return "skill " + id + " is not in the allowlisted library";
    if (!Simulates(c.skill().to_string())) return "skill " + id + " has no simulation in the controller stub";
  }
  return "";
}

}  // namespace groundcell::controller
