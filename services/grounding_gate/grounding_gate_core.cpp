#include "grounding_gate_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "gc_records_enums.hpp"
#include "groundcell/spatial.hpp"
#include "groundcell/units.hpp"
#include "schema_gate_core.hpp"

namespace groundcell::grounding {
namespace {

template <class T>
std::string S(const T& bounded) {
  return bounded.to_string();
}

std::string Fmt(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

/** One thing a reference may denote: a perceived instance or a cell fixture. */
struct Candidate {
  const groundcell::SceneInstance* inst = nullptr;
  const FixtureConfig* fixture = nullptr;
  const groundcell::FixtureObservation* seen = nullptr;  // the snapshot's view of the fixture
  const Asset* asset = nullptr;
  double score = 1.0;
  std::string uncertain;  // an attribute perception could not settle: "colour: orange or brown"

  bool operator==(const Candidate& o) const { return inst == o.inst && fixture == o.fixture; }
  uint32_t Id() const { return inst != nullptr ? inst->instance_id() : (seen != nullptr ? seen->instance_id() : 0); }
  std::string Label() const { return inst != nullptr ? S(inst->label()) : fixture->label; }
};

struct Scene {
  const groundcell::SceneSnapshot& snap;
  const CellConfig& cell;
  const AssetLibrary& assets;
  Eigen::Isometry3d cam_T_base = Eigen::Isometry3d::Identity();

  const groundcell::FixtureObservation* SeenFixture(const std::string& label) const {
    for (const auto& f : snap.fixtures()) {
      if (S(f.label()) == label) return &f;
    }
    return nullptr;
  }
};

/** The body of a candidate in a frame; nullopt when that frame's pose is missing. */
std::optional<SpatialBody> BodyOf(const Scene& sc, const Candidate& c, FrameKind frame) {
  SpatialBody b;
  if (c.inst != nullptr) {
    const groundcell::Pose3& p = frame == FRAME_KIND_CAMERA ? c.inst->pose_camera() : c.inst->pose();
    if (!p.valid()) return std::nullopt;
    b.center = {p.position()[0], p.position()[1], p.position()[2]};
    b.radius = 0.5 * std::max(c.inst->size()[0], c.inst->size()[1]);
    const double half_h = 0.5 * c.inst->size()[2];
    const double up = ViewerCoords(frame, b.center).z();
    b.bottom = up - half_h;
    b.top = up + half_h;
    return b;
  }
  if (!sc.snap.calibrated()) return std::nullopt;  // fixtures are known in base only through calibration
  const Eigen::AlignedBox3d box = c.asset != nullptr ? c.asset->Bounds() : Eigen::AlignedBox3d(Eigen::Vector3d::Zero());
  const Eigen::Vector3d centre_base = c.fixture->pose.Isometry() * box.center();
  b.center = frame == FRAME_KIND_CAMERA ? Eigen::Vector3d(sc.cam_T_base * centre_base) : centre_base;
  b.radius = 0.5 * std::max(box.sizes().x(), box.sizes().y());
  const double up = ViewerCoords(frame, b.center).z();
  b.bottom = up - 0.5 * box.sizes().z();
  b.top = up + 0.5 * box.sizes().z();
  return b;
}

bool HasShapeWord(const Asset* a, const std::string& w) {
  return a != nullptr && std::find(a->shape_words.begin(), a->shape_words.end(), w) != a->shape_words.end();
}

std::string AttrText(const groundcell::ObjectAttribute& a) {
  return S(a.word());
}

/** What the candidate shows for an attribute kind ("red", "plain"), for contradiction messages. */
std::string Observed(const Candidate& c, AttributeKind kind) {
  if (kind == ATTRIBUTE_KIND_COLOR) return c.inst != nullptr ? ColourText(*c.inst) : "";
  if (kind == ATTRIBUTE_KIND_SHAPE && c.asset != nullptr && !c.asset->shape_words.empty())
    return c.asset->shape_words[0];
  return "";
}

/** Whether the perceived colour is `w`: surely, or one of the two names it is ambiguous between. */
enum class ColourMatch { kNo, kMaybe, kYes };
ColourMatch MatchColour(const groundcell::SceneInstance& inst, const std::string& w) {
  const auto& c = inst.color();
  if (S(c.name()) == w) return c.ambiguous() ? ColourMatch::kMaybe : ColourMatch::kYes;
  if (c.ambiguous()) {  // any listed name that scores within the ambiguity ratio of the best
    for (size_t k = 1; k < c.top().size(); ++k) {
      if (S(c.top()[k].name()) == w && c.top()[k].score() >= 0.6 * c.top()[0].score()) return ColourMatch::kMaybe;
    }
  }
  return ColourMatch::kNo;
}

bool Satisfies(const Candidate& c, const groundcell::ObjectAttribute& a) {
  const std::string w = AttrText(a);
  switch (a.kind()) {
    case ATTRIBUTE_KIND_COLOR:
      return c.inst != nullptr && MatchColour(*c.inst, w) != ColourMatch::kNo;
    case ATTRIBUTE_KIND_SHAPE:
      return HasShapeWord(c.asset, w);
    default:
      return true;  // size and marks rank or label, they do not filter here
  }
}

FrameKind FrameFor(const groundcell::TypedIntent& in, const CellConfig& cell, const groundcell::FrameRef& own) {
  if (own.kind() != FRAME_KIND_NONE) return own.kind();
  if (in.viewpoint().kind() != FRAME_KIND_NONE) return in.viewpoint().kind();
  return cell.default_viewpoint;
}

std::string FrameName(FrameKind k) {
  return std::string(idl::ToString(k));
}

/** Resolution of one reference. */
struct Resolution {
  std::vector<Candidate> of_category;    // after category (and fixture label)
  std::vector<Candidate> fitting;        // after attributes, relations and selectors
  std::vector<std::string> unsatisfied;  // relations that removed the last candidates
  std::string contradiction;             // a required attribute the scene contradicts
  bool frame_missing = false;
  std::string frame_detail;
};

class Grounder {
 public:
  Grounder(const GroundingInput& in, const Scene& sc) : in_(in), intent_(in.intent->intent()), sc_(sc) {}

  GroundingDecision Run();

 private:
  std::vector<Candidate> CategoryCandidates(const groundcell::ObjectRef& o) const;
  const groundcell::SceneInstance* MayHold(const groundcell::ObjectRef& o) const;
  void ApplyAttributes(const groundcell::ObjectRef& o, Resolution& r) const;
  void ApplyAnchoredRelations();
  void ApplyBetween(const groundcell::RelationRef& rel);
  void ApplyRankings(const groundcell::ObjectRef& o, Resolution& r);
  /** "the peg nearest to socket C": the candidates closest to (farthest from) the anchor's. */
  void ApplyAnchoredSelector(const groundcell::ObjectRef& o, Resolution& r);
  std::optional<double> ViewerValue(const Candidate& c, FrameKind frame, int axis) const;
  GroundingDecision Clarify(Reason reason, QuestionKind kind, const std::string& ref, const std::string& question,
                            const std::string& detail) const;
  GroundingDecision Reject(Reason reason, const std::string& detail) const;
  std::string Desc(const std::string& ref) const { return schema::Describe(intent_, ref); }

  const GroundingInput& in_;
  const groundcell::TypedIntent& intent_;
  const Scene& sc_;
  std::map<std::string, Resolution> res_;
};

std::vector<Candidate> Grounder::CategoryCandidates(const groundcell::ObjectRef& o) const {
  std::vector<Candidate> out;
  const std::string category = S(o.category());
  const std::string label = S(o.fixture_label());
  for (const FixtureConfig& f : sc_.cell.fixtures) {
    const Asset* a = sc_.assets.Find(f.asset);
    const bool by_label = !label.empty() && f.label == label;
    const bool by_category = label.empty() && a != nullptr && !category.empty() && a->category == category;
    if (by_label || by_category) out.push_back({nullptr, &f, sc_.SeenFixture(f.label), a, 1.0, ""});
  }
  if (!label.empty()) return out;
  for (const auto& inst : sc_.snap.instances()) {
    if (inst.may_be_several()) continue;  // never bound as one object: MayHold
    const Asset* a = BestAsset(inst, sc_.assets, category);
    if (a == nullptr) continue;
    double score = 0;
    for (const auto& c : inst.categories()) {
      if (S(c.asset()) == a->name) score = c.score();
    }
    out.push_back({&inst, nullptr, nullptr, a, score, ""});
  }
  return out;
}

/**
 * An instance perception marked as maybe several touching objects that could hold what `o`
 * refers to: `o` is an object (not a fixture) and each of its colours is the instance's, or one of
 * its listed names scoring at least a quarter of the best. Its category cannot be told, so any object reference can be in it.
 */
const groundcell::SceneInstance* Grounder::MayHold(const groundcell::ObjectRef& o) const {
  if (!S(o.fixture_label()).empty()) return nullptr;
  for (const FixtureConfig& f : sc_.cell.fixtures) {
    const Asset* a = sc_.assets.Find(f.asset);
    if (a != nullptr && a->category == S(o.category())) return nullptr;
  }
  for (const auto& inst : sc_.snap.instances()) {
    if (!inst.may_be_several()) continue;
    // several objects may be of several colours: any of the segment's listed colour names
    // scoring a quarter of the best can be one of them
    bool fits = true;
    for (const auto& a : o.attributes()) {
      if (a.kind() != ATTRIBUTE_KIND_COLOR || MatchColour(inst, AttrText(a)) != ColourMatch::kNo) continue;
      const auto& top = inst.color().top();
      fits = fits && std::any_of(top.begin(), top.end(), [&](const groundcell::ColorScore& c) {
               return S(c.name()) == AttrText(a) && !top.empty() && c.score() >= 0.25 * top[0].score();
             });
    }
    if (fits) return &inst;
  }
  return nullptr;
}

void Grounder::ApplyAttributes(const groundcell::ObjectRef& o, Resolution& r) const {
  r.fitting = r.of_category;
  for (const auto& a : o.attributes()) {
    std::vector<Candidate> keep;
    for (const Candidate& c : r.fitting) {
      if (!Satisfies(c, a)) continue;
      keep.push_back(c);
      if (a.kind() == ATTRIBUTE_KIND_COLOR && MatchColour(*c.inst, AttrText(a)) == ColourMatch::kMaybe) {
        keep.back().uncertain = "its colour is " + ColourText(*c.inst) + ", not surely " + AttrText(a);
      }
    }
    if (keep.empty() && !r.fitting.empty() && r.contradiction.empty()) {
      std::string seen;
      for (const Candidate& c : r.fitting) {
        const std::string obs = Observed(c, a.kind());
        if (!obs.empty()) seen += (seen.empty() ? "" : ", ") + c.Label() + " is " + obs;
      }
      r.contradiction = "the instruction requires a " + AttrText(a) + " " +
                        (S(o.category()).empty() ? std::string("object") : S(o.category())) + " but the scene shows " +
                        (seen.empty() ? "none with that attribute" : seen);
    }
    r.fitting = keep;
  }
}

std::optional<double> Grounder::ViewerValue(const Candidate& c, FrameKind frame, int axis) const {
  const auto b = BodyOf(sc_, c, frame);
  if (!b) return std::nullopt;
  return ViewerCoords(frame, b->center)[axis];
}

void Grounder::ApplyAnchoredRelations() {
  // Each anchored relation keeps the subjects with some fitting anchor and the anchors with some
  // fitting subject; two passes settle chains of two relations.
  // A relation between a moved object and its goal's target ("move the block next to the cap")
  // says where the object goes, not where it is now: it does not choose among the candidates.
  auto destination = [&](const groundcell::RelationRef& rel) {
    return std::any_of(intent_.goals().begin(), intent_.goals().end(), [&](const GoalPredicate& g) {
      return (g.kind() == GOAL_KIND_PLACED || g.kind() == GOAL_KIND_AT) && g.subject() == rel.subject() &&
             g.target() == rel.anchor();
    });
  };
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& rel : intent_.relations()) {
      const std::string subj = S(rel.subject()), anc = S(rel.anchor());
      if (anc.empty() || res_.count(subj) == 0 || res_.count(anc) == 0 || destination(rel)) continue;
      if (rel.kind() == RELATION_KIND_BETWEEN) {
        ApplyBetween(rel);
        continue;
      }
      const FrameKind frame =
          ViewpointDependent(rel.kind()) ? FrameFor(intent_, sc_.cell, rel.frame()) : FRAME_KIND_BASE;
      Resolution& rs = res_[subj];
      Resolution& ra = res_[anc];
      if (frame == FRAME_KIND_NONE) {
        rs.frame_missing = true;
        rs.frame_detail = std::string(idl::ToString(rel.kind())) + " needs a viewpoint";
        continue;
      }
      const double margin =
          rel.margin().has_value() ? rel.margin().value() * SiFactor(rel.margin().unit()) : DefaultMargin(rel.kind());
      // a relation between uncalibrated bodies is decided in the camera frame only
      const FrameKind eval = sc_.snap.calibrated() ? frame : (frame == FRAME_KIND_CAMERA ? frame : FRAME_KIND_NONE);
      if (eval == FRAME_KIND_NONE) {
        rs.frame_missing = true;
        rs.frame_detail = std::string(idl::ToString(rel.kind())) + " in the " + FrameName(frame) +
                          " frame needs the camera-to-base calibration, which this recording does not have";
        continue;
      }
      auto holds = [&](const Candidate& s, const Candidate& a) {
        if (s == a) return false;
        const auto bs = BodyOf(sc_, s, eval), ba = BodyOf(sc_, a, eval);
        if (!bs || !ba) return false;
        const auto r = EvaluateRelation(rel.kind(), eval, *bs, *ba, margin);
        return r.has_value() && r->holds != rel.negated();
      };
      std::vector<Candidate> subj_keep, anc_keep;
      for (const Candidate& s : rs.fitting) {
        if (std::any_of(ra.fitting.begin(), ra.fitting.end(), [&](const Candidate& a) { return holds(s, a); })) {
          subj_keep.push_back(s);
        }
      }
      for (const Candidate& a : ra.fitting) {
        if (std::any_of(rs.fitting.begin(), rs.fitting.end(), [&](const Candidate& s) { return holds(s, a); })) {
          anc_keep.push_back(a);
        }
      }
      if (subj_keep.empty() && !rs.fitting.empty() && !ra.fitting.empty()) {
        rs.unsatisfied.push_back(std::string(rel.negated() ? "not " : "") + std::string(idl::ToString(rel.kind())) +
                                 "(" + Desc(subj) + ", " + Desc(anc) + ") in " + FrameName(eval));
      }
      rs.fitting = subj_keep;
      if (!subj_keep.empty()) ra.fitting = anc_keep;
    }
  }
}

void Grounder::ApplyBetween(const groundcell::RelationRef& rel) {
  const std::string subj = S(rel.subject()), a1 = S(rel.anchor()), a2 = S(rel.anchor2());
  if (res_.count(a2) == 0) return;  // the schema gate requires both anchors; nothing to decide without them
  // between does not depend on a viewer: the base frame, or the camera's without a calibration
  const FrameKind eval = sc_.snap.calibrated() ? FRAME_KIND_BASE : FRAME_KIND_CAMERA;
  const double margin =
      rel.margin().has_value() ? rel.margin().value() * SiFactor(rel.margin().unit()) : DefaultMargin(rel.kind());
  Resolution& rs = res_[subj];
  Resolution& r1 = res_[a1];
  Resolution& r2 = res_[a2];
  auto holds = [&](const Candidate& s, const Candidate& x, const Candidate& y) {
    if (s == x || s == y || x == y) return false;
    const auto bs = BodyOf(sc_, s, eval), bx = BodyOf(sc_, x, eval), by = BodyOf(sc_, y, eval);
    if (!bs || !bx || !by) return false;
    return EvaluateBetween(eval, *bs, *bx, *by, margin).holds != rel.negated();
  };
  std::vector<Candidate> subj_keep, keep1, keep2;
  for (const Candidate& s : rs.fitting) {
    bool any = false;
    for (const Candidate& x : r1.fitting) {
      for (const Candidate& y : r2.fitting) {
        if (!holds(s, x, y)) continue;
        any = true;
        if (std::find(keep1.begin(), keep1.end(), x) == keep1.end()) keep1.push_back(x);
        if (std::find(keep2.begin(), keep2.end(), y) == keep2.end()) keep2.push_back(y);
      }
    }
    if (any) subj_keep.push_back(s);
  }
  if (subj_keep.empty() && !rs.fitting.empty() && !r1.fitting.empty() && !r2.fitting.empty()) {
    rs.unsatisfied.push_back(std::string(rel.negated() ? "not " : "") + "between(" + Desc(subj) + ", " + Desc(a1) +
                             ", " + Desc(a2) + ") in " + FrameName(eval));
  }
  rs.fitting = subj_keep;
  if (!subj_keep.empty()) {
    r1.fitting = keep1;
    r2.fitting = keep2;
  }
}

void Grounder::ApplyRankings(const groundcell::ObjectRef& o, Resolution& r) {
  const std::string ref = S(o.ref());
  // "the bracket on the left": a relation without anchor ranks the candidates in its frame
  struct Rank {
    FrameKind frame;
    int axis;     // viewer axis: 0 right, 1 away
    bool lowest;  // keep the lowest value (left = lowest right-coordinate)
    std::string what;
    uint32_t ordinal = 1;
  };
  std::vector<Rank> ranks;
  for (const auto& rel : intent_.relations()) {
    if (S(rel.subject()) != ref || !S(rel.anchor()).empty()) continue;
    const FrameKind f = FrameFor(intent_, sc_.cell, rel.frame());
    const std::string what = std::string(idl::ToString(rel.kind()));
    switch (rel.kind()) {
      case RELATION_KIND_LEFT_OF:
        ranks.push_back({f, 0, true, what});
        break;
      case RELATION_KIND_RIGHT_OF:
        ranks.push_back({f, 0, false, what});
        break;
      case RELATION_KIND_IN_FRONT_OF:
        ranks.push_back({f, 1, true, what});
        break;
      case RELATION_KIND_BEHIND:
        ranks.push_back({f, 1, false, what});
        break;
      default:
        break;
    }
  }
  const FrameKind sf = FrameFor(intent_, sc_.cell, o.selector_frame());
  switch (o.selector()) {
    case SELECTOR_KIND_LEFTMOST:
      ranks.push_back({sf, 0, true, "leftmost"});
      break;
    case SELECTOR_KIND_RIGHTMOST:
      ranks.push_back({sf, 0, false, "rightmost"});
      break;
    case SELECTOR_KIND_FRONTMOST:
    case SELECTOR_KIND_NEAREST:
      if (S(o.selector_anchor()).empty()) ranks.push_back({sf, 1, true, "nearest"});  // else ApplyAnchoredSelector
      break;
    case SELECTOR_KIND_BACKMOST:
    case SELECTOR_KIND_FARTHEST:
      if (S(o.selector_anchor()).empty()) ranks.push_back({sf, 1, false, "farthest"});
      break;
    case SELECTOR_KIND_ORDINAL:
      ranks.push_back({sf, 0, true, "#" + std::to_string(o.ordinal()), std::max(1u, o.ordinal())});
      break;
    default:
      break;
  }
  for (const Rank& rk : ranks) {
    if (r.fitting.size() <= 1 && rk.ordinal == 1) continue;  // nothing to choose between
    if (rk.frame == FRAME_KIND_NONE) {
      r.frame_missing = true;
      r.frame_detail = "'" + rk.what + "' needs a viewpoint";
      return;
    }
    const FrameKind eval = sc_.snap.calibrated() || rk.frame == FRAME_KIND_CAMERA ? rk.frame : FRAME_KIND_NONE;
    if (eval == FRAME_KIND_NONE) {
      r.frame_missing = true;
      r.frame_detail = "'" + rk.what + "' from the " + FrameName(rk.frame) +
                       " viewpoint needs the camera-to-base calibration, which this recording does not have";
      return;
    }
    std::vector<std::pair<double, Candidate>> v;
    for (const Candidate& c : r.fitting) {
      if (auto x = ViewerValue(c, eval, rk.axis)) v.emplace_back(rk.lowest ? *x : -*x, c);
    }
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const size_t k = rk.ordinal - 1;
    if (k >= v.size()) {
      r.unsatisfied.push_back(rk.what + " of " + std::to_string(v.size()) + " " + Desc(ref));
      r.fitting.clear();
      return;
    }
    // a choice closer than the relation margin is no choice: keep the ones it cannot tell apart
    constexpr double kTie = 0.02;
    std::vector<Candidate> keep;
    for (size_t i = 0; i < v.size(); ++i) {
      if (std::abs(v[i].first - v[k].first) < kTie) keep.push_back(v[i].second);
    }
    r.fitting = keep;
  }
}

void Grounder::ApplyAnchoredSelector(const groundcell::ObjectRef& o, Resolution& r) {
  const std::string anchor = S(o.selector_anchor());
  if (anchor.empty() || res_.count(anchor) == 0) return;
  const bool nearest = o.selector() == SELECTOR_KIND_NEAREST;
  const std::string what = std::string(nearest ? "nearest to " : "farthest from ") + Desc(anchor);
  const Resolution& ra = res_[anchor];
  if (ra.fitting.empty()) {
    r.unsatisfied.push_back(what + ": no " + Desc(anchor) + " in the scene");
    r.fitting.clear();
    return;
  }
  if (r.fitting.size() <= 1) return;
  // distances are the same in every frame: the base frame when calibrated, else the camera's
  const FrameKind eval = sc_.snap.calibrated() ? FRAME_KIND_BASE : FRAME_KIND_CAMERA;
  std::vector<std::pair<double, Candidate>> v;
  for (const Candidate& c : r.fitting) {
    const auto bc = BodyOf(sc_, c, eval);
    if (!bc) continue;
    double d = std::numeric_limits<double>::infinity();  // to the nearest of the anchor's candidates
    for (const Candidate& a : ra.fitting) {
      if (a == c) continue;
      if (const auto ba = BodyOf(sc_, a, eval)) d = std::min(d, (bc->center - ba->center).norm());
    }
    if (std::isfinite(d)) v.emplace_back(nearest ? d : -d, c);
  }
  if (v.empty()) return;
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // two distances closer than the relation margin are no choice: keep what cannot be told apart
  constexpr double kTie = 0.02;
  std::vector<Candidate> keep;
  for (const auto& [d, c] : v) {
    if (std::abs(d - v.front().first) < kTie) keep.push_back(c);
  }
  r.fitting = keep;
}

GroundingDecision Grounder::Clarify(Reason reason, QuestionKind kind, const std::string& ref,
                                    const std::string& question, const std::string& detail) const {
  GroundingDecision d;
  d.reason = reason;
  d.detail = detail;
  if (in_.questions_asked >= kMaxQuestions) {
    d.outcome = OUTCOME_REQUEST_HUMAN;
    d.detail = detail + "; " + std::to_string(in_.questions_asked) + " questions already asked in this dialogue";
    return d;
  }
  d.outcome = OUTCOME_CLARIFY;
  d.question = question;
  d.question_kind = kind;
  d.question_ref = ref;
  return d;
}

GroundingDecision Grounder::Reject(Reason reason, const std::string& detail) const {
  GroundingDecision d;
  d.outcome = OUTCOME_REJECT;
  d.reason = reason;
  d.detail = detail;
  return d;
}

GroundingDecision Grounder::Run() {
  // goals act in the robot base frame: without calibration every such quantity is missing
  if (!sc_.snap.calibrated() && !intent_.goals().empty()) {
    const std::string ref = intent_.goals().front().subject().to_string();
    return Clarify(
        REASON_FRAME_MISSING, QUESTION_KIND_WHICH_VIEWPOINT, ref,
        "This recording has no camera-to-robot calibration, so where " + Desc(ref) +
            " is in the robot base frame is unknown. Can the cell be calibrated and the scene observed again?",
        "calibration missing: base-frame poses of the bound objects are unknown");
  }

  // refs that must denote exactly one thing: goal subjects and targets
  std::set<std::string> needed;
  for (const auto& g : intent_.goals()) {
    if (!S(g.subject()).empty()) needed.insert(S(g.subject()));
    if (!S(g.target()).empty()) needed.insert(S(g.target()));
  }
  for (const auto& o : intent_.objects()) {
    Resolution& r = res_[S(o.ref())];
    r.of_category = CategoryCandidates(o);
    ApplyAttributes(o, r);
  }
  ApplyAnchoredRelations();
  for (const auto& o : intent_.objects()) ApplyRankings(o, res_[S(o.ref())]);
  for (const auto& o : intent_.objects()) ApplyAnchoredSelector(o, res_[S(o.ref())]);

  for (const auto& o : intent_.objects()) {
    const std::string ref = S(o.ref());
    if (needed.count(ref) == 0) continue;
    const Resolution& r = res_[ref];
    const std::string what = Desc(ref);
    if (r.frame_missing) {
      return Clarify(REASON_FRAME_MISSING, QUESTION_KIND_WHICH_VIEWPOINT, ref,
                     "From which viewpoint do you mean " + what + ": the robot base, the operator or the camera?",
                     r.frame_detail);
    }
    // one fitting instance or none, but a segment that may be several objects could hold the one
    // meant (or another like it): another look, not a guess
    if (r.fitting.size() <= 1) {
      if (const groundcell::SceneInstance* several = MayHold(o)) {
        GroundingDecision d;
        d.outcome = OUTCOME_INSPECT;
        d.reason = REASON_PRECONDITION_UNKNOWN;
        d.detail = DescribeInstance(*several, sc_.assets) + " may hold several touching objects, so whether it holds " +
                   what + " cannot be told from this view: separate them or observe the scene from another viewpoint";
        return d;
      }
    }
    if (r.of_category.empty()) {
      const std::string label = S(o.fixture_label());
      return Reject(REASON_OBJECT_NOT_FOUND, label.empty() ? "nothing in the scene is a " + what
                                                           : "cell " + sc_.cell.id + " has no fixture '" + label + "'");
    }
    if (!r.contradiction.empty()) return Reject(REASON_CONTRADICTION, r.contradiction);
    if (r.fitting.empty()) {
      GroundingDecision d =
          Reject(REASON_INCONSISTENT_RELATION, "no " + what + " in the scene satisfies the relations");
      d.unsatisfied = r.unsatisfied;
      return d;
    }
    if (r.fitting.size() > 1) {
      std::string list;
      GroundingDecision d;
      for (const Candidate& c : r.fitting) {
        groundcell::VerdictCandidate vc;
        vc.instance_id(c.Id());
        vc.label(c.Label());
        vc.score(c.score);
        const std::string desc =
            c.inst != nullptr ? DescribeInstance(*c.inst, sc_.assets) : "socket " + c.fixture->label;
        vc.description(desc.substr(0, 128));
        d.candidates.push_back(vc);
        list += (list.empty() ? "" : " or ") + desc;
      }
      GroundingDecision q = Clarify(REASON_OBJECT_AMBIGUOUS, QUESTION_KIND_WHICH_OBJECT, ref,
                                    "Which " + what + " do you mean: " + list + "?",
                                    std::to_string(r.fitting.size()) + " instances fit " + what);
      q.candidates = d.candidates;
      return q;
    }
    // one candidate, but perception could not settle an attribute the instruction names: asked
    // once; an answer that names it again accepts it
    const Candidate& only = r.fitting.front();
    if (!only.uncertain.empty() && in_.questions_asked == 0) {
      const std::string desc = only.inst != nullptr ? DescribeInstance(*only.inst, sc_.assets) : only.Label();
      GroundingDecision q = Clarify(REASON_OBJECT_AMBIGUOUS, QUESTION_KIND_WHICH_OBJECT, ref,
                                    "Do you mean " + desc + " as " + what + "? " + only.Label() + ": " +
                                        only.uncertain + ".",
                                    only.Label() + " fits " + what + " only if " + only.uncertain);
      groundcell::VerdictCandidate vc;
      vc.instance_id(only.Id());
      vc.label(only.Label());
      vc.score(only.score);
      vc.description(desc.substr(0, 128));
      q.candidates.push_back(vc);
      return q;
    }
  }

  // parts: on the ref itself and on goal subjects/targets
  auto part_check = [&](const std::string& ref, const std::string& part) -> std::optional<GroundingDecision> {
    if (part.empty() || res_[ref].fitting.size() != 1) return std::nullopt;
    const Candidate& c = res_[ref].fitting.front();
    if (c.asset != nullptr && c.asset->Part(part) != nullptr) return std::nullopt;
    std::string names;
    if (c.asset != nullptr) {
      for (const AssetPart& p : c.asset->parts) names += (names.empty() ? "" : ", ") + p.name;
    }
    const std::string model = c.asset != nullptr ? c.asset->name : "unknown model";
    return Clarify(REASON_PART_UNRESOLVED, QUESTION_KIND_WHICH_PART, ref,
                   "Which part of " + c.Label() + " (" + model + ") do you mean? It has: " + names + ".",
                   model + " has no part '" + part + "'");
  };
  for (const auto& o : intent_.objects()) {
    if (auto d = part_check(S(o.ref()), S(o.part()))) return *d;
  }
  for (const auto& g : intent_.goals()) {
    if (auto d = part_check(S(g.subject()), S(g.subject_part()))) return *d;
    if (auto d = part_check(S(g.target()), S(g.target_part()))) return *d;
  }

  GroundingDecision d;
  d.pass = true;
  const auto& snap = sc_.snap;
  auto link = [&](const std::string& field, EvidenceKind kind, uint32_t entity, double event_time) {
    groundcell::EvidenceLink e;
    e.field(field.substr(0, 48));
    e.kind(kind);
    e.source(snap.id());
    e.entity(entity);
    e.event_time_s(event_time);
    e.arrival_time_s(snap.arrival_time_s());
    e.use_time_s(in_.use_time_s);
    e.calibration_generation(snap.calibration_generation());
    d.evidence.push_back(e);
  };
  link("snapshot", EVIDENCE_KIND_SCENE_SNAPSHOT, 0, snap.event_time_s());
  link("calibration", EVIDENCE_KIND_CALIBRATION, 0, snap.event_time_s());
  std::map<std::string, Candidate> bound;
  for (const auto& o : intent_.objects()) {
    const std::string ref = S(o.ref());
    const Resolution& r = res_[ref];
    if (r.fitting.size() != 1) continue;
    const Candidate& c = r.fitting.front();
    bound.emplace(ref, c);
    groundcell::Binding b;
    b.ref(ref);
    b.instance_id(c.Id());
    b.instance_label(c.Label().substr(0, 32));
    if (c.fixture != nullptr) b.fixture_label(c.fixture->label.substr(0, 8));
    if (c.asset != nullptr) b.asset(c.asset->name.substr(0, 32));
    b.part(o.part());
    b.score(c.score);
    const std::string field = "bindings[" + std::to_string(d.bindings.size()) + "]";
    const bool instance = c.inst != nullptr;
    const double t =
        instance ? c.inst->last_verified_s() : (c.seen != nullptr ? c.seen->last_verified_s() : snap.event_time_s());
    link(field, instance ? EVIDENCE_KIND_INSTANCE : EVIDENCE_KIND_FIXTURE, c.Id(), t);
    b.evidence(d.evidence.back());
    d.bindings.push_back(b);
  }
  auto label_of = [&](const std::string& ref) -> std::string {
    auto it = bound.find(ref);
    if (it == bound.end()) return ref;
    return it->second.fixture != nullptr ? it->second.fixture->label : it->second.Label();
  };
  for (const auto& g : intent_.goals()) {
    groundcell::BoundGoal bg;
    bg.kind(g.kind());
    bg.step(g.step());
    const std::string subj = S(g.subject()), tgt = S(g.target());
    if (auto it = bound.find(subj); it != bound.end()) bg.subject(it->second.Id());
    bg.subject_part(g.subject_part());
    if (auto it = bound.find(tgt); it != bound.end()) {
      bg.target(it->second.Id());
      if (it->second.fixture != nullptr) bg.target_fixture(it->second.fixture->label.substr(0, 8));
    }
    bg.target_part(g.target_part());
    bg.offset(g.offset());
    groundcell::GoalTolerance tol = g.tolerance();
    if (!tol.present() && g.kind() == GOAL_KIND_INSERTED) {
      auto it = bound.find(subj);
      if (it != bound.end() && it->second.asset != nullptr && it->second.asset->insertion) {
        const InsertionTolerance& ins = *it->second.asset->insertion;
        tol.present(true);
        tol.axis_error_max_deg(ins.axis_error_max_deg);
        tol.depth_min_m(ins.depth_min_m);
        tol.depth_max_m(ins.depth_max_m);
      }
    }
    bg.tolerance(tol);
    std::string text = std::string(idl::ToString(g.kind())) + "(" + label_of(subj);
    if (!S(g.subject_part()).empty()) text += "." + S(g.subject_part());
    if (!tgt.empty()) text += ", " + label_of(tgt);
    if (!S(g.target_part()).empty()) text += "." + S(g.target_part());
    if (g.offset().has_value()) {
      char buf[64];
      // the contract holds metres; a height under a metre reads in millimetres
      const bool mm = g.offset().unit() == UNIT_METRE && g.offset().value() < 1.0;
      std::snprintf(buf, sizeof buf, ", %g %s", mm ? g.offset().value() * 1000 : g.offset().value(),
                    mm ? "mm" : std::string(UnitSymbol(g.offset().unit())).c_str());
      text += buf;
    }
    text += ")";
    bg.text(text.substr(0, 128));
    d.goals.push_back(bg);
  }
  for (const auto& p : intent_.prohibitions()) {
    const std::string ref = S(p.entity());
    const auto it = res_.find(ref);
    std::vector<Candidate> all = it == res_.end() ? std::vector<Candidate>{} : it->second.fitting;
    const std::string kind = std::string(idl::ToString(p.kind()));
    // a description nothing fits ("the peg in socket A" when no peg is seen there) never lifts the
    // prohibition: every instance of its category is avoided instead
    std::string why;
    if (all.empty() && it != res_.end() && !it->second.of_category.empty()) {
      all = it->second.of_category;
      why = ": nothing fits " + Desc(ref) + ", so every one of its kind is avoided";
    }
    if (all.empty()) {
      // nothing in the scene is the avoided entity: the prohibition stays, bound to nothing
      groundcell::BoundProhibition bp;
      bp.kind(p.kind());
      bp.distance(p.distance());
      bp.text((kind + "(" + Desc(ref) + "): not in the scene").substr(0, 128));
      d.prohibitions.push_back(bp);
      continue;
    }
    for (const Candidate& c : all) {  // an ambiguous avoided entity: avoid every one that fits
      groundcell::BoundProhibition bp;
      bp.kind(p.kind());
      bp.entity(c.Id());
      if (c.fixture != nullptr) bp.fixture_label(c.fixture->label.substr(0, 8));
      bp.distance(p.distance());
      bp.text((kind + "(" + c.Label() + ")" + why).substr(0, 128));
      d.prohibitions.push_back(bp);
      const bool instance = c.inst != nullptr;
      link("prohibitions[" + std::to_string(d.prohibitions.size() - 1) + "]",
           instance ? EVIDENCE_KIND_INSTANCE : EVIDENCE_KIND_FIXTURE, c.Id(),
           instance ? c.inst->last_verified_s() : snap.event_time_s());
    }
  }
  for (const auto& f : snap.fixtures()) {
    for (const auto& b : d.bindings) {
      if (S(b.fixture_label()) == S(f.label()))
        link("fixture " + S(f.label()), EVIDENCE_KIND_FIXTURE, f.instance_id(), f.last_verified_s());
    }
  }
  // gripper and tool state are evidence of the skills' preconditions: the precondition gate links them
  return d;
}

}  // namespace

const Asset* BestAsset(const groundcell::SceneInstance& inst, const AssetLibrary& assets, const std::string& category) {
  double top = 0;
  for (const auto& c : inst.categories()) {
    const Asset* a = assets.Find(S(c.asset()));
    if (a != nullptr && !a->fixture) top = std::max(top, c.score());
  }
  const Asset* best = nullptr;
  double best_score = std::max(kCategoryMinScore, kCategoryRelative * top);
  for (const auto& c : inst.categories()) {
    const Asset* a = assets.Find(S(c.asset()));
    if (a == nullptr || a->fixture) continue;
    if (!category.empty() && a->category != category) continue;
    if (c.score() >= best_score) {
      best = a;
      best_score = c.score();
    }
  }
  return best;
}

std::string ColourText(const groundcell::SceneInstance& inst) {
  const auto& c = inst.color();
  if (!c.ambiguous() || c.top().size() < 2) return S(c.name());
  return S(c.top()[0].name()) + " or " + S(c.top()[1].name());
}

std::string DescribeInstance(const groundcell::SceneInstance& inst, const AssetLibrary& assets) {
  const Asset* a = BestAsset(inst, assets, "");
  std::string s = S(inst.label()) + " (" + ColourText(inst) + " " +
                  (inst.may_be_several() ? "segment that may be several objects"
                   : a != nullptr        ? a->name
                                         : "object of no known model");
  if (inst.pose().valid()) {
    s += Fmt(" at x %.2f y %.2f in base)", inst.pose().position()[0], inst.pose().position()[1]);
  } else {
    s += Fmt(" at x %.2f z %.2f in camera)", inst.pose_camera().position()[0], inst.pose_camera().position()[2]);
  }
  return s;
}

GroundingCore::GroundingCore(CellConfig cell, AssetLibrary assets)
    : cell_(std::move(cell)), assets_(std::move(assets)) {}

GroundingDecision GroundingCore::Ground(const GroundingInput& in) const {
  GroundingDecision d;
  if (in.snapshot == nullptr || !in.snapshot->error().to_string().empty()) {
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_STALE_OBSERVATION;
    d.detail = in.snapshot == nullptr ? "no scene observation arrived for this instruction"
                                      : "the scene observation could not be read: " + in.snapshot->error().to_string();
    return d;
  }
  Scene sc{*in.snapshot, cell_, assets_};
  const CameraConfig* cam = cell_.Camera(in.snapshot->camera().to_string());
  if (cam != nullptr) sc.cam_T_base = cam->pose.Isometry().inverse();
  Grounder g(in, sc);
  return g.Run();
}

}  // namespace groundcell::grounding
