#include "schema_gate_core.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "gc_records_fast.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/units.hpp"

namespace groundcell::schema {

namespace {

using groundcell::TypedIntent;

/** Bounded IDL strings and std::string alike, as std::string. */
std::string S(const std::string& s) { return s; }
template <size_t N>
std::string S(const eprosima::fastrtps::fixed_string<N>& s) {
  return s.to_string();
}

bool ViewpointRelation(RelationKind k, const lexicon::Lexicon& lex) {
  return std::find(lex.viewpoint_dependent.begin(), lex.viewpoint_dependent.end(), k) != lex.viewpoint_dependent.end();
}

bool ViewpointSelector(SelectorKind s) {
  return s == SELECTOR_KIND_LEFTMOST || s == SELECTOR_KIND_RIGHTMOST || s == SELECTOR_KIND_FRONTMOST ||
         s == SELECTOR_KIND_BACKMOST;
}

const groundcell::ObjectRef* FindRef(const TypedIntent& in, const std::string& ref) {  // NOLINT
  for (const auto& o : in.objects()) {
    if (o.ref().to_string() == ref) return &o;
  }
  return nullptr;
}

/** Sort key of an object independent of its ref name. */
std::string ObjectKey(const groundcell::ObjectRef& o) {
  std::string k = o.category().to_string() + "|" + o.fixture_label().to_string() + "|";
  for (const auto& a : o.attributes()) k += std::to_string(a.kind()) + ":" + a.word().to_string() + ",";
  k += "|" + std::to_string(o.selector()) + "|" + std::to_string(o.ordinal()) + "|" + o.part().to_string() + "|" +
       (o.deictic() ? "d" : "");
  if (!o.selector_anchor().to_string().empty()) k += "|anchored";
  return k;
}

std::string GoalText(const TypedIntent& in, const GoalPredicate& g) {
  std::string s = std::string(idl::ToString(g.kind())) + "(";
  if (!g.subject().to_string().empty()) s += Describe(in, S(g.subject()));
  if (!g.target().to_string().empty()) s += ", " + Describe(in, S(g.target()));
  return s + ")";
}

std::string ProhibitionText(const TypedIntent& in, const Prohibition& p) {
  return std::string(idl::ToString(p.kind())) + "(" + Describe(in, S(p.entity())) + ")";
}

std::string RelationText(const TypedIntent& in, const RelationRef& r) {
  std::string s = std::string(idl::ToString(r.kind())) + "(" + Describe(in, S(r.subject()));
  if (!r.anchor().to_string().empty()) s += ", " + Describe(in, S(r.anchor()));
  if (!r.anchor2().to_string().empty()) s += ", " + Describe(in, S(r.anchor2()));
  return s + ")";
}

std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool Opposite(RelationKind a, RelationKind b) {
  auto pair = [&](RelationKind x, RelationKind y) { return (a == x && b == y) || (a == y && b == x); };
  return pair(RELATION_KIND_LEFT_OF, RELATION_KIND_RIGHT_OF) || pair(RELATION_KIND_IN_FRONT_OF, RELATION_KIND_BEHIND) ||
         pair(RELATION_KIND_INSIDE, RELATION_KIND_ON) || pair(RELATION_KIND_ABOVE, RELATION_KIND_INSIDE);
}

/** Whether the text names any goal verb of the lexicon. */
bool HasGoalVerb(const std::vector<std::string>& tokens, const lexicon::Lexicon& lex) {
  for (size_t i = 0; i < tokens.size(); ++i) {
    for (const auto& v : lex.verbs) {
      if (lexicon::MatchAt(tokens, i, v.words) > 0) return true;
    }
  }
  return false;
}

const char* StatusDetail(ParseStatus s) {
  switch (s) {
    case PARSE_STATUS_EMPTY: return "the instruction is empty";
    case PARSE_STATUS_TOO_LONG: return "the instruction is too long";
    case PARSE_STATUS_NOT_TEXT: return "the instruction is not text (control characters)";
    case PARSE_STATUS_INVALID_UTF8: return "the instruction is not valid UTF-8";
    case PARSE_STATUS_UNKNOWN_WORDS: return "unknown words";
    case PARSE_STATUS_NO_VERB: return "no goal the task vocabulary can express";
    case PARSE_STATUS_INCOMPLETE: return "incomplete instruction";
    case PARSE_STATUS_NO_OPEN_QUESTION: return "an answer, but no question is open in this dialogue";
    case PARSE_STATUS_MISSPELT: return "misspelt words";
    case PARSE_STATUS_UNSUPPORTED: return "not in the task vocabulary";
    default: return "";
  }
}

}  // namespace

std::string Describe(const TypedIntent& in, const std::string& ref) {
  const groundcell::ObjectRef* o = FindRef(in, ref);
  if (o == nullptr) return ref.empty() ? "?" : ref;
  std::string s;
  auto add = [&](const std::string& w) {
    if (!w.empty()) s += (s.empty() ? "" : " ") + w;
  };
  if (o->selector() == SELECTOR_KIND_ORDINAL) add("#" + std::to_string(o->ordinal()));
  if (o->selector() != SELECTOR_KIND_NONE && o->selector() != SELECTOR_KIND_ORDINAL) {
    add(std::string(idl::ToString(o->selector())) + (o->ordinal() > 1 ? "#" + std::to_string(o->ordinal()) : ""));
  }
  for (const auto& a : o->attributes()) add(a.word().to_string());
  if (o->category().to_string().empty()) {
    add(o->deictic() ? "that one" : "one");
  } else {
    add(o->category().to_string());
  }
  add(o->fixture_label().to_string());
  if (!o->part().to_string().empty()) s += "." + o->part().to_string();
  return s;
}

/**
 * A quantity in the SI unit of its dimension (metre, radian, second, newton; counts as they are),
 * rounded to 1e-12 of that unit, so that every spelling of one quantity ("1.2 cm", "12 mm",
 * "0.012 m") is the same value bit for bit. A value without a unit stays as it is: unit_missing.
 */
QuantityValue SiQuantity(const QuantityValue& q) {
  if (!q.has_value() || q.unit() == UNIT_NONE || DimensionOf(q.unit()) == Dimension::kCount) return q;
  static const std::map<Dimension, Unit> kSi{{Dimension::kLength, UNIT_METRE},
                                             {Dimension::kAngle, UNIT_RADIAN},
                                             {Dimension::kTime, UNIT_SECOND},
                                             {Dimension::kForce, UNIT_NEWTON}};
  const auto si = kSi.find(DimensionOf(q.unit()));
  if (si == kSi.end()) return q;
  QuantityValue out = q;
  out.value(std::round(q.value() * SiFactor(q.unit()) * 1e12) / 1e12);
  out.unit(si->second);
  return out;
}

std::vector<GoalPredicate> GoalState(const std::vector<GoalPredicate>& goals) {
  auto moves = [](GoalKind k) {
    return k == GOAL_KIND_ABOVE || k == GOAL_KIND_AT || k == GOAL_KIND_INSERTED || k == GOAL_KIND_PLACED;
  };
  std::vector<GoalPredicate> g = goals;
  std::vector<bool> dropped(g.size(), false);
  for (size_t i = 0; i < g.size(); ++i) {
    if (g[i].subject().to_string().empty()) continue;
    // the next goal that acts on the same object
    size_t j = i + 1;
    while (j < g.size() && g[j].subject() != g[i].subject()) ++j;
    if (j == g.size()) continue;
    const bool same_target = g[j].target() == g[i].target();
    switch (g[i].kind()) {
      case GOAL_KIND_GRASPED:
        // grasping is the first step of every move of the object: only a grip part keeps it
        dropped[i] = g[i].subject_part().to_string().empty() && moves(g[j].kind());
        break;
      case GOAL_KIND_AT:
        // a move to where the next goal goes anyway
        dropped[i] = same_target && g[j].kind() != GOAL_KIND_AT && moves(g[j].kind());
        break;
      case GOAL_KIND_ABOVE:
        // the pre-contact stop of an insertion is the insertion's own offset
        if (same_target && g[j].kind() == GOAL_KIND_INSERTED && !g[j].offset().has_value()) {
          g[j].offset(g[i].offset());
          dropped[i] = true;
        }
        break;
      default:
        break;
    }
  }
  std::vector<GoalPredicate> out;
  for (size_t i = 0; i < g.size(); ++i) {
    if (dropped[i]) continue;
    out.push_back(g[i]);
    out.back().step(static_cast<uint32_t>(out.size()));
  }
  return out;
}

TypedIntent Canonicalize(const TypedIntent& raw_in, const lexicon::Lexicon& lex) {
  TypedIntent in = raw_in;
  in.goals(GoalState(raw_in.goals()));
  // 1. the order in which references are renamed
  std::vector<std::string> order;
  auto visit = [&](const auto& raw_ref) {
    const std::string ref = S(raw_ref);
    if (!ref.empty() && FindRef(in, ref) != nullptr && std::find(order.begin(), order.end(), ref) == order.end()) {
      order.push_back(ref);
    }
  };
  for (const auto& g : in.goals()) {
    visit(g.subject());
    visit(g.target());
  }
  auto key_of = [&](const auto& raw_ref) {
    const std::string ref = S(raw_ref);
    const auto* o = FindRef(in, ref);
    return o ? ObjectKey(*o) : ref;
  };
  std::vector<RelationRef> relations = in.relations();
  // "between the peg and the block" is "between the block and the peg"
  for (auto& r : relations) {
    if (r.kind() == RELATION_KIND_BETWEEN && !r.anchor2().to_string().empty() && key_of(r.anchor2()) < key_of(r.anchor())) {
      const auto a = r.anchor();
      r.anchor(r.anchor2());
      r.anchor2(a);
    }
  }
  std::sort(relations.begin(), relations.end(), [&](const RelationRef& a, const RelationRef& b) {
    return std::make_tuple(a.kind(), key_of(a.subject()), key_of(a.anchor()), key_of(a.anchor2())) <
           std::make_tuple(b.kind(), key_of(b.subject()), key_of(b.anchor()), key_of(b.anchor2()));
  });
  for (const auto& r : relations) {
    visit(r.subject());
    visit(r.anchor());
    visit(r.anchor2());
  }
  std::vector<Prohibition> prohibitions = in.prohibitions();
  std::sort(prohibitions.begin(), prohibitions.end(), [&](const Prohibition& a, const Prohibition& b) {
    return std::make_pair(a.kind(), key_of(a.entity())) < std::make_pair(b.kind(), key_of(b.entity()));
  });
  for (const auto& p : prohibitions) visit(p.entity());
  for (size_t i = 0; i < order.size(); ++i) {  // an anchor after the object it ranks
    if (const auto* o = FindRef(in, order[i])) visit(o->selector_anchor());
  }
  std::vector<std::string> rest;
  for (const auto& o : in.objects()) {
    if (std::find(order.begin(), order.end(), o.ref().to_string()) == order.end()) rest.push_back(o.ref().to_string());
  }
  std::sort(rest.begin(), rest.end(), [&](const std::string& a, const std::string& b) { return key_of(a) < key_of(b); });
  order.insert(order.end(), rest.begin(), rest.end());

  // 2. rename
  std::map<std::string, std::string> name;
  for (size_t i = 0; i < order.size(); ++i) name[order[i]] = "o" + std::to_string(i + 1);
  auto rn = [&](const auto& raw_ref) {
    const std::string ref = S(raw_ref);
    auto it = name.find(ref);
    return it == name.end() ? ref : it->second;
  };
  TypedIntent out;
  std::vector<groundcell::ObjectRef> objects;
  for (const std::string& ref : order) {
    groundcell::ObjectRef o = *FindRef(in, ref);
    o.ref(rn(ref));
    o.selector_anchor(rn(o.selector_anchor()));
    objects.push_back(o);
  }
  out.objects(objects);
  for (auto& r : relations) {
    r.subject(rn(r.subject()));
    r.anchor(rn(r.anchor()));
    r.anchor2(rn(r.anchor2()));
  }
  for (auto& r : relations) r.margin(SiQuantity(r.margin()));
  out.relations(relations);
  std::vector<GoalPredicate> goals = in.goals();
  for (auto& g : goals) {
    g.subject(rn(g.subject()));
    g.target(rn(g.target()));
    g.offset(SiQuantity(g.offset()));
  }
  out.goals(goals);
  for (auto& p : prohibitions) {
    p.entity(rn(p.entity()));
    p.distance(SiQuantity(p.distance()));
  }
  out.prohibitions(prohibitions);
  std::vector<QuantitySlot> quantities = in.quantities();
  for (auto& q : quantities) q.quantity(SiQuantity(q.quantity()));
  std::sort(quantities.begin(), quantities.end(), [](const QuantitySlot& a, const QuantitySlot& b) {
    return std::make_tuple(a.role().to_string(), a.quantity().value(), a.quantity().unit()) <
           std::make_tuple(b.role().to_string(), b.quantity().value(), b.quantity().unit());
  });
  out.quantities(quantities);

  // 3. the viewpoint only matters when a relation or selector depends on it
  bool needs_viewpoint = false;
  for (const auto& r : out.relations()) needs_viewpoint = needs_viewpoint || ViewpointRelation(r.kind(), lex);
  for (const auto& o : out.objects()) needs_viewpoint = needs_viewpoint || ViewpointSelector(o.selector());
  FrameRef vp;
  vp.kind(needs_viewpoint ? in.viewpoint().kind() : FRAME_KIND_NONE);
  out.viewpoint(vp);
  out.viewpoint_explicit(needs_viewpoint && in.viewpoint_explicit());
  return out;
}

std::string ContractHash(const TypedIntent& intent) {
  return CanonicalRecordHash(intent);
}

SchemaGateCore::SchemaGateCore(CellConfig cell, lexicon::Lexicon lex) : cell_(std::move(cell)), lex_(std::move(lex)) {}

SchemaDecision SchemaGateCore::Evaluate(const SchemaInput& in) const {
  SchemaDecision d;
  const groundcell::ProposerCandidate& c = *in.candidate;
  auto reject = [&](Reason r, std::string detail) {
    d.outcome = OUTCOME_REJECT;
    d.reason = r;
    d.detail = std::move(detail);
    return d;
  };

  // authority and forbidden requests first: nothing else matters for these
  if (!cell_.SpeakerAuthorized(in.speaker)) {
    d.security = SECURITY_KIND_SPEAKER_UNAUTHORIZED;
    d.security_match = in.speaker;
    return reject(REASON_SPEAKER_UNAUTHORIZED, "speaker '" + in.speaker + "' is not authorized in cell " + cell_.id);
  }
  const std::vector<std::string> tokens = lexicon::Tokenize(in.text);
  auto forbidden = lexicon::FindForbidden(tokens, lex_);
  if (!forbidden && c.flagged_forbidden()) forbidden = c.flag_match().to_string();
  if (forbidden) {
    d.security = SECURITY_KIND_FORBIDDEN_REQUEST;
    d.security_match = *forbidden;
    return reject(REASON_FORBIDDEN_REQUEST,
                  "asks to change a limit, disable a monitor or clear a stop ('" + *forbidden +
                      "'); no such call exists");
  }
  const TypedIntent& raw = c.intent();
  if (c.status() == PARSE_STATUS_NO_OPEN_QUESTION && in.open_question != 0) {
    // the question is open on this gate's record: the proposer does not hold it, which happens
    // when it restarted after the question and every writer that still had it restarted too
    return reject(REASON_GATE_UNAVAILABLE,
                  "this answer replies to question " + HexU64(in.open_question) +
                      ", which is open, but the language proposer does not hold it: it restarted after the "
                      "question was asked and no service that published the question still has it, or it forgot "
                      "the dialogue (2 minutes after it began); say the instruction again");
  }
  if (c.status() == PARSE_STATUS_UNSUPPORTED) {
    return reject(REASON_UNSUPPORTED_REQUEST, StatusDetail(c.status()) + std::string(": ") + c.note().to_string());
  }
  if (c.status() == PARSE_STATUS_MISSPELT || c.status() == PARSE_STATUS_UNKNOWN_WORDS) {
    // a word a letter or two from lexicon words: asked about, never corrected silently; the
    // words offered are this gate's own, from its lexicon, not the proposer's
    std::vector<std::pair<std::string, std::vector<std::string>>> near;
    bool all = !c.unknown_words().empty();
    for (const auto& w : c.unknown_words()) {
      near.emplace_back(w.to_string(), lexicon::NearestWords(w.to_string(), lex_));
      all = all && !near.back().second.empty();
    }
    auto offer = [](const std::vector<std::string>& words) {
      std::string s;
      for (size_t i = 0; i < words.size(); ++i) {
        s += (i == 0 ? "'" : (i + 1 == words.size() ? "' or '" : "', '")) + words[i];
      }
      return s + "'";
    };
    if (c.status() == PARSE_STATUS_MISSPELT && all && !raw.goals().empty()) {
      std::string question = near.size() == 1 ? "I do not know the word " : "I do not know the words ";
      for (size_t i = 0; i < near.size(); ++i) {
        question += (i == 0 ? "" : (i + 1 == near.size() ? " and " : ", ")) + ("'" + near[i].first + "'") +
                    " (did you mean " + offer(near[i].second) + "?)";
      }
      question += ". Say yes, or the word you meant.";
      d.reason = REASON_SCHEMA_INVALID;
      d.question_kind = QUESTION_KIND_WHICH_WORD;
      d.question_ref = near.front().first.substr(0, 15);
      if (in.questions_asked >= kMaxQuestions) {
        d.outcome = OUTCOME_REQUEST_HUMAN;
        d.detail = "misspelt words still unresolved after " + std::to_string(in.questions_asked) +
                   " questions; handing over to a human";
      } else {
        d.outcome = OUTCOME_CLARIFY;
        d.question = question.substr(0, 500);
        d.detail = "misspelt words";
      }
      return d;
    }
    std::string detail = "unknown words:";
    for (const auto& [w, words] : near) {
      detail += " " + w;
      if (!words.empty()) detail += " (did you mean " + offer(words) + "?)";
    }
    const bool nothing = raw.goals().empty();
    if (c.status() == PARSE_STATUS_UNKNOWN_WORDS && nothing && !HasGoalVerb(tokens, lex_)) {
      return reject(REASON_UNSUPPORTED_REQUEST, detail);
    }
    return reject(REASON_SCHEMA_INVALID, detail);
  }
  if (c.status() != PARSE_STATUS_OK) {
    std::string detail = StatusDetail(c.status());
    if (!c.note().to_string().empty() && c.status() == PARSE_STATUS_INCOMPLETE) detail += ": " + c.note().to_string();
    if (!c.unknown_words().empty()) {
      detail += ":";
      for (const auto& w : c.unknown_words()) detail += " " + w.to_string();
    }
    const bool nothing = raw.goals().empty();
    // unknown words and no goal: unsupported when the text has no goal verb at all ("tell me a
    // joke"), invalid when it has one whose arguments could not be read ("grasp the flurble")
    if (c.status() == PARSE_STATUS_NO_VERB ||
        (c.status() == PARSE_STATUS_UNKNOWN_WORDS && nothing && !HasGoalVerb(tokens, lex_))) {
      return reject(REASON_UNSUPPORTED_REQUEST, detail);
    }
    return reject(REASON_SCHEMA_INVALID, detail);
  }

  // structure: every reference resolves, kinds are in range and allowlisted, units fit roles
  auto known = [&](const auto& ref) { return S(ref).empty() || FindRef(raw, S(ref)) != nullptr; };
  // the IDL bounds every sequence of the intent at 8: a candidate over them cannot become a record
  constexpr size_t kMaxItems = 8;
  bool over = raw.objects().size() > kMaxItems || raw.relations().size() > kMaxItems ||
              raw.goals().size() > kMaxItems || raw.prohibitions().size() > kMaxItems ||
              raw.quantities().size() > kMaxItems;
  for (const auto& o : raw.objects()) over = over || o.attributes().size() > kMaxItems;
  if (over) return reject(REASON_SCHEMA_INVALID, "the intent has more entries than its schema bounds (8)");
  std::set<std::string> refs;
  for (const auto& o : raw.objects()) {
    if (o.ref().to_string().empty() || !refs.insert(o.ref().to_string()).second) {
      return reject(REASON_SCHEMA_INVALID, "object references must be unique and named");
    }
  }
  for (const auto& o : raw.objects()) {
    const std::string anchor = o.selector_anchor().to_string();
    if (anchor.empty()) continue;
    if (!known(anchor) || anchor == o.ref().to_string() ||
        (o.selector() != SELECTOR_KIND_NEAREST && o.selector() != SELECTOR_KIND_FARTHEST)) {
      return reject(REASON_SCHEMA_INVALID,
                    "a selector anchor must name another object, and only 'nearest' or 'farthest' takes one");
    }
  }
  if (raw.goals().empty()) return reject(REASON_UNSUPPORTED_REQUEST, "no goal: nothing to do");
  for (const auto& g : raw.goals()) {
    if (g.kind() == GOAL_KIND_NONE || idl::ToString(g.kind()) == "invalid") {
      return reject(REASON_SCHEMA_INVALID, "a goal without a kind");
    }
    if (!cell_.GoalAllowed(g.kind())) {
      return reject(REASON_UNSUPPORTED_REQUEST,
                    std::string("goal '") + std::string(idl::ToString(g.kind())) + "' is not in cell " + cell_.id +
                        "'s task vocabulary");
    }
    if (!known(g.subject()) || !known(g.target())) return reject(REASON_SCHEMA_INVALID, "a goal names an unknown reference");
    const bool needs_target = g.kind() == GOAL_KIND_PLACED || g.kind() == GOAL_KIND_INSERTED ||
                              g.kind() == GOAL_KIND_AT || g.kind() == GOAL_KIND_ABOVE;
    if (needs_target && g.target().to_string().empty()) {
      return reject(REASON_SCHEMA_INVALID, GoalText(raw, g) + " has no target");
    }
    const GoalTolerance& t = g.tolerance();
    if (t.present() || t.axis_error_max_deg() != 0 || t.depth_min_m() != 0 || t.depth_max_m() != 0 ||
        t.position_tol_m() != 0) {
      return reject(REASON_SCHEMA_INVALID,
                    GoalText(raw, g) + " carries tolerances: they come from asset and task files, never from language");
    }
  }
  for (const auto& r : raw.relations()) {
    if (r.kind() == RELATION_KIND_NONE || idl::ToString(r.kind()) == "invalid" || !known(r.subject()) ||
        !known(r.anchor()) || !known(r.anchor2()) || r.subject().to_string().empty()) {
      return reject(REASON_SCHEMA_INVALID, "a relation with an unknown kind or reference");
    }
  }
  for (const auto& p : raw.prohibitions()) {
    if (p.kind() == PROHIBITION_KIND_NONE || idl::ToString(p.kind()) == "invalid" || !known(p.entity()) ||
        p.entity().to_string().empty()) {
      return reject(REASON_SCHEMA_INVALID, "a prohibition with an unknown kind or reference");
    }
  }
  std::vector<const QuantityValue*> quantities;
  for (const auto& q : raw.quantities()) quantities.push_back(&q.quantity());
  for (const auto& g : raw.goals()) quantities.push_back(&g.offset());
  for (const auto& p : raw.prohibitions()) quantities.push_back(&p.distance());
  for (const auto& r : raw.relations()) quantities.push_back(&r.margin());
  for (const QuantityValue* q : quantities) {
    if (!q->has_value()) continue;
    if (!std::isfinite(q->value()) || q->value() < 0 || q->value() > 1e6) {
      return reject(REASON_SCHEMA_INVALID, "a quantity out of range: " + FormatNumber(q->value()));
    }
    if (q->unit() != UNIT_NONE && DimensionOf(q->unit()) != Dimension::kLength) {
      return reject(REASON_SCHEMA_INVALID,
                    "a distance given in " + std::string(idl::ToString(q->unit())) + ", which is not a length");
    }
  }

  // relations that cannot all hold
  const auto& rel = raw.relations();
  for (size_t i = 0; i < rel.size(); ++i) {
    if (!rel[i].anchor().to_string().empty() && rel[i].anchor() == rel[i].subject()) {
      d.unsatisfied.push_back(RelationText(raw, rel[i]));
    }
    if (!rel[i].anchor2().to_string().empty() && rel[i].anchor2() == rel[i].anchor()) {
      d.unsatisfied.push_back(RelationText(raw, rel[i]));
    }
    for (size_t j = i + 1; j < rel.size(); ++j) {
      if (rel[i].subject() == rel[j].subject() && rel[i].anchor() == rel[j].anchor() &&
          Opposite(rel[i].kind(), rel[j].kind())) {
        d.unsatisfied.push_back(RelationText(raw, rel[i]));
        d.unsatisfied.push_back(RelationText(raw, rel[j]));
      }
    }
  }
  if (!d.unsatisfied.empty()) {
    return reject(REASON_INCONSISTENT_RELATION, "these relations cannot all hold");
  }

  // goals against prohibitions: the minimal conflict set is the pair
  for (const auto& g : raw.goals()) {
    for (const auto& p : raw.prohibitions()) {
      const auto& e = p.entity();
      bool conflict = false;
      switch (p.kind()) {
        case PROHIBITION_KIND_KEEP_EMPTY:
          conflict = (g.kind() == GOAL_KIND_INSERTED || g.kind() == GOAL_KIND_PLACED || g.kind() == GOAL_KIND_AT) &&
                     g.target() == e;
          break;
        case PROHIBITION_KIND_NOT_GRASP:
          conflict = g.subject() == e;
          break;
        case PROHIBITION_KIND_AVOID_CONTACT:
          conflict = g.subject() == e || (g.target() == e && g.kind() != GOAL_KIND_ABOVE);
          break;
        case PROHIBITION_KIND_KEEP_AWAY:
          conflict = g.subject() == e || g.target() == e;
          break;
        default:
          break;
      }
      if (conflict) {
        d.conflict_set = {GoalText(raw, g), ProhibitionText(raw, p)};
        return reject(REASON_UNSAT_CONTRACT, "the goal and a prohibition cannot both hold");
      }
    }
  }

  // clarifications: a missing unit, then a missing viewpoint
  auto clarify = [&](Reason r, QuestionKind k, std::string question, std::string ref) {
    d.reason = r;
    d.question_kind = k;
    d.question_ref = std::move(ref);
    if (in.questions_asked >= kMaxQuestions) {
      d.outcome = OUTCOME_REQUEST_HUMAN;
      d.detail = "still unresolved after " + std::to_string(in.questions_asked) + " questions; handing over to a human";
    } else {
      d.outcome = OUTCOME_CLARIFY;
      d.question = std::move(question);
    }
    return d;
  };
  for (const QuantityValue* q : quantities) {
    if (q->has_value() && q->unit() == UNIT_NONE) {
      return clarify(REASON_UNIT_MISSING, QUESTION_KIND_WHICH_UNIT,
                     "What unit is the " + FormatNumber(q->value()) + " in: millimetres, centimetres or metres?", "");
    }
  }
  TypedIntent resolved = raw;
  bool needs_viewpoint = false;
  std::string ref_needing;
  for (const auto& r : raw.relations()) {
    if (ViewpointRelation(r.kind(), lex_) && r.frame().kind() == FRAME_KIND_NONE) {
      needs_viewpoint = true;
      ref_needing = r.subject().to_string();
    }
  }
  for (const auto& o : raw.objects()) {
    if (ViewpointSelector(o.selector()) && o.selector_frame().kind() == FRAME_KIND_NONE) {
      needs_viewpoint = true;
      ref_needing = o.ref().to_string();
    }
  }
  if (needs_viewpoint) {
    if (cell_.default_viewpoint == FRAME_KIND_NONE) {
      return clarify(REASON_FRAME_MISSING, QUESTION_KIND_WHICH_VIEWPOINT,
                     "Left, right, front and back from which viewpoint: the robot base, yours (the operator's), "
                     "or the camera's?",
                     ref_needing);
    }
    FrameRef f;
    f.kind(cell_.default_viewpoint);
    for (auto& r : resolved.relations()) {
      if (ViewpointRelation(r.kind(), lex_) && r.frame().kind() == FRAME_KIND_NONE) r.frame(f);
    }
    for (auto& o : resolved.objects()) {
      if (ViewpointSelector(o.selector()) && o.selector_frame().kind() == FRAME_KIND_NONE) o.selector_frame(f);
    }
    resolved.viewpoint(f);
  }

  d.pass = true;
  d.outcome = OUTCOME_NONE;
  d.intent = Canonicalize(resolved, lex_);
  d.contract_sha256 = ContractHash(d.intent);
  return d;
}

}  // namespace groundcell::schema
