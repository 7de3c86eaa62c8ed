#include "approval_request.hpp"

#include <algorithm>
#include <cstdio>

#include "gc_records_enums.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/units.hpp"

namespace groundcell::approval {

namespace {

std::string Fmt(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

std::string Arg(const groundcell::SkillArg& a) {
  const std::string name = a.name().to_string();
  switch (a.kind()) {
    case ARG_KIND_ENTITY:
      return name + "=instance " + std::to_string(a.entity()) + (a.part().size() == 0 ? "" : "." + a.part().to_string());
    case ARG_KIND_PART:
      return name + "=part " + a.part().to_string() + " of instance " + std::to_string(a.entity());
    case ARG_KIND_FIXTURE:
      return name + "=socket " + a.fixture_label().to_string();
    case ARG_KIND_POSE: {
      const auto& p = a.pose().position();
      char b[96];
      std::snprintf(b, sizeof b, "=(%.3f, %.3f, %.3f) m", p[0], p[1], p[2]);
      return name + b;
    }
    case ARG_KIND_QUANTITY:
      if (!a.amount().has_value()) return name + "=(missing)";
      return name + "=" + Fmt("%g", a.amount().value()) + " " + std::string(UnitSymbol(a.amount().unit()));
    case ARG_KIND_ENUM:
      return name + "=#" + std::to_string(a.enum_index());
    case ARG_KIND_NONE:
      break;
  }
  return name;
}

/** The oldest wall-clock age (ns) among `links` at `now_wall_ns`, calibration left out (it is old by design). */
int64_t OldestAge(const std::vector<groundcell::EvidenceLink>& links, int64_t now_wall_ns) {
  int64_t oldest = 0;
  for (const auto& e : links) {
    if (e.observed_wall_ns() <= 0 || e.kind() == EVIDENCE_KIND_CALIBRATION) continue;
    oldest = std::max(oldest, now_wall_ns - e.observed_wall_ns());
  }
  return oldest;
}

}  // namespace

std::pair<std::string, double> ContactOf(const groundcell::Projected& p, const CellConfig& cell) {
  for (const auto& c : p.skills()) {
    if (!c.makes_contact()) continue;
    const std::string id = c.skill().to_string() + "@" + c.version().to_string();
    for (const ContactApproval& a : cell.contact_skills) {
      if (a.skill == id) return {id, a.max_force_n};
    }
    return {id, 0};  // the geometry gate lets no such projection through; shown as "no approved limit"
  }
  return {"", 0};
}

std::vector<std::string> DescribeChain(const groundcell::Projected& p) {
  std::vector<std::string> out;
  for (const auto& c : p.skills()) {
    std::string line = std::to_string(c.step()) + " " + c.skill().to_string() + "@" + c.version().to_string() + "(";
    for (size_t i = 0; i < c.args().size(); ++i) line += (i ? ", " : "") + Arg(c.args()[i]);
    line += ")";
    if (c.makes_contact()) line += " contact";
    out.push_back(line);
  }
  return out;
}

groundcell::ApprovalRequest ComposeRequest(const RequestInputs& in, const CellConfig& cell) {
  const groundcell::Projected& p = *in.projected;
  groundcell::ApprovalRequest r;
  r.parent_id(p.id());
  r.content_sha256(p.content_sha256());
  std::string said;
  for (size_t i = 0; i < in.said.size(); ++i) said += (i ? " / " : "") + in.said[i];
  r.instruction_text(Bounded(said, 1024));
  if (in.intent != nullptr) {
    r.speaker(in.intent->speaker());
    r.contract_sha256(in.intent->contract_sha256());
    r.intent(in.intent->intent());
  }
  std::vector<groundcell::EvidenceLink> links;
  if (in.fresh != nullptr) {
    r.bindings(in.fresh->bindings());
    r.goals(in.fresh->goals());
    r.prohibitions(in.fresh->prohibitions());
    links.assign(in.fresh->evidence().begin(), in.fresh->evidence().end());
    // each binding's evidence with its age as of now, which is what the person weighs
    for (auto& b : r.bindings()) {
      if (b.evidence().observed_wall_ns() > 0) b.evidence().wall_age_ns(in.now_wall_ns - b.evidence().observed_wall_ns());
    }
  }
  r.skills(p.skills());
  r.precontact_pose(p.precontact_pose());
  r.axis_alignment_error_deg(p.axis_alignment_error_deg());
  r.path_length_rad(p.path_length_rad());
  r.path_waypoints(static_cast<uint32_t>(p.path().size()));
  r.min_clearance_m(p.min_clearance_m());
  const auto [contact, force] = ContactOf(p, cell);
  r.contact_skill(Bounded(contact, 48));
  r.max_force_n(force);
  r.oldest_evidence_age_ns(OldestAge(links, in.now_wall_ns));
  r.timeout_s(in.timeout_s);

  // the summary: what will happen, on what, and how close it passes, in one paragraph; no wall
  // clock in it (the ages are fields of their own), so a replay gives the same request
  std::string s = "\"" + said + "\"";
  if (in.intent != nullptr) s += " (" + in.intent->speaker().to_string() + ")";
  s += ". Goals:";
  for (const auto& g : r.goals()) s += " " + g.text().to_string() + ";";
  for (const auto& x : r.prohibitions()) s += " " + x.text().to_string() + ";";
  s += " Bound:";
  for (const auto& b : r.bindings()) {
    s += " " + b.ref().to_string() + "=" +
         (b.fixture_label().size() == 0 ? b.instance_label().to_string() : "socket " + b.fixture_label().to_string()) +
         Fmt(" (score %.2f)", b.score()) + ";";
  }
  s += " Chain:";
  for (const std::string& line : DescribeChain(p)) s += " " + line + ";";
  if (p.precontact_pose().valid()) {
    const auto& q = p.precontact_pose().position();
    char b[96];
    std::snprintf(b, sizeof b, " Pre-contact at (%.3f, %.3f, %.3f) m.", q[0], q[1], q[2]);
    s += b;
  }
  s += " Path: " + std::to_string(p.path().size()) + " waypoints, " + Fmt("%.2f rad", p.path_length_rad()) +
       ", min clearance " + Fmt("%.1f mm", p.min_clearance_m() * 1000) + ".";
  if (!contact.empty()) {
    s += " Contact: " + contact + (force > 0 ? ", at most " + Fmt("%g N", force) : ", no approved force limit") + ".";
  }
  r.summary(Bounded(s, 1024));
  return r;
}

}  // namespace groundcell::approval
