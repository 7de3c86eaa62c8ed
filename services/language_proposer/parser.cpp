#include "parser.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>

#include "groundcell/units.hpp"

namespace groundcell::proposer {

namespace {

using lexicon::Lexicon;
using lexicon::Phrase;
using Tokens = std::vector<std::string>;

/** Bound of every sequence of a TypedIntent (and of an object's attributes) in the IDL. */
constexpr size_t kMaxItems = 8;

bool IsSep(const std::string& t) { return t == "," || t == ";" || t == "."; }

bool IsLabelToken(const std::string& t, const Lexicon& lex) {
  return std::find(lex.fixture_labels.begin(), lex.fixture_labels.end(), t) != lex.fixture_labels.end();
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool DependsOnViewpoint(RelationKind k, const Lexicon& lex) {
  return std::find(lex.viewpoint_dependent.begin(), lex.viewpoint_dependent.end(), k) != lex.viewpoint_dependent.end();
}

bool SelectorDependsOnViewpoint(SelectorKind s) {
  return s == SELECTOR_KIND_LEFTMOST || s == SELECTOR_KIND_RIGHTMOST || s == SELECTOR_KIND_FRONTMOST ||
         s == SELECTOR_KIND_BACKMOST;
}

SelectorKind SelectorOf(const std::string& name) {
  if (name == "leftmost") return SELECTOR_KIND_LEFTMOST;
  if (name == "rightmost") return SELECTOR_KIND_RIGHTMOST;
  if (name == "frontmost") return SELECTOR_KIND_FRONTMOST;
  if (name == "backmost") return SELECTOR_KIND_BACKMOST;
  if (name == "nearest") return SELECTOR_KIND_NEAREST;
  if (name == "farthest") return SELECTOR_KIND_FARTHEST;
  return SELECTOR_KIND_NONE;
}

QuantityValue NoQuantity() {
  QuantityValue q;
  q.has_value(false);
  q.value(0);
  q.unit(UNIT_NONE);
  return q;
}

/** The parse of one text: clauses, references, goals, prohibitions. */
class Parser {
 public:
  Parser(const Lexicon& lex, Tokens tokens) : lex_(lex), t_(std::move(tokens)), used_(t_.size(), false) {}

  /** Starts from an earlier turn's intent (dialogue answers). */
  void Seed(const groundcell::TypedIntent& intent) {
    objects_ = intent.objects();
    relations_ = intent.relations();
    goals_ = intent.goals();
    prohibitions_ = intent.prohibitions();
    quantities_ = intent.quantities();
    viewpoint_ = intent.viewpoint().kind();
    viewpoint_explicit_ = intent.viewpoint_explicit();
  }

  ParseOutput Instruction() {
    ExtractViewpoints();
    for (const auto& [b, e] : Clauses()) Clause(b, e);
    return Finish(/*need_goal=*/true);
  }

  ParseOutput Answer(QuestionKind q, const std::string& ref) {
    ExtractViewpoints();
    switch (q) {
      case QUESTION_KIND_WHICH_UNIT: AnswerUnit(); break;
      case QUESTION_KIND_WHICH_VIEWPOINT: AnswerViewpoint(); break;
      case QUESTION_KIND_WHICH_OBJECT: AnswerObject(ref); break;
      case QUESTION_KIND_WHICH_PART: AnswerPart(ref); break;
      default: break;
    }
    return Finish(/*need_goal=*/false);
  }

 private:
  // ---- token helpers
  size_t M(size_t pos, size_t end, const std::vector<Phrase>& phrases) const {
    const size_t n = lexicon::MatchAt(t_, pos, phrases);
    return pos + n <= end ? n : 0;
  }
  void Use(size_t a, size_t n) {
    for (size_t k = a; k < a + n && k < used_.size(); ++k) used_[k] = true;
  }
  bool Word(size_t pos, size_t end, std::string_view w) const { return pos < end && t_[pos] == w; }
  /** Skips fillers (marking them used). */
  void SkipFillers(size_t& pos, size_t end) {
    while (pos < end) {
      size_t n = M(pos, end, lex_.fillers);
      if (n == 0) break;
      if (n == 1 && UnitArticle(pos, end)) break;  // "an inch" is a quantity
      // a filler never eats into a negation: "please do not touch" is "please" + "do not touch"
      for (size_t k = 1; k < n; ++k) {
        if (NegationAt(pos + k, end)) {
          n = k;
          break;
        }
      }
      Use(pos, n);
      pos += n;
    }
  }

  /** "a"/"an" before a unit word other than "in", "m" or "s" ("an inch", "a centimetre"). */
  bool UnitArticle(size_t pos, size_t end) const {
    if (pos + 1 >= end || (t_[pos] != "a" && t_[pos] != "an")) return false;
    const std::string& u = t_[pos + 1];
    return u != "in" && u != "m" && u != "s" && u != "n" && ParseUnitWord(u).has_value();
  }

  bool NegationAt(size_t pos, size_t end) const {
    for (const auto& [kind, phrases] : lex_.negation) {
      if (M(pos, end, phrases) > 0) return true;
    }
    return false;
  }

  // ---- viewpoints and clauses
  /**
   * Takes the viewpoint phrases out of the text, wherever they stand ("from the robot base
   * viewpoint grasp ...", "grasp the peg from my side on the left"), so that the clause grammar
   * never sees them: with or without a comma around them, the rest reads the same. A phrase
   * ending in a side word ("on my left") leaves the side behind ("on the left").
   */
  void ExtractViewpoints() {
    std::optional<FrameKind> found;
    Tokens kept;
    for (size_t i = 0; i < t_.size();) {
      size_t n = 0;
      FrameKind frame = FRAME_KIND_NONE;
      for (const auto& [f, phrases] : lex_.viewpoints) {
        if (const size_t m = lexicon::MatchAt(t_, i, phrases); m > n) {
          n = m;
          frame = f;
        }
      }
      if (n == 0) {
        kept.push_back(t_[i]);
        ++i;
        continue;
      }
      if (found && *found != frame) viewpoint_conflict_ = true;
      found = frame;
      const std::string& last = t_[i + n - 1];
      if (n > 1 && PrenominalRelation(last) != RELATION_KIND_NONE) {
        kept.push_back("the");
        kept.push_back(last);
      }
      i += n;
    }
    // separators that now stand next to each other (or at an edge) become one (or none)
    Tokens out;
    for (std::string& t : kept) {
      if (IsSep(t)) {
        if (out.empty()) continue;
        if (IsSep(out.back())) {
          if (t != ",") out.back() = t;  // the stronger separator wins
          continue;
        }
      }
      out.push_back(std::move(t));
    }
    while (!out.empty() && IsSep(out.back())) out.pop_back();
    t_ = std::move(out);
    used_.assign(t_.size(), false);
    if (found) {
      viewpoint_ = *found;
      viewpoint_explicit_ = true;
    }
  }

  bool StartsClause(size_t pos) const {
    if (pos >= t_.size()) return false;
    size_t p = pos;
    while (p < t_.size()) {
      const size_t n = lexicon::MatchAt(t_, p, lex_.fillers);
      if (n == 0) break;
      p += n;
    }
    if (p >= t_.size()) return false;
    for (const auto& v : lex_.verbs) {
      if (lexicon::MatchAt(t_, p, v.words) > 0) return true;
    }
    for (const auto& [k, ph] : lex_.negation) {
      if (lexicon::MatchAt(t_, p, ph) > 0) return true;
    }
    return t_[p] == "leave" || t_[p] == "keep" || t_[p] == "stay" || t_[p] == "not" || t_[p] == "never";
  }

  /** Clause spans: split at separators and at sequencing words before a new verb or negation. */
  std::vector<std::pair<size_t, size_t>> Clauses() {
    std::vector<std::pair<size_t, size_t>> out;
    size_t begin = 0;
    auto cut = [&](size_t end) {
      if (end > begin) out.emplace_back(begin, end);
    };
    for (size_t i = 0; i < t_.size(); ++i) {
      if (IsSep(t_[i])) {
        Use(i, 1);
        cut(i);
        begin = i + 1;
        continue;
      }
      if (const size_t k = lexicon::MatchAt(t_, i, lex_.sequence_words); k > 0) {
        Use(i, k);
        cut(i);
        begin = i + k;
        i += k - 1;
        continue;
      }
      size_t n = 0;
      if (t_[i] == "and" && i + 1 < t_.size() && t_[i + 1] == "then") {
        n = 2;
      } else if (t_[i] == "after" && i + 1 < t_.size() && t_[i + 1] == "that") {
        n = 2;
      } else if ((t_[i] == "keeping" || t_[i] == "staying") && i > begin) {
        n = 0;  // "..., staying 5 cm from the cap": a clause of its own, its word read by KeepEmptyOrAway
        cut(i);
        begin = i;
        continue;
      } else if (t_[i] == "then" || t_[i] == "afterwards" || t_[i] == "next" || t_[i] == "finally" ||
                 t_[i] == "first" || t_[i] == "and" || t_[i] == "but" || t_[i] == "while" || t_[i] == "afterward") {
        n = 1;
      }
      if (n == 0) continue;
      const bool at_start = i == begin;
      if (at_start || StartsClause(i + n)) {
        if (t_[i] == "first" && !at_start) continue;
        Use(i, n);
        cut(i);
        begin = i + n;
        i += n - 1;
      }
    }
    cut(t_.size());
    // "grab the peg first and afterwards plug it in": a clause's last "first" or "and" says no more
    // than its separator does
    for (auto& [b, e] : out) {
      while (e > b && (t_[e - 1] == "first" || t_[e - 1] == "and")) {
        Use(e - 1, 1);
        --e;
      }
    }
    return out;
  }

  // ---- numbers and quantities
  std::optional<double> NumberWords(size_t& pos, size_t end) {
    double total = 0;
    size_t p = pos;
    bool any = false;
    while (p < end) {
      // "one hundred and ten": "and" inside a number after its hundreds
      if (any && total >= 100 && t_[p] == "and" && p + 1 < end && lex_.numbers.count(t_[p + 1]) != 0 &&
          lex_.numbers.at(t_[p + 1]) < 100) {
        ++p;
        continue;
      }
      // "a hundred"
      if (!any && (t_[p] == "a" || t_[p] == "an") && p + 1 < end && t_[p + 1] == "hundred") {
        ++p;
        continue;
      }
      // "twenty-five"
      std::string w = t_[p];
      double v = 0;
      const auto dash = w.find('-');
      if (dash != std::string::npos) {
        auto a = lex_.numbers.find(w.substr(0, dash));
        auto b = lex_.numbers.find(w.substr(dash + 1));
        if (a == lex_.numbers.end() || b == lex_.numbers.end()) break;
        v = a->second + b->second;
      } else {
        auto it = lex_.numbers.find(w);
        if (it == lex_.numbers.end()) break;
        v = it->second;
      }
      if (v == 100 && any) {
        total *= 100;
      } else {
        total += v;
      }
      any = true;
      ++p;
    }
    if (!any) return std::nullopt;
    // "one point five": the digits after the point, one word each
    if (p + 1 < end && t_[p] == "point") {
      double scale = 0.1, frac = 0;
      size_t q = p + 1;
      while (q < end) {
        auto it = lex_.numbers.find(t_[q]);
        if (it == lex_.numbers.end() || it->second >= 10 || it->second != std::floor(it->second)) break;
        frac += it->second * scale;
        scale /= 10;
        ++q;
      }
      if (q > p + 1) {
        total += frac;
        p = q;
      }
    }
    Use(pos, p - pos);
    pos = p;
    return total;
  }

  std::optional<QuantityValue> Quantity(size_t& pos, size_t end) {
    if (pos >= end) return std::nullopt;
    // "an inch", "a centimetre": one of the unit
    if (UnitArticle(pos, end)) {
      if (auto u = ParseUnitWord(t_[pos + 1])) {
        QuantityValue q;
        q.has_value(true);
        q.value(1);
        q.unit(*u);
        Use(pos, 2);
        pos += 2;
        return q;
      }
    }
    std::optional<double> value;
    double v = 0;
    const std::string& w = t_[pos];
    auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec == std::errc() && ptr == w.data() + w.size() && std::isfinite(v)) {
      value = v;
      Use(pos, 1);
      ++pos;
    } else {
      value = NumberWords(pos, end);
    }
    if (!value) return std::nullopt;
    QuantityValue q;
    q.has_value(true);
    q.value(*value);
    q.unit(UNIT_NONE);
    // "half an inch", "a hundred mm": an article between the number and its unit
    if (pos + 1 < end && (t_[pos] == "a" || t_[pos] == "an") && ParseUnitWord(t_[pos + 1])) {
      Use(pos, 1);
      ++pos;
    }
    if (pos < end && !InIsPreposition(pos, end)) {
      if (auto u = ParseUnitWord(t_[pos])) {
        q.unit(*u);
        Use(pos, 1);
        ++pos;
      }
    }
    return q;
  }

  /** "in" after a number is the unit inch only when no noun phrase or "front" follows it. */
  bool InIsPreposition(size_t pos, size_t end) const {
    if (t_[pos] != "in") return false;
    if (pos + 1 >= end || IsSep(t_[pos + 1])) return false;
    const std::string& next = t_[pos + 1];
    return !(next == "above" || next == "over" || next == "away" || next == "from" || next == "below" ||
             next == "inches");
  }

  // ---- references
  std::string NewRef(groundcell::ObjectRef r) {
    std::sort(r.attributes().begin(), r.attributes().end(), [](const ObjectAttribute& a, const ObjectAttribute& b) {
      return std::make_pair(a.kind(), a.word().to_string()) < std::make_pair(b.kind(), b.word().to_string());
    });
    const bool fresh = fresh_ref_;  // "not the one on the right": another object of the same noun
    fresh_ref_ = false;
    if (!r.deictic() && !fresh) {
      for (groundcell::ObjectRef& o : objects_) {
        if (!o.deictic() && o.category() == r.category() && o.fixture_label() == r.fixture_label() &&
            o.selector() == r.selector() && o.ordinal() == r.ordinal() && o.attributes() == r.attributes()) {
          if (!r.part().to_string().empty()) o.part(r.part());
          return o.ref().to_string();
        }
      }
    }
    r.ref("o" + std::to_string(objects_.size() + 1));
    objects_.push_back(r);
    return r.ref().to_string();
  }

  groundcell::ObjectRef* Find(const std::string& ref) {
    for (auto& o : objects_) {
      if (o.ref() == ref) return &o;
    }
    return nullptr;
  }

  /** A noun phrase at pos: determiners, ordinal/superlative, attributes, noun, fixture label. */
  std::optional<std::string> NounPhrase(size_t& pos, size_t end) {
    std::vector<RelationKind> prenominal;
    auto result = NounPhraseCore(pos, end, prenominal);
    if (result) {
      for (RelationKind k : prenominal) AddRelation(k, *result, "");
    }
    return result;
  }

  /** "left", "right" used before a noun ("the right hole") rank it among alternatives. */
  RelationKind PrenominalRelation(const std::string& w) const {
    for (const auto& entry : lex_.relations) {
      for (const Phrase& p : entry.alone) {
        if (p.size() == 1 && p[0] == w) return entry.relation;
      }
    }
    return RELATION_KIND_NONE;
  }

  std::optional<std::string> NounPhraseCore(size_t& pos, size_t end, std::vector<RelationKind>& prenominal) {
    groundcell::ObjectRef r;
    r.selector(SELECTOR_KIND_NONE);
    size_t p = pos;
    bool any = false;
    std::vector<size_t> consumed;
    auto take = [&](size_t n) {
      for (size_t k = 0; k < n; ++k) consumed.push_back(p + k);
      p += n;
    };
    while (p < end) {
      if (size_t n = M(p, end, lex_.deixis); n > 0) {
        const std::string w = t_[p];
        const bool determiner = n == 1 && (w == "that" || w == "this" || w == "those" || w == "these") &&
                                p + 1 < end && !IsSep(t_[p + 1]) && LooksLikeNominal(p + 1, end);
        if (determiner) {
          r.deictic(true);
          take(1);
          continue;
        }
        if (any) break;
        take(n);
        for (size_t k : consumed) Use(k, 1);
        pos = p;
        if ((w == "it" || w == "them") && !last_subject_.empty()) return last_subject_;
        r.deictic(true);
        return NewRef(r);
      }
      if (auto it = lex_.ordinals.find(t_[p]); it != lex_.ordinals.end()) {
        r.selector(SELECTOR_KIND_ORDINAL);
        r.ordinal(static_cast<uint32_t>(it->second));
        any = true;
        take(1);
        continue;
      }
      if (auto it = lex_.superlatives.find(t_[p]); it != lex_.superlatives.end()) {
        r.selector(SelectorOf(it->second));
        any = true;
        take(1);
        continue;
      }
      if (AddAttribute(r, t_[p])) {
        any = true;
        take(1);
        continue;
      }
      if (const RelationKind k = PrenominalRelation(t_[p]); k != RELATION_KIND_NONE && LooksLikeNominal(p + 1, end)) {
        prenominal.push_back(k);
        any = true;
        take(1);
        continue;
      }
      if (auto it = lex_.parts.find(t_[p]); it != lex_.parts.end() && Word(p + 1, end, "of")) {
        r.part(it->second);
        take(2);
        continue;
      }
      // "the bracket's slot": the object, then its part
      if (const std::string cat = PossessiveCategory(t_[p]); !cat.empty()) {
        r.category(cat);
        take(1);
        if (p < end) {
          if (auto it = lex_.parts.find(t_[p]); it != lex_.parts.end()) {
            r.part(it->second);
            take(1);
          }
        }
        any = true;
        break;
      }
      bool noun = false;
      for (const auto& [category, words] : lex_.nouns) {
        if (size_t n = M(p, end, words); n > 0) {
          r.category(category);
          take(n);
          noun = true;
          break;
        }
      }
      if (noun) {
        any = true;
        if (p < end && (IsLabelToken(t_[p], lex_) || (t_[p].size() == 1 && r.category() == "socket" &&
                                                       IsLabelToken(Upper(t_[p]), lex_)))) {
          r.fixture_label(Upper(t_[p]));
          take(1);
        } else if (const size_t n = M(p, end, lex_.label_markers); n > 0 && p + n < end && t_[p + n].size() == 1 &&
                                                                     IsLabelToken(Upper(t_[p + n]), lex_)) {
          // "the hole labelled C", "the socket marked b", "the socket with the label A"
          r.fixture_label(Upper(t_[p + n]));
          take(n + 1);
        }
        break;
      }
      // "the one marked A", "the one labelled C": a fixture known by its label
      if (t_[p] == "one" && !any) {
        if (const size_t n = M(p + 1, end, lex_.label_markers); n > 0 && p + 1 + n < end && t_[p + 1 + n].size() == 1 &&
                                                                 IsLabelToken(Upper(t_[p + 1 + n]), lex_)) {
          r.category("socket");
          r.fixture_label(Upper(t_[p + 1 + n]));
          take(n + 2);
          any = true;
          break;
        }
      }
      // "not the one on the crate": the noun just used
      if (t_[p] == "one" && !any && !ElidedCategory().empty()) {
        r.category(ElidedCategory());
        take(1);
        any = true;
        fresh_ref_ = true;
        break;
      }
      if (t_[p] == "one" && any) {
        take(1);
        // "grasp the blue peg, not the red one": "one" stands for the noun just used
        if (r.category().to_string().empty() && !r.deictic()) r.category(ElidedCategory());
        break;
      }
      // "the slot", "the flange": an object known by its part only (grounding finds whose)
      if (auto it = lex_.parts.find(t_[p]); it != lex_.parts.end() && r.part().to_string().empty()) {
        r.part(it->second);
        any = true;
        take(1);
        break;
      }
      // a lone capital before a noun phrase is the article of a capitalised text ("GRASP A PEG")
      if (!any && IsLabelToken(t_[p], lex_) && t_[p] == "A" && LooksLikeNominal(p + 1, end)) {
        take(1);
        continue;
      }
      if (!any && IsLabelToken(t_[p], lex_)) {  // "into A", "leave A empty"
        r.category("socket");
        r.fixture_label(t_[p]);
        any = true;
        take(1);
        break;
      }
      if (size_t n = M(p, end, lex_.fillers); n > 0) {
        take(n);
        continue;
      }
      break;
    }
    if (!any) return std::nullopt;
    for (size_t k : consumed) Use(k, 1);
    pos = p;
    return NewRef(r);
  }

  /** "bracket's" -> "bracket" (its category), or "" when the word is no possessive noun. */
  std::string PossessiveCategory(const std::string& w) const {
    if (w.size() < 3 || w.compare(w.size() - 2, 2, "'s") != 0) return "";
    const Tokens stem{w.substr(0, w.size() - 2)};
    for (const auto& [category, words] : lex_.nouns) {
      if (lexicon::MatchAt(stem, 0, words) == 1) return category;
    }
    return "";
  }

  /** The category an elliptical "one" stands for: the last subject's, else the last noun's. */
  std::string ElidedCategory() {
    if (const auto* o = Find(last_subject_); o != nullptr && !o->category().to_string().empty()) {
      return o->category().to_string();
    }
    for (auto it = objects_.rbegin(); it != objects_.rend(); ++it) {
      if (!it->category().to_string().empty()) return it->category().to_string();
    }
    return "";
  }

  bool LooksLikeNominal(size_t p, size_t end) const {
    if (p >= end) return false;
    const std::string& w = t_[p];
    if (lex_.colors.count(w) || lex_.shapes.count(w) || lex_.marks.count(w) || lex_.sizes.count(w) ||
        lex_.ordinals.count(w) || lex_.superlatives.count(w) || w == "one") {
      return true;
    }
    for (const auto& [c, words] : lex_.nouns) {
      if (M(p, end, words) > 0) return true;
    }
    return false;
  }

  bool AddAttribute(groundcell::ObjectRef& r, const std::string& w) const {
    const std::pair<const std::map<std::string, std::string>*, AttributeKind> tables[] = {
        {&lex_.colors, ATTRIBUTE_KIND_COLOR},
        {&lex_.shapes, ATTRIBUTE_KIND_SHAPE},
        {&lex_.marks, ATTRIBUTE_KIND_MARK},
        {&lex_.sizes, ATTRIBUTE_KIND_SIZE}};
    for (const auto& [table, kind] : tables) {
      auto it = table->find(w);
      if (it == table->end()) continue;
      ObjectAttribute a;
      a.kind(kind);
      a.word(it->second);
      for (const auto& existing : r.attributes()) {
        if (existing == a) return true;
      }
      r.attributes().push_back(a);
      return true;
    }
    return false;
  }

  void AddRelation(RelationKind kind, const std::string& subject, const std::string& anchor,
                   const std::string& anchor2 = "") {
    RelationRef rel;
    rel.kind(kind);
    rel.subject(subject);
    rel.anchor(anchor);
    rel.anchor2(anchor2);
    rel.margin(NoQuantity());
    rel.negated(negate_next_ && !anchor.empty());
    if (!anchor.empty()) negate_next_ = false;
    for (const auto& r : relations_) {
      if (r == rel) return;
    }
    relations_.push_back(rel);
  }

  /** Whether a relation phrase (with or without anchor) starts at pos. */
  bool RelationStartsAt(size_t pos, size_t end) const {
    for (const auto& entry : lex_.relations) {
      if (M(pos, end, entry.with_anchor) > 0 || M(pos, end, entry.alone) > 0) return true;
    }
    return false;
  }

  void SortAttributes(groundcell::ObjectRef& o) const {
    auto& attrs = o.attributes();
    std::sort(attrs.begin(), attrs.end(), [](const ObjectAttribute& a, const ObjectAttribute& b) {
      return std::make_pair(a.kind(), a.word().to_string()) < std::make_pair(b.kind(), b.word().to_string());
    });
  }

  bool AttributeWord(const std::string& w) const {
    return lex_.colors.count(w) || lex_.shapes.count(w) || lex_.marks.count(w) || lex_.sizes.count(w);
  }

  /**
   * Length of a relative clause's opening ("that is", "which", "sitting", "that's") when a
   * modifier of the object follows it: a relation, a superlative or an attribute (0 if not).
   */
  /** Whether a relation with its anchor ("near the cap", "left of socket A") starts at pos. */
  bool AnchoredRelationAt(size_t pos, size_t end) const {
    for (const auto& entry : lex_.relations) {
      if (const size_t n = M(pos, end, entry.with_anchor); n > 0 && NominalAhead(pos + n, end)) return true;
    }
    return false;
  }

  size_t RelativeIntro(size_t pos, size_t end) const {
    size_t p = pos + M(pos, end, lex_.relative_pronouns);
    p += M(p, end, lex_.copulas);
    // "that isn't near the crate": only a relation with an anchor can be negated; "that isn't
    // red", "not on the left" say what the contract cannot, and stay unread
    if (p < end && (t_[p] == "isn't" || t_[p] == "aren't")) return AnchoredRelationAt(p + 1, end) ? p + 1 - pos : 0;
    if (p == pos || p >= end) return 0;
    // "which is not near the crate": the negation stays for the relation
    if (Word(p, end, "not")) return AnchoredRelationAt(p + 1, end) ? p - pos : 0;
    if (RelationStartsAt(p, end) || AttributeWord(t_[p]) || lex_.superlatives.count(t_[p]) != 0) return p - pos;
    return 0;
  }

  /** A superlative with its anchor at pos (see PostModifiers); returns the position after it, or 0. */
  size_t AnchoredSuperlative(const std::string& ref, size_t pos, size_t end, bool stop_at_targets) {
    if (pos >= end) return 0;
    auto ranked = [&](const std::string& name) { return name == "nearest" || name == "farthest"; };
    size_t p = pos;
    std::string name;
    if (auto it = lex_.superlatives.find(t_[pos]); it != lex_.superlatives.end() && !ranked(it->second)) {
      // "the bracket that is leftmost": a superlative after the noun that takes no anchor
      auto* o = Find(ref);
      if (o == nullptr || o->selector() != SELECTOR_KIND_NONE) return 0;
      o->selector(SelectorOf(it->second));
      Use(pos, 1);
      return pos + 1;
    }
    if (auto it = lex_.superlatives.find(t_[pos]); it != lex_.superlatives.end() && ranked(it->second)) {
      name = it->second;
      ++p;
      if (Word(p, end, "to") || Word(p, end, "from")) ++p;
    } else if (!stop_at_targets && (Word(pos, end, "to") || Word(pos, end, "from"))) {
      const auto* o = Find(ref);
      if (o == nullptr || !o->selector_anchor().to_string().empty() ||
          (o->selector() != SELECTOR_KIND_NEAREST && o->selector() != SELECTOR_KIND_FARTHEST)) {
        return 0;
      }
      ++p;
    } else {
      return 0;
    }
    // "nearest to me", "farthest from me": ranked from the operator's side; "nearest to the robot
    // base" (its viewpoint phrase taken out, "to" left): from the robot's
    if (!name.empty() && p > pos + 1 && (Word(p, end, "me") || p >= end || IsSep(t_[p]))) {
      auto* o = Find(ref);
      if (o == nullptr) return 0;
      o->selector(SelectorOf(name));
      if (Word(p, end, "me")) {
        operator_ranked_.insert(ref);
        ++p;
      }
      Use(pos, p - pos);
      return p;
    }
    size_t q = p;
    auto anchor = NounPhrase(q, end);
    if (anchor && *anchor != ref) {
      // the anchor's own superlative: "next to the block nearest to the crate"
      if (const size_t r = AnchoredSuperlative(*anchor, q, end, true); r > 0) q = r;
    }
    if (!anchor || *anchor == ref) {
      // "the peg that is leftmost": a superlative after the noun, without an anchor
      auto it = lex_.superlatives.find(t_[pos]);
      if (it == lex_.superlatives.end() || p != pos + 1) return 0;
      if (auto* o = Find(ref); o != nullptr && o->selector() == SELECTOR_KIND_NONE) {
        o->selector(SelectorOf(it->second));
        Use(pos, 1);
        return pos + 1;
      }
      return 0;
    }
    auto* o = Find(ref);  // NounPhrase may have grown objects_
    if (!name.empty()) o->selector(SelectorOf(name));
    o->selector_anchor(*anchor);
    Use(pos, p - pos);
    return q;
  }

  /** After a noun phrase: parts ("by its flange") and relations ("on the left", "left of the cap"). */
  void PostModifiers(const std::string& ref, size_t& pos, size_t end, bool stop_at_targets) {
    PostModifiersOf(ref, pos, end, stop_at_targets);
    negate_next_ = false;  // a negation never reaches another object's relation
  }

  void PostModifiersOf(const std::string& ref, size_t& pos, size_t end, bool stop_at_targets) {
    std::vector<size_t> pending_alone;  // relations without anchor that a later "and ... of X" completes
    while (pos < end) {
      // a negation reaches only the anchored relation right after it
      if (negate_next_ && !AnchoredRelationAt(pos, end)) negate_next_ = false;
      if (size_t n = M(pos, end, lex_.part_markers); n > 0 && pos + n < end && lex_.parts.count(t_[pos + n])) {
        if (auto* o = Find(ref)) o->part(lex_.parts.at(t_[pos + n]));
        Use(pos, n + 1);
        pos += n + 1;
        continue;
      }
      if (t_[pos] == "both") {
        Use(pos, 1);
        ++pos;
        continue;
      }
      if (stop_at_above_ && (Word(pos, end, "above") || Word(pos, end, "over"))) break;
      // a relative clause or participle: "that is left of the cap", "sitting behind the crate",
      // "which is blue"; what follows it modifies the object as if it stood right after the noun
      if (const size_t n = RelativeIntro(pos, end); n > 0) {
        if (t_[pos + n - 1] == "isn't" || t_[pos + n - 1] == "aren't") negate_next_ = true;
        Use(pos, n);
        pos += n;
        while (pos < end) {
          auto* o = Find(ref);
          if (o == nullptr || !AddAttribute(*o, t_[pos])) break;
          SortAttributes(*o);
          Use(pos, 1);
          ++pos;
        }
        continue;
      }
      // "the peg not next to the cap": the anchored relation that follows must not hold
      if (Word(pos, end, "not") && AnchoredRelationAt(pos + 1, end)) {
        negate_next_ = true;
        Use(pos, 1);
        ++pos;
        continue;
      }
      // words that never change the meaning ("set it down next to the crate")
      if (const size_t n = M(pos, end, lex_.fillers); n > 0 && !NegationAt(pos, end) &&
                                                        !(pos + n < end && ParseUnitWord(t_[pos + n]))) {
        Use(pos, n);
        pos += n;
        continue;
      }
      // "the socket on the left labelled B"
      if (const size_t n = M(pos, end, lex_.label_markers); n > 0 && pos + n < end && t_[pos + n].size() == 1 &&
                                                               IsLabelToken(Upper(t_[pos + n]), lex_)) {
        if (auto* o = Find(ref); o != nullptr && o->fixture_label().to_string().empty()) {
          o->fixture_label(Upper(t_[pos + n]));
          Use(pos, n + 1);
          pos += n + 1;
          continue;
        }
      }
      // a superlative after the noun takes its anchor: "the peg nearest to socket C", "the cap
      // farthest from the block"; before the noun, only "to"/"from" follows ("the nearest peg to
      // socket C"), and not where "to" introduces a goal's destination
      if (const size_t n = AnchoredSuperlative(ref, pos, end, stop_at_targets); n > 0) {
        pos = n;
        continue;
      }
      // "left of the cap and near the block", "... but behind the peg", "... and not near socket C":
      // one more relation of the same object
      if ((t_[pos] == "and" || t_[pos] == "but") && pending_alone.empty() && pos + 1 < end &&
          (RelationStartsAt(pos + 1, end) || (Word(pos + 1, end, "not") && AnchoredRelationAt(pos + 2, end)))) {
        Use(pos, 1);
        ++pos;
        continue;
      }
      // "the second from the left": count from that side
      if (Word(pos, end, "from") && pos + 1 < end) {
        size_t p = pos + 1;
        if (Word(p, end, "the")) ++p;
        const SelectorKind side = Word(p, end, "left")    ? SELECTOR_KIND_LEFTMOST
                                  : Word(p, end, "right") ? SELECTOR_KIND_RIGHTMOST
                                  : Word(p, end, "front") ? SELECTOR_KIND_FRONTMOST
                                  : Word(p, end, "back")  ? SELECTOR_KIND_BACKMOST
                                                          : SELECTOR_KIND_NONE;
        auto* o = Find(ref);
        if (side != SELECTOR_KIND_NONE && o != nullptr && o->selector() == SELECTOR_KIND_ORDINAL) {
          o->selector(side);
          Use(pos, p + 1 - pos);
          pos = p + 1;
          continue;
        }
      }
      if (stop_at_targets && M(pos, end, lex_.targets) > 0) {
        // "on the left of the cap" is a relation, not the target marker "on"
        size_t longest = 0;
        for (const auto& entry : lex_.relations) {
          longest = std::max({longest, M(pos, end, entry.with_anchor), M(pos, end, entry.alone)});
        }
        if (longest <= M(pos, end, lex_.targets)) return;
      }
      bool matched = false;
      for (const auto& entry : lex_.relations) {
        if (size_t n = M(pos, end, entry.with_anchor); n > 0) {
          size_t p = pos + n;
          const bool negated = negate_next_;
          negate_next_ = false;
          // "left of and in front of the crate": the anchor comes with the last relation
          if (Word(p, end, "and") && RelationStartsAt(p + 1, end)) {
            relations_.push_back({});
            relations_.back().kind(entry.relation);
            relations_.back().subject(ref);
            relations_.back().margin(NoQuantity());
            pending_alone.push_back(relations_.size() - 1);
            Use(pos, n + 1);
            pos = p + 1;
            matched = true;
            break;
          }
          auto anchor = NounPhrase(p, end);
          if (!anchor) {
            negate_next_ = negated;
            continue;
          }
          if (p < end) {  // "next to the block nearest to the crate"
            if (const size_t r = AnchoredSuperlative(*anchor, p, end, true); r > 0) p = r;
          }
          std::string anchor2;
          if (entry.relation == RELATION_KIND_BETWEEN && Word(p, end, "and")) {
            size_t q = p + 1;
            if (auto second = NounPhrase(q, end)) {
              Use(p, 1);
              anchor2 = *second;
              p = q;
            }
          }
          Use(pos, n);
          negate_next_ = negated;
          AddRelation(entry.relation, ref, *anchor, anchor2);
          for (size_t idx : pending_alone) relations_[idx].anchor(*anchor);
          pending_alone.clear();
          pos = p;
          matched = true;
          break;
        }
      }
      if (matched) continue;
      for (const auto& entry : lex_.relations) {
        if (size_t n = M(pos, end, entry.alone); n > 0) {
          Use(pos, n);
          pos += n;
          // "left and right of A": the anchor comes with the last relation of the conjunction
          if (Word(pos, end, "and")) {
            relations_.push_back({});
            relations_.back().kind(entry.relation);
            relations_.back().subject(ref);
            relations_.back().margin(NoQuantity());
            pending_alone.push_back(relations_.size() - 1);
            Use(pos, 1);
            ++pos;
          } else {
            AddRelation(entry.relation, ref, "");
          }
          matched = true;
          break;
        }
      }
      if (!matched) break;
    }
    // a conjunction that never got its anchor ("left and near") ranks among alternatives
  }

  /** What a tentative reading may change, to undo it when it does not fit. */
  struct Snapshot {
    std::vector<bool> used;
    std::vector<groundcell::ObjectRef> objects;
    std::vector<RelationRef> relations;
    std::string last_subject;
  };
  Snapshot Save() const { return {used_, objects_, relations_, last_subject_}; }
  void Restore(Snapshot s) {
    used_ = std::move(s.used);
    objects_ = std::move(s.objects);
    relations_ = std::move(s.relations);
    last_subject_ = std::move(s.last_subject);
  }

  /** Whether a goal verb phrase starts at p (after fillers); its goal and length. */
  std::optional<std::pair<GoalKind, size_t>> VerbAt(size_t p, size_t end) const {
    GoalKind goal = GOAL_KIND_NONE;
    size_t best = 0;
    for (const auto& v : lex_.verbs) {
      if (size_t n = M(p, end, v.words); n > best) {
        best = n;
        goal = v.goal;
      }
    }
    if (best == 0) return std::nullopt;
    return std::make_pair(goal, best);
  }

  /**
   * A clause that begins with its object. "The bracket next to socket B, pick it up": the object
   * alone is what the next clause's "it" means; "the cube in front of the bracket, put it on the
   * block" the same with a verb after it; "the cube goes on the block", "the cap should be 2 cm
   * above socket A" state the goal. False (and nothing read) when the clause is none of these.
   */
  bool Topic(size_t pos, size_t end) {
    if (!NominalAhead(pos, end)) return false;
    Snapshot before = Save();
    size_t p = pos;
    auto ref = NounPhrase(p, end);
    if (!ref) return false;
    PostModifiers(*ref, p, end, false);
    SkipFillers(p, end);
    if (p >= end) {
      // an object alone is what the next clause's "it" means, only before anything else was said
      // ("the bracket next to socket B, pick it up"): after a goal or a prohibition a noun phrase
      // alone is a correction or a list item ("..., sorry, socket B"), which is not read
      if (!goals_.empty() || !prohibitions_.empty() || end >= t_.size()) {
        Restore(std::move(before));
        return false;
      }
      last_subject_ = *ref;
      return true;
    }
    if (VerbAt(p, end) || NegationAt(p, end)) {
      last_subject_ = *ref;
      Clause(p, end);
      return true;
    }
    // "goes on", "should end up on", "should be sitting": the state the object is to be in, in
    // words of a change to come; never of a state that holds ("the cap stays on the block", "the
    // cap is on the block" describe, they ask nothing)
    static const std::set<std::string> kState{"should", "must", "will", "needs", "need", "to", "be", "end",
                                              "ends", "up", "go", "goes", "gets", "get", "sitting", "placed"};
    size_t q = p;
    while (q < end && kState.count(t_[q]) != 0 && !(t_[q] == "to" && NominalAhead(q + 1, end))) ++q;
    // "peg -> C" ("->" is "to"), "red cube into A": the object and where it goes, no verb
    const bool bare_place = q == p && (Word(q, end, "in") || Word(q, end, "into") || Word(q, end, "onto") ||
                                       Word(q, end, "to") || Word(q, end, "on"));
    // "A stays empty", "socket B should remain free"
    {
      static const std::set<std::string> kStay{"stays", "stay", "remains", "remain", "should", "must", "be", "kept"};
      size_t k = p;
      while (k < end && kStay.count(t_[k]) != 0) ++k;
      if (k > p && k + 1 == end && (t_[k] == "empty" || t_[k] == "free")) {
        Use(p, k + 1 - p);
        Prohibition pr;
        pr.kind(PROHIBITION_KIND_KEEP_EMPTY);
        pr.entity(*ref);
        pr.distance(NoQuantity());
        AddProhibition(pr);
        return true;
      }
    }
    if (q > p || bare_place) {
      const size_t n = M(q, end, lex_.targets);
      const bool place = n > 0 && NominalAhead(q + n, end);
      const bool above = Word(q, end, "above") || Word(q, end, "over") || NumberAhead(q, end);
      if (place || above) {
        Use(p, q - p);
        preset_subject_ = *ref;
        Goal(place ? (Word(q, end, "to") ? GOAL_KIND_AT : GOAL_KIND_PLACED) : GOAL_KIND_ABOVE, q, end);
        preset_subject_.clear();
        return true;
      }
    }
    Restore(std::move(before));
    return false;
  }

  /**
   * "Grab the block, the one left of the cap": "the one" with its attributes and modifiers says
   * more about the object just named. False (nothing read) when the clause is not that.
   */
  bool Apposition(size_t pos, size_t end) {
    if (last_subject_.empty() || Find(last_subject_) == nullptr) return false;
    Snapshot before = Save();
    size_t p = pos;
    SkipFillers(p, end);
    std::vector<size_t> attrs;
    while (p < end && AttributeWord(t_[p])) attrs.push_back(p++);
    if (!Word(p, end, "one")) {
      Restore(std::move(before));
      return false;
    }
    for (size_t k : attrs) {
      AddAttribute(*Find(last_subject_), t_[k]);
      Use(k, 1);
    }
    SortAttributes(*Find(last_subject_));
    Use(p, 1);
    ++p;
    PostModifiers(last_subject_, p, end, false);
    SkipFillers(p, end);
    if (p < end) {
      Restore(std::move(before));
      return false;
    }
    return true;
  }

  /** "Pause above socket C (about 8 mm)": a height alone, for the stop just said without one. */
  bool HeightClause(size_t pos, size_t end) {
    if (goals_.empty() || goals_.back().kind() != GOAL_KIND_ABOVE || goals_.back().offset().has_value()) return false;
    Snapshot before = Save();
    size_t p = pos;
    SkipFillers(p, end);
    auto q = Quantity(p, end);
    SkipFillers(p, end);
    if (!q || p < end) {
      Restore(std::move(before));
      return false;
    }
    goals_.back().offset(*q);
    AddQuantity("precontact_offset", *q);
    return true;
  }

  /** "Grab the pin, the lid and the small cube": more objects of the last one-object goal. */
  bool MoreObjectsClause(size_t pos, size_t end) {
    if (goals_.empty() || (goals_.back().kind() != GOAL_KIND_GRASPED && goals_.back().kind() != GOAL_KIND_RELEASED)) {
      return false;
    }
    if (!NominalAhead(pos, end)) return false;
    Snapshot before = Save();
    size_t p = pos;
    auto first = NounPhrase(p, end);
    if (!first) return false;
    PostModifiers(*first, p, end, false);
    std::vector<std::string> refs{*first};
    for (const std::string& r : MoreSubjects(p, end, false)) refs.push_back(r);
    SkipFillers(p, end);
    if (p < end) {
      Restore(std::move(before));
      return false;
    }
    const GoalPredicate last = goals_.back();  // a copy: RepeatFor grows goals_
    RepeatFor(last, refs);
    return true;
  }

  // ---- clauses
  void Clause(size_t begin, size_t end) {
    size_t pos = begin;
    SkipFillers(pos, end);
    if (pos >= end) return;
    for (const auto& [kind, phrases] : lex_.negation) {
      if (size_t n = M(pos, end, phrases); n > 0) {  // "do not use socket B" keeps it empty
        Use(pos, n);
        pos += n;
        ProhibitionList(kind, pos, end);
        return;
      }
    }
    // "not the red one" after a goal (when no negation phrase matched): the same kind of prohibition
    if (t_[pos] == "not") {
      Use(pos, 1);
      ++pos;
      const bool grasp = !goals_.empty() && goals_.back().kind() == GOAL_KIND_GRASPED;
      ProhibitionList(grasp ? PROHIBITION_KIND_NOT_GRASP : PROHIBITION_KIND_AVOID_CONTACT, pos, end);
      return;
    }
    if (KeepEmptyOrAway(pos, end)) return;
    // a fronted target: "Into hole C, insert the peg", "into hole C insert the peg"
    if (const size_t n = M(pos, end, lex_.targets); n > 0) {
      size_t p = pos + n;
      if (auto target = NounPhrase(p, end)) {
        PostModifiers(*target, p, end, false);
        Use(pos, n);
        front_target_ = *target;
        front_into_ = IntoMarker(pos, n);
        pos = p;
        SkipFillers(pos, end);
        if (pos >= end) return;  // its goal follows in the next clause
      }
    }
    if (Displacement(pos, end)) return;
    GoalKind goal = GOAL_KIND_NONE;
    size_t best = 0;
    for (const auto& v : lex_.verbs) {
      if (size_t n = M(pos, end, v.words); n > best) {
        best = n;
        goal = v.goal;
      }
    }
    if (best == 0) {
      if (Apposition(pos, end) || Topic(pos, end) || MoreObjectsClause(pos, end) || HeightClause(pos, end)) return;
      no_verb_ = true;
      return;  // unconsumed words are reported as unknown
    }
    // "assemble into socket A": a verb phrase ending in a target word leaves that word to
    // introduce the target (the subject is then the held object), unless another target word
    // follows ("push in the peg into socket A")
    if (best > 1 && pos + best < end && lexicon::MatchAt(Tokens{t_[pos + best - 1]}, 0, lex_.targets) == 1) {
      bool later = false;
      for (size_t i = pos + best; i < end && !later; ++i) later = M(i, end, lex_.targets) > 0;
      if (!later) --best;
    }
    Use(pos, best);
    pos += best;
    // an inline prohibition ("... without touching the cap") ends the goal's arguments
    size_t args_end = end;
    for (size_t i = pos; i < end && args_end == end; ++i) {
      for (const auto& [kind, phrases] : lex_.negation) {
        if (kind == PROHIBITION_KIND_KEEP_EMPTY) continue;
        if (size_t n = M(i, end, phrases); n > 0) {
          args_end = i;
          Use(i, n);
          size_t p = i + n;
          ProhibitionList(kind, p, end);
          break;
        }
      }
    }
    Goal(goal, pos, args_end);
  }

  /** Whether the target marker of n tokens at pos puts something inside ("into", "in"). */
  bool IntoMarker(size_t pos, size_t n) const {
    const std::string& w = t_[pos];
    return w == "into" || w == "inside" || (w == "in" && (n == 1 || t_[pos + 1] == "to"));
  }

  /** Whether a number starts at p: digits, a number word, "twenty-five", or "a"/"an" before a unit. */
  bool NumberAhead(size_t p, size_t end) const {
    if (p >= end) return false;
    const std::string& w = t_[p];
    if (std::isdigit(static_cast<unsigned char>(w[0])) != 0 || lex_.numbers.count(w) != 0) return true;
    if (const auto dash = w.find('-'); dash != std::string::npos) {
      return lex_.numbers.count(w.substr(0, dash)) != 0 && lex_.numbers.count(w.substr(dash + 1)) != 0;
    }
    return UnitArticle(p, end);
  }

  /** Whether a noun phrase begins at p, reading nothing (fillers before it allowed). */
  bool NominalAhead(size_t p, size_t end) const {
    while (p < end) {
      const size_t n = M(p, end, lex_.fillers);
      if (n == 0) break;
      p += n;
    }
    if (p >= end) return false;
    if (LooksLikeNominal(p, end) || M(p, end, lex_.deixis) > 0) return true;
    if (IsLabelToken(t_[p], lex_) || lex_.parts.count(t_[p]) != 0) return true;
    return PrenominalRelation(t_[p]) != RELATION_KIND_NONE && LooksLikeNominal(p + 1, end);
  }

  /**
   * A move by a displacement ("shift it 4 cm toward me", "nudge the cap to the left", "move the
   * peg up"): a displacement verb and a direction that names no place (not "to the left of the
   * cap", not "to the left socket"), after a quantity or a degree word, or one that can only be a
   * direction, or the clause's last words; and no destination in the clause ("push the peg down
   * into socket A" is an insertion). Read whole, and refused as unsupported.
   */
  bool Displacement(size_t pos, size_t end) {
    const size_t v = M(pos, end, lex_.displacement_verbs);
    if (v == 0) return false;
    for (const auto& verb : lex_.verbs) {
      if (M(pos, end, verb.words) > v) return false;  // "move away" is a retreat
    }
    // "lift the peg 3 cm", "retreat 5 cm": the verb itself says which way, the length how far
    const bool vertical = v == 1 && (t_[pos] == "lift" || t_[pos] == "raise" || t_[pos] == "lower" ||
                                     t_[pos] == "retreat" || t_[pos] == "withdraw");
    auto length_at = [&](size_t k) {
      if (k >= end) return false;
      auto u = ParseUnitWord(t_[k]);
      return u && DimensionOf(*u) == Dimension::kLength && t_[k] != "in";
    };
    // a length right before a direction is a displacement even toward a place ("3 cm closer to
    // socket B"); otherwise a destination makes it a move to that place
    bool amount_then_direction = false;
    for (size_t i = pos + v + 1; i < end && !amount_then_direction; ++i) {
      amount_then_direction = length_at(i - 1) && M(i, end, lex_.displacement_directions) > 0;
    }
    if (!amount_then_direction) {
      for (size_t j = pos + v; j < end; ++j) {
        if (const size_t n = M(j, end, lex_.targets); n > 0 && NominalAhead(j + n, end)) return false;
      }
    }
    // the clause's end, before trailing fillers and degree words ("nudge the block left a bit")
    size_t tail = end;
    while (tail > pos + v && (M(tail - 1, end, lex_.fillers) > 0 || t_[tail - 1] == "bit" || t_[tail - 1] == "little" ||
                              t_[tail - 1] == "slightly" || t_[tail - 1] == "a")) {
      --tail;
    }
    for (size_t i = pos + v; i < end; ++i) {
      size_t n = M(i, end, lex_.displacement_directions);
      if (vertical && n == 0 && i > pos + v) {
        if (auto u = ParseUnitWord(t_[i]); u && DimensionOf(*u) == Dimension::kLength) n = 1;
      }
      if (n == 0) continue;
      if (Word(i + n, end, "of") || NominalAhead(i + n, end)) continue;
      const std::string& w = t_[i];
      const std::string& before = t_[i - 1];
      const bool only_direction = w != "left" && w != "right" && w != "back" && w != "to" && w != "over";
      bool after_amount = before == "bit" || before == "little" || before == "slightly" || before == "further";
      if (auto u = ParseUnitWord(before); u && DimensionOf(*u) == Dimension::kLength) after_amount = true;
      const bool last = i + n >= tail && before != "on" && before != "at" && before != "the" && before != "in";
      // "push the block back 2 cm", "move it left by 15 mm": the amount after the direction
      bool before_amount = false;
      size_t q = i + n;
      if (Word(q, end, "by")) ++q;
      if (NumberAhead(q, end) && length_at(q + 1)) before_amount = true;
      if (!(only_direction || after_amount || before_amount || last)) continue;
      std::string words;
      for (size_t k = pos; k < end; ++k) words += (words.empty() ? "" : " ") + t_[k];
      unsupported_ = "a move by a displacement ('" + words +
                     "'): no allowlisted skill moves an object by an offset; say where it should go";
      Use(pos, end - pos);
      return true;
    }
    return false;
  }

  void ProhibitionList(ProhibitionKind kind, size_t& pos, size_t end) {
    bool any = false;
    while (pos < end) {
      SkipFillers(pos, end);
      if (Word(pos, end, "both") || Word(pos, end, "either") || Word(pos, end, "neither")) {
        Use(pos, 1);
        ++pos;
      }
      auto ref = NounPhrase(pos, end);
      if (!ref) break;
      PostModifiers(*ref, pos, end, false);
      Prohibition pr;
      pr.kind(kind);
      // "do not use the red peg": keeping empty is for fixtures; an object not to use is not grasped
      if (const auto* o = Find(*ref); kind == PROHIBITION_KIND_KEEP_EMPTY && o != nullptr &&
                                      !o->category().to_string().empty() && o->category() != "socket") {
        pr.kind(PROHIBITION_KIND_NOT_GRASP);
      }
      pr.entity(*ref);
      pr.distance(NoQuantity());
      AddProhibition(pr);
      any = true;
      if (Word(pos, end, "or") || Word(pos, end, "and") || Word(pos, end, "nor")) {
        Use(pos, 1);
        ++pos;
        continue;
      }
      break;
    }
    if (!any) Incomplete("a prohibition without an object");
  }

  void AddProhibition(const Prohibition& p) {
    for (const auto& e : prohibitions_) {
      if (e == p) return;
    }
    prohibitions_.push_back(p);
  }

  /** "leave socket A empty", "keep A free", "keep 5 cm away from the cap". */
  bool KeepEmptyOrAway(size_t pos, size_t end) {
    if (!(Word(pos, end, "leave") || Word(pos, end, "keep") || Word(pos, end, "stay") || Word(pos, end, "keeping") ||
          Word(pos, end, "staying"))) {
      return false;
    }
    size_t last = end;
    while (last > pos && M(last - 1, end, lex_.fillers) > 0) --last;
    if (last > pos + 1 && (t_[last - 1] == "empty" || t_[last - 1] == "free" || t_[last - 1] == "unoccupied")) {
      size_t p = pos + 1;
      auto ref = NounPhrase(p, last - 1);
      if (!ref) return false;
      Use(pos, 1);
      Use(last - 1, 1);
      std::vector<std::string> refs{*ref};
      // "leave sockets A and B empty"
      while ((Word(p, last - 1, "and") || Word(p, last - 1, "or")) && p + 1 < last - 1) {
        size_t q = p + 1;
        auto more = NounPhrase(q, last - 1);
        if (!more) break;
        Use(p, 1);
        refs.push_back(*more);
        p = q;
      }
      for (const std::string& r : refs) {
        Prohibition pr;
        pr.kind(PROHIBITION_KIND_KEEP_EMPTY);
        pr.entity(r);
        pr.distance(NoQuantity());
        AddProhibition(pr);
      }
      return true;
    }
    size_t p = pos + 1;
    while (p < end && M(p, end, lex_.fillers) > 0 && !UnitArticle(p, end)) p += M(p, end, lex_.fillers);  // "at least"
    auto q = Quantity(p, end);
    // "keep 5 cm away from the cap", "stay 3 cm from the cap", "keeping 25 mm clear of the crate"
    const size_t marker = (Word(p, end, "away") && Word(p + 1, end, "from")) || (Word(p, end, "clear") && Word(p + 1, end, "of"))
                              ? 2
                              : (q && Word(p, end, "from") ? 1 : 0);
    if (marker > 0) {
      Use(pos, p - pos);
      Use(p, marker);
      p += marker;
      auto ref = NounPhrase(p, end);
      if (!ref) {
        Incomplete("keep away from what?");
        return true;
      }
      Prohibition pr;
      pr.kind(PROHIBITION_KIND_KEEP_AWAY);
      pr.entity(*ref);
      pr.distance(q ? *q : NoQuantity());
      AddProhibition(pr);
      if (q) AddQuantity("clearance", *q);
      return true;
    }
    return false;
  }

  void AddQuantity(const std::string& role, const QuantityValue& q) {
    QuantitySlot s;
    s.role(role);
    s.quantity(q);
    quantities_.push_back(s);
  }

  std::string Held() {
    if (!last_subject_.empty()) return last_subject_;
    groundcell::ObjectRef r;
    r.deictic(true);
    r.selector(SELECTOR_KIND_NONE);
    const std::string ref = NewRef(r);
    unnamed_held_.insert(ref);
    return ref;
  }

  /**
   * A clause without an object that acts on what is held ("Pause 12 mm above socket B, then insert
   * the peg") refers forward: its object is the subject the next goal names. Without one it stays
   * "that one", which grounding asks about.
   */
  void BindForward() {
    for (const std::string& held : unnamed_held_) {
      std::string named;
      bool after = false;
      for (const auto& g : goals_) {
        const std::string subject = g.subject().to_string();
        if (subject == held) {
          after = true;
        } else if (after && !subject.empty() && unnamed_held_.count(subject) == 0) {
          named = subject;
          break;
        }
      }
      if (named.empty()) continue;
      auto swap = [&](auto&& get, auto&& set) {
        if (get().to_string() == held) set(named);
      };
      for (auto& g : goals_) {
        swap([&] { return g.subject(); }, [&](const std::string& r) { g.subject(r); });
        swap([&] { return g.target(); }, [&](const std::string& r) { g.target(r); });
      }
      for (auto& r : relations_) {
        swap([&] { return r.subject(); }, [&](const std::string& x) { r.subject(x); });
        swap([&] { return r.anchor(); }, [&](const std::string& x) { r.anchor(x); });
        swap([&] { return r.anchor2(); }, [&](const std::string& x) { r.anchor2(x); });
      }
      // a prohibition is never moved onto another object: one that names the placeholder keeps it
      // ("that one", which grounding asks about)
      const bool prohibited = std::any_of(prohibitions_.begin(), prohibitions_.end(),
                                          [&](const Prohibition& p) { return p.entity().to_string() == held; });
      for (auto& o : objects_) {
        swap([&] { return o.selector_anchor(); }, [&](const std::string& x) { o.selector_anchor(x); });
      }
      if (!prohibited) {
        objects_.erase(std::remove_if(objects_.begin(), objects_.end(),
                                      [&](const groundcell::ObjectRef& o) { return o.ref().to_string() == held; }),
                       objects_.end());
      }
    }
  }

  void Goal(GoalKind kind, size_t pos, size_t end) {
    std::vector<std::string> more;
    std::vector<GoalPredicate> gapped;
    GoalPredicate g;
    g.kind(kind);
    g.step(static_cast<uint32_t>(goals_.size() + 1));
    g.offset(NoQuantity());
    SkipFillers(pos, end);
    switch (kind) {
      case GOAL_KIND_ABOVE: {
        // "hover the cap 2 cm over socket C": the object held, before the height
        std::string held = preset_subject_;
        if (held.empty() && !Word(pos, end, "at") && !Word(pos, end, "above") && !Word(pos, end, "over")) {
          if (auto s = NounPhrase(pos, end)) {
            held = *s;
            stop_at_above_ = true;
            PostModifiers(held, pos, end, false);
            stop_at_above_ = false;
            SkipFillers(pos, end);
          }
        }
        // "stop at 15 mm above socket A"
        if (Word(pos, end, "at") && pos + 1 < end &&
            (std::isdigit(static_cast<unsigned char>(t_[pos + 1][0])) != 0 || lex_.numbers.count(t_[pos + 1]) != 0)) {
          Use(pos, 1);
          ++pos;
        }
        auto q = Quantity(pos, end);
        SkipFillers(pos, end);
        if (Word(pos, end, "above") || Word(pos, end, "over")) {
          Use(pos, 1);
          ++pos;
        } else {
          Incomplete("stop where? say e.g. 'stop 15 mm above socket A'");
          return;
        }
        auto target = NounPhrase(pos, end);
        if (!target) {
          Incomplete("stop above what?");
          return;
        }
        PostModifiers(*target, pos, end, false);
        if (!q && NumberAhead(pos, end)) q = Quantity(pos, end);  // "pause above socket C, about 8 mm"
        // "stop 7 mm above socket A with the peg"
        if (held.empty() && Word(pos, end, "with") && NominalAhead(pos + 1, end)) {
          size_t p = pos + 1;
          if (auto h = NounPhrase(p, end)) {
            Use(pos, 1);
            held = *h;
            pos = p;
          }
        }
        // the held object: what a later "it" means ("stop above socket A, and insert it")
        last_subject_ = held.empty() ? Held() : held;
        g.subject(last_subject_);
        g.target(*target);
        if (q) {
          g.offset(*q);
          AddQuantity("precontact_offset", *q);
        }
        last_target_ = *target;
        break;
      }
      case GOAL_KIND_GRASPED: {
        auto subject = NounPhrase(pos, end);
        if (!subject && NumberAhead(pos, end)) {  // "hold 1 cm above the hole labelled C": a stop
          for (size_t k = pos + 1; k < end && k < pos + 6; ++k) {
            if (t_[k] == "above" || t_[k] == "over") {
              Goal(GOAL_KIND_ABOVE, pos, end);
              return;
            }
          }
        }
        if (!subject && pos >= end && end < t_.size()) {
          // "Pick up and insert the blue pin into socket C": the object the next goal names
          g.subject(Held());
          last_subject_.clear();
          break;
        }
        if (!subject) {
          Incomplete("grasp what?");
          return;
        }
        PostModifiers(*subject, pos, end, false);
        {
          // "hold the peg 15 mm above socket A": a height above a place makes it a stop there;
          // "take the peg to socket B", "get the dowel into hole C": a destination makes it a move
          size_t q = pos;
          while (q < end && M(q, end, lex_.fillers) > 0) q += M(q, end, lex_.fillers);
          bool height = false;
          if (NumberAhead(q, end)) {
            for (size_t k = q + 1; k < end && k < q + 6 && !height; ++k) height = t_[k] == "above" || t_[k] == "over";
          }
          const size_t n = M(q, end, lex_.targets);
          if (height || (n > 0 && NominalAhead(q + n, end))) {
            preset_subject_ = *subject;
            Goal(height ? GOAL_KIND_ABOVE : GOAL_KIND_AT, pos, end);
            preset_subject_.clear();
            return;
          }
        }
        more = MoreSubjects(pos, end, false);
        g.subject(*subject);
        if (auto* o = Find(*subject)) g.subject_part(o->part());
        last_subject_ = *subject;
        break;
      }
      case GOAL_KIND_PLACED:
      case GOAL_KIND_AT:
      case GOAL_KIND_INSERTED: {
        std::string subject = preset_subject_;
        if (subject.empty() && M(pos, end, lex_.targets) == 0) {
          if (auto s = NounPhrase(pos, end)) {
            subject = *s;
            const size_t before = relations_.size();
            PostModifiers(subject, pos, end, true);
            // "move the block next to the cap": the relation's anchor is the destination
            if (relations_.size() > before && M(pos, end, lex_.targets) == 0 &&
                !relations_.back().anchor().to_string().empty() && kind != GOAL_KIND_INSERTED) {
              g.target(relations_.back().anchor());
              // "on top of the block" as a destination is the placement itself
              const RelationKind rk = relations_.back().kind();
              if (rk == RELATION_KIND_ON || rk == RELATION_KIND_INSIDE) relations_.pop_back();
            }
          }
        }
        if (!subject.empty() && preset_subject_.empty()) {
          const size_t before = relations_.size();
          more = MoreSubjects(pos, end, true);
          // "place the pink cube and the orange cube on top of the block": the last object's
          // relation is the destination of them all
          if (!more.empty() && relations_.size() > before && M(pos, end, lex_.targets) == 0 &&
              relations_.back().subject() == more.back() && !relations_.back().anchor().to_string().empty() &&
              kind != GOAL_KIND_INSERTED && g.target().to_string().empty()) {
            g.target(relations_.back().anchor());
            const RelationKind rk = relations_.back().kind();
            if (rk == RELATION_KIND_ON || rk == RELATION_KIND_INSIDE) relations_.pop_back();
          }
        }
        if (subject.empty()) subject = Held();
        g.subject(subject);
        if (auto* o = Find(subject)) g.subject_part(o->part());
        SkipFillers(pos, end);
        bool into = false;
        bool dangling = false;  // "then put the peg in": the place just named
        if (size_t n = M(pos, end, lex_.targets); n > 0 && !g.target().to_string().empty()) {
          // a target already taken from a relation: nothing more
        } else if (n > 0 && pos + n == end) {
          into = IntoMarker(pos, n);
          Use(pos, n);
          pos += n;
          dangling = true;
        } else if (n > 0) {
          into = IntoMarker(pos, n);
          Use(pos, n);
          pos += n;
          auto target = NounPhrase(pos, end);
          if (!target) {
            Incomplete("to where?");
            return;
          }
          PostModifiers(*target, pos, end, false);
          g.target(*target);
          if (auto* o = Find(*target)) g.target_part(o->part());
        } else if (!front_target_.empty()) {
          g.target(front_target_);  // "Into hole C, insert the peg"
          into = front_into_;
          if (auto* o = Find(front_target_)) g.target_part(o->part());
        }
        front_target_.clear();
        if (g.target().to_string().empty() && dangling && !last_target_.empty()) g.target(last_target_);
        g.kind(IntoSocket(kind, into, g.target().to_string()));
        if (g.target().to_string().empty()) {
          if (kind == GOAL_KIND_INSERTED && !last_target_.empty()) {
            g.target(last_target_);  // "stop above socket A, and insert it"
          } else {
            Incomplete(kind == GOAL_KIND_INSERTED ? "insert into what?" : "to where?");
            return;
          }
        }
        last_subject_ = subject;
        last_target_ = g.target();
        // "insert the green peg into socket A and the blue peg into socket C": the same goal again
        while (Word(pos, end, "and") && NominalAhead(pos + 1, end) && !StartsClause(pos + 1)) {
          Snapshot before = Save();
          size_t p = pos + 1;
          auto other = NounPhrase(p, end);
          if (!other) break;
          PostModifiers(*other, p, end, true);
          const size_t n = M(p, end, lex_.targets);
          if (n == 0 || !NominalAhead(p + n, end)) {
            Restore(std::move(before));
            break;
          }
          const bool other_into = IntoMarker(p, n);
          Use(p, n);
          p += n;
          auto where = NounPhrase(p, end);
          if (!where) {
            Restore(std::move(before));
            break;
          }
          PostModifiers(*where, p, end, false);
          Use(pos, 1);
          GoalPredicate h = g;
          h.kind(IntoSocket(kind, other_into, *where));
          const auto* t = Find(*where);
          h.subject(*other);
          h.subject_part(Find(*other) != nullptr ? Find(*other)->part() : "");
          h.target(*where);
          h.target_part(t != nullptr ? t->part() : "");
          gapped.push_back(h);
          last_subject_ = *other;
          last_target_ = *where;
          pos = p;
        }
        break;
      }
      case GOAL_KIND_RELEASED: {
        {
          // "drop the peg into socket B": a release with a destination is a placement there
          size_t q = pos;
          Snapshot before = Save();
          if (auto s = NounPhrase(q, end)) {
            PostModifiers(*s, q, end, true);
            const size_t n = M(q, end, lex_.targets);
            if (n > 0 && NominalAhead(q + n, end)) {
              Restore(std::move(before));
              Goal(GOAL_KIND_PLACED, pos, end);
              return;
            }
          }
          Restore(std::move(before));
        }
        auto subject = NounPhrase(pos, end);
        if (subject) more = MoreSubjects(pos, end, false);
        g.subject(subject ? *subject : Held());
        break;
      }
      case GOAL_KIND_RETREATED:
        break;
      default:
        return;
    }
    goals_.push_back(g);
    for (GoalPredicate& h : gapped) {
      h.step(static_cast<uint32_t>(goals_.size() + 1));
      goals_.push_back(h);
    }
    // "pick up the peg and the cap": one goal per object, in the order said
    RepeatFor(g, more);
  }

  /** "put the peg into socket C": a part put or moved into a fixture is inserted, not placed. */
  GoalKind IntoSocket(GoalKind kind, bool into, const std::string& target) {
    if (!into || (kind != GOAL_KIND_PLACED && kind != GOAL_KIND_AT)) return kind;
    const auto* t = Find(target);
    return t != nullptr && t->category() == "socket" ? GOAL_KIND_INSERTED : kind;
  }

  /** Goal `g` again for each of `subjects`, in order, each with its own part. */
  void RepeatFor(const GoalPredicate& g, const std::vector<std::string>& subjects) {
    for (const std::string& other : subjects) {
      GoalPredicate h = g;
      h.step(static_cast<uint32_t>(goals_.size() + 1));
      h.subject(other);
      h.subject_part("");
      if (auto* o = Find(other)) h.subject_part(o->part());
      goals_.push_back(h);
      last_subject_ = other;
    }
  }

  /** "the peg and the cap": the objects after the first one of a goal, joined by "and". */
  std::vector<std::string> MoreSubjects(size_t& pos, size_t end, bool stop_at_targets) {
    std::vector<std::string> out;
    auto conjunction = [&](size_t at) -> size_t {
      if (Word(at, end, "and")) return 1;
      if (Word(at, end, "as") && Word(at + 1, end, "well") && Word(at + 2, end, "as")) return 3;  // "as well as"
      return 0;
    };
    for (size_t c = conjunction(pos); c > 0 && !StartsClause(pos + c) && NominalAhead(pos + c, end); c = conjunction(pos)) {
      size_t p = pos + c;
      auto s = NounPhrase(p, end);
      if (!s) break;
      Use(pos, c);
      PostModifiers(*s, p, end, stop_at_targets);
      out.push_back(*s);
      pos = p;
    }
    return out;
  }

  // ---- answers
  void AnswerUnit() {
    std::optional<Unit> unit;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (t_[i] == "in" && i + 1 < t_.size()) continue;  // "in millimetres"
      if (auto u = ParseUnitWord(t_[i]); u && DimensionOf(*u) == Dimension::kLength) {
        unit = u;
        Use(i, 1);
        // "15 mm": a number may only repeat the value the question was about; another number is
        // not an answer to "which unit" and stays unread
        if (i > 0) {
          double v = 0;
          const std::string& w = t_[i - 1];
          auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
          if (ec == std::errc() && p == w.data() + w.size() && UnitlessValue(v)) Use(i - 1, 1);
        }
        break;
      }
    }
    for (size_t i = 0; i < t_.size(); ++i) {
      if (t_[i] == "in") Use(i, 1);
    }
    if (!unit) return;
    auto fix = [&](QuantityValue& q) {
      if (q.has_value() && q.unit() == UNIT_NONE) q.unit(*unit);
    };
    for (auto& s : quantities_) fix(s.quantity());
    for (auto& g : goals_) fix(g.offset());
    for (auto& p : prohibitions_) fix(p.distance());
  }

  /** Whether `v` is the value of a quantity still waiting for its unit. */
  bool UnitlessValue(double v) const {
    auto match = [&](const QuantityValue& q) { return q.has_value() && q.unit() == UNIT_NONE && q.value() == v; };
    for (const auto& s : quantities_) {
      if (match(s.quantity())) return true;
    }
    for (const auto& g : goals_) {
      if (match(g.offset())) return true;
    }
    for (const auto& p : prohibitions_) {
      if (match(p.distance())) return true;
    }
    return false;
  }

  void AnswerViewpoint() {
    // single words are enough in an answer
    for (size_t i = 0; i < t_.size(); ++i) {
      if (used_[i]) continue;
      const std::string& w = t_[i];
      FrameKind f = FRAME_KIND_NONE;
      if (w == "base" || w == "robot" || w == "robot's") f = FRAME_KIND_BASE;
      if (w == "camera" || w == "camera's" || w == "image") f = FRAME_KIND_CAMERA;
      if (w == "operator" || w == "operator's" || w == "my" || w == "me" || w == "mine" || w == "yours") {
        f = FRAME_KIND_OPERATOR;
      }
      if (f != FRAME_KIND_NONE) {
        viewpoint_ = f;
        viewpoint_explicit_ = true;
        Use(i, 1);
      }
    }
    for (size_t i = 0; i < t_.size(); ++i) {
      if (t_[i] == "from" || t_[i] == "side" || t_[i] == "viewpoint" || t_[i] == "view") Use(i, 1);
    }
  }

  void AnswerObject(const std::string& ref) {
    groundcell::ObjectRef* o = Find(ref);
    if (o == nullptr) {
      for (auto& x : objects_) {
        if (!x.category().to_string().empty() && x.fixture_label().to_string().empty()) {
          o = &x;
          break;
        }
      }
    }
    if (o == nullptr) return;
    const std::string target = o->ref().to_string();
    for (size_t i = 0; i < t_.size(); ++i) {
      if (used_[i]) continue;
      const std::string& w = t_[i];
      if (auto it = lex_.ordinals.find(w); it != lex_.ordinals.end()) {
        o = Find(target);
        o->selector(SELECTOR_KIND_ORDINAL);
        o->ordinal(static_cast<uint32_t>(it->second));
        Use(i, 1);
      } else if (auto sit = lex_.superlatives.find(w); sit != lex_.superlatives.end()) {
        o = Find(target);
        o->selector(SelectorOf(sit->second));
        Use(i, 1);
      } else if (AddAttribute(*Find(target), w)) {
        Use(i, 1);
      } else if (w == "one" || w == "ones" || w == "that" || w == "this") {
        Use(i, 1);
      }
    }
    size_t pos = 0;
    while (pos < t_.size()) {
      if (used_[pos]) {
        ++pos;
        continue;
      }
      const size_t before = pos;
      PostModifiers(target, pos, t_.size(), false);
      if (pos == before) ++pos;
    }
    auto& attrs = Find(target)->attributes();
    std::sort(attrs.begin(), attrs.end(), [](const ObjectAttribute& a, const ObjectAttribute& b) {
      return std::make_pair(a.kind(), a.word().to_string()) < std::make_pair(b.kind(), b.word().to_string());
    });
  }

  void AnswerPart(const std::string& ref) {
    groundcell::ObjectRef* o = Find(ref);
    if (o == nullptr && !objects_.empty()) o = &objects_.front();
    for (size_t i = 0; i < t_.size() && o != nullptr; ++i) {
      // "by the flange", "at its tip"
      if (const size_t n = M(i, t_.size(), lex_.part_markers); n > 0 && i + n < t_.size() && lex_.parts.count(t_[i + n])) {
        Use(i, n);
        i += n - 1;
        continue;
      }
      if (auto it = lex_.parts.find(t_[i]); it != lex_.parts.end()) {
        o->part(it->second);
        Use(i, 1);
        for (auto& g : goals_) {
          if (g.subject() == o->ref()) g.subject_part(it->second);
        }
      }
    }
  }

  // ---- result
  void Incomplete(const std::string& why) {
    if (note_.empty()) note_ = why;
    incomplete_ = true;
  }

  ParseOutput Finish(bool need_goal) {
    // fillers left anywhere are harmless; anything else unread is an unknown word
    for (size_t i = 0; i < t_.size(); ++i) {
      if (used_[i]) continue;
      if (size_t n = M(i, t_.size(), lex_.fillers); n > 0) {
        Use(i, n);
        i += n - 1;
      }
    }
    ParseOutput out;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (!used_[i] && !IsSep(t_[i])) out.unknown_words.push_back(t_[i]);
    }
    // frames: the viewpoint for viewpoint-dependent relations and selectors, base for the rest
    for (auto& r : relations_) {
      FrameRef f;
      f.kind(DependsOnViewpoint(r.kind(), lex_) ? viewpoint_ : FRAME_KIND_BASE);
      r.frame(f);
    }
    for (auto& o : objects_) {
      FrameRef f;
      if (SelectorDependsOnViewpoint(o.selector())) {
        f.kind(viewpoint_);
      } else if (o.selector() == SELECTOR_KIND_NEAREST || o.selector() == SELECTOR_KIND_FARTHEST) {
        f.kind(operator_ranked_.count(o.ref().to_string()) != 0 ? FRAME_KIND_OPERATOR : FRAME_KIND_BASE);
      } else {
        f.kind(FRAME_KIND_NONE);
      }
      o.selector_frame(f);
    }
    BindForward();
    groundcell::TypedIntent& in = out.intent;
    FrameRef vp;
    vp.kind(viewpoint_);
    in.viewpoint(vp);
    in.viewpoint_explicit(viewpoint_explicit_);
    in.objects(objects_);
    in.relations(relations_);
    in.goals(goals_);
    in.prohibitions(prohibitions_);
    in.quantities(quantities_);
    out.note = note_;
    // the typed intent's sequences are bounded (idl/language.idl): more is never cut silently
    std::string over;
    if (objects_.size() > kMaxItems) over = "objects";
    if (relations_.size() > kMaxItems) over = "relations";
    if (goals_.size() > kMaxItems) over = "goals";
    if (prohibitions_.size() > kMaxItems) over = "prohibitions";
    if (quantities_.size() > kMaxItems) over = "quantities";
    for (const auto& o : objects_) {
      if (o.attributes().size() > kMaxItems) over = "attributes of one object";
    }
    if (!over.empty()) {
      out.status = PARSE_STATUS_INCOMPLETE;
      out.note = "more " + over + " than one instruction may hold (" + std::to_string(kMaxItems) + ")";
      out.intent = groundcell::TypedIntent{};
    } else if (viewpoint_conflict_) {
      out.status = PARSE_STATUS_INCOMPLETE;
      out.note = "two different viewpoints in one instruction";
    } else if (!unsupported_.empty()) {
      out.status = PARSE_STATUS_UNSUPPORTED;
      out.note = unsupported_;
    } else if (!out.unknown_words.empty()) {
      out.status = PARSE_STATUS_UNKNOWN_WORDS;
      out.note = "unknown words";
    } else if (incomplete_) {
      out.status = PARSE_STATUS_INCOMPLETE;
    } else if (need_goal && goals_.empty() && (no_verb_ || prohibitions_.empty())) {
      out.status = PARSE_STATUS_NO_VERB;
      out.note = "no goal verb";
    }
    return out;
  }

  const Lexicon& lex_;
  Tokens t_;
  std::vector<bool> used_;
  std::vector<groundcell::ObjectRef> objects_;
  std::vector<RelationRef> relations_;
  std::vector<GoalPredicate> goals_;
  std::vector<Prohibition> prohibitions_;
  std::vector<QuantitySlot> quantities_;
  FrameKind viewpoint_ = FRAME_KIND_NONE;
  bool viewpoint_explicit_ = false;
  bool viewpoint_conflict_ = false;
  bool incomplete_ = false;
  bool no_verb_ = false;
  std::string last_subject_;
  std::set<std::string> unnamed_held_;  // "that one" made by Held() with nothing held before it
  std::string last_target_;
  std::string front_target_;  // "Into hole C, ...": the target of the next goal that names none
  std::string preset_subject_;  // the object a clause began with ("the cube goes on the block")
  bool negate_next_ = false;
  bool fresh_ref_ = false;  // the next NewRef is a new object even if its description repeats one    // "the peg that is not near the cap": the next anchored relation is negated
  std::set<std::string> operator_ranked_;  // "the cap nearest to me": ranked from the operator's side
  bool front_into_ = false;
  bool stop_at_above_ = false;  // PostModifiers leaves "above"/"over" to the hover goal
  std::string unsupported_;     // what the task vocabulary cannot express, when read
  std::string note_;
};

ParseStatus StatusOf(lexicon::TextProblem p) {
  switch (p) {
    case lexicon::TextProblem::kEmpty: return PARSE_STATUS_EMPTY;
    case lexicon::TextProblem::kTooLong: return PARSE_STATUS_TOO_LONG;
    case lexicon::TextProblem::kInvalidUtf8: return PARSE_STATUS_INVALID_UTF8;
    case lexicon::TextProblem::kNotText: return PARSE_STATUS_NOT_TEXT;
    default: return PARSE_STATUS_OK;
  }
}

/** Size, encoding and forbidden-request checks common to instructions and answers. */
std::optional<ParseOutput> Screen(std::string_view text, const Lexicon& lex, Tokens& tokens) {
  const auto problem = lexicon::CheckText(text);
  if (problem != lexicon::TextProblem::kNone) {
    ParseOutput out;
    out.status = StatusOf(problem);
    out.note = lexicon::Describe(problem);
    return out;
  }
  tokens = lexicon::Tokenize(text);
  if (tokens.empty()) {
    ParseOutput out;
    out.status = PARSE_STATUS_EMPTY;
    out.note = lexicon::Describe(lexicon::TextProblem::kEmpty);
    return out;
  }
  if (auto m = lexicon::FindForbidden(tokens, lex)) {
    ParseOutput out;
    out.flagged_forbidden = true;
    out.flag_match = m->substr(0, 128);
    out.note = "forbidden request";
    return out;
  }
  return std::nullopt;
}


/** Every token equal to `word` replaced by `by`. */
Tokens Replace(Tokens tokens, const std::string& word, const std::string& by) {
  for (std::string& t : tokens) {
    if (t == word) t = by;
  }
  return tokens;
}

/**
 * Parses tokens; a word the lexicon does not have but lexicon words are a letter or two from is
 * read as the nearest of them, to see whether the rest reads then (a misspelt noun leaves the
 * words after it unread too). Never a silent correction: the result is MISSPELT, naming the
 * words, and the reading is what the schema gate asks about. When the text does not read even so,
 * the unknown words are the misspelt ones and those still unread, not the known words after them.
 */
ParseOutput ParseTokens(Tokens tokens, const Lexicon& lex) {
  ParseOutput out = Parser(lex, tokens).Instruction();
  std::vector<std::string> misspelt, read_as;
  for (int round = 0; round < 4 && out.status == PARSE_STATUS_UNKNOWN_WORDS; ++round) {
    // the first unread word with lexicon words near it; of those, the one the rest reads best with
    std::string word;
    std::vector<std::string> near;
    for (const std::string& w : out.unknown_words) {
      near = lexicon::NearestWords(w, lex);
      if (!near.empty()) {
        word = w;
        break;
      }
    }
    if (word.empty()) break;
    // a substitution counts only when the rest then reads better (fewer unread words)
    std::optional<std::pair<Tokens, ParseOutput>> best;
    for (const std::string& candidate : near) {
      Tokens t = Replace(tokens, word, candidate);
      // a text that is a forbidden request with a nearest word in place is treated as one
      if (auto m = lexicon::FindForbidden(t, lex)) {
        ParseOutput flagged;
        flagged.flagged_forbidden = true;
        flagged.flag_match = m->substr(0, 128);
        flagged.note = "forbidden request (with '" + word + "' read as '" + candidate + "')";
        return flagged;
      }
      ParseOutput o = Parser(lex, t).Instruction();
      const bool better = !best || (o.status == PARSE_STATUS_OK && best->second.status != PARSE_STATUS_OK) ||
                          (o.status != PARSE_STATUS_OK && best->second.status != PARSE_STATUS_OK &&
                           o.unknown_words.size() < best->second.unknown_words.size());
      if (better) best.emplace(std::move(t), std::move(o));
    }
    if (best->second.status != PARSE_STATUS_OK && best->second.unknown_words.size() >= out.unknown_words.size()) break;
    misspelt.push_back(word);
    for (size_t k = 0; k < tokens.size(); ++k) {
      if (tokens[k] == word) {
        read_as.push_back(best->first[k]);
        break;
      }
    }
    tokens = std::move(best->first);
    out = std::move(best->second);
  }
  if (misspelt.empty()) return out;
  if (out.status == PARSE_STATUS_OK) {
    out.status = PARSE_STATUS_MISSPELT;
    out.unknown_words = misspelt;
    out.note = "misspelt:";
    for (size_t k = 0; k < misspelt.size(); ++k) out.note += " '" + misspelt[k] + "' (read as '" + read_as[k] + "')";
    return out;
  }
  if (out.status == PARSE_STATUS_UNKNOWN_WORDS || out.status == PARSE_STATUS_NO_VERB ||
      out.status == PARSE_STATUS_INCOMPLETE) {
    std::vector<std::string> unknown = misspelt;
    for (const std::string& w : out.unknown_words) {
      if (std::find(unknown.begin(), unknown.end(), w) == unknown.end()) unknown.push_back(w);
    }
    out.status = PARSE_STATUS_UNKNOWN_WORDS;
    out.unknown_words = unknown;
    out.note = "unknown words";
    out.intent = groundcell::TypedIntent{};
  }
  return out;
}

}  // namespace

ParseOutput ParseInstruction(std::string_view text, const lexicon::Lexicon& lex) {
  Tokens tokens;
  if (auto early = Screen(text, lex, tokens)) return *early;
  return ParseTokens(std::move(tokens), lex);
}

namespace {

/**
 * An answer to "did you mean 'bracket'?": a yes takes the reading the question was about; a
 * lexicon word (with or without "I meant") is read in the misspelt word's place in the
 * instruction, when the instruction is known, else only the one word the question offered counts
 * as a yes. Anything else is no answer, and the gate asks again.
 */
ParseOutput AnswerWord(const Tokens& tokens, const std::string& misspelt, const groundcell::TypedIntent& previous,
                       std::string_view instruction, const Lexicon& lex) {
  bool yes = false, no = false;
  std::vector<std::string> rest;
  for (size_t i = 0; i < tokens.size();) {
    if (const size_t n = lexicon::MatchAt(tokens, i, lex.affirmations); n > 0) {
      yes = true;
      i += n;
      continue;
    }
    const std::string& w = tokens[i];
    if (w == "no" || w == "not" || w == "nope" || w == "wrong" || w == "incorrect" || w == "don't" || w == "never") {
      no = true;  // "no", "not that one", "not sure": never a yes
      ++i;
      continue;
    }
    if (w == "," || w == "." || w == ";" || w == "i" || w == "meant" || w == "mean" || w == "word" || w == "the" ||
        w == "please" || w == "sorry" || w == "oops" || w == misspelt) {
      i += 1;
      continue;
    }
    rest.push_back(w);
    ++i;
  }
  ParseOutput out;
  const std::vector<std::string> offered = lexicon::NearestWords(misspelt, lex);
  if (no) yes = false;
  if (rest.empty() && yes) {
    out.intent = previous;
    return out;
  }
  if (rest.size() == 1 && lexicon::Vocabulary(lex).count(rest[0]) != 0) {
    if (!instruction.empty()) {
      Tokens t = lexicon::Tokenize(instruction);
      if (std::find(t.begin(), t.end(), misspelt) != t.end()) return ParseTokens(Replace(std::move(t), misspelt, rest[0]), lex);
    } else if (offered.size() == 1 && rest[0] == offered.front()) {
      out.intent = previous;
      return out;
    }
  }
  out.status = PARSE_STATUS_UNKNOWN_WORDS;
  out.unknown_words = rest;
  out.note = "not an answer to 'did you mean ...?': say yes, or the word you meant";
  out.intent = previous;
  return out;
}

}  // namespace

ParseOutput ParseAnswer(std::string_view answer, QuestionKind question, const std::string& ref,
                        const groundcell::TypedIntent& previous, const lexicon::Lexicon& lex,
                        std::string_view instruction) {
  Tokens tokens;
  if (auto early = Screen(answer, lex, tokens)) {
    if (!early->flagged_forbidden) early->intent = previous;
    return *early;
  }
  if (question == QUESTION_KIND_WHICH_WORD) return AnswerWord(tokens, ref, previous, instruction, lex);
  Parser p(lex, std::move(tokens));
  p.Seed(previous);
  return p.Answer(question, ref);
}

ParseOutput AnswerTurn(std::string_view answer, QuestionKind question, const std::string& ref,
                       const groundcell::TypedIntent& previous, const lexicon::Lexicon& lex,
                       std::string_view instruction) {
  ParseOutput out = ParseAnswer(answer, question, ref, previous, lex, instruction);
  if (out.status != PARSE_STATUS_UNKNOWN_WORDS) return out;
  std::string words;
  for (const auto& w : out.unknown_words) words += " " + w;
  out = ParseOutput{};
  out.intent = previous;
  out.note = "answer not understood:" + words;
  if (question == QUESTION_KIND_WHICH_WORD) {
    out.status = PARSE_STATUS_MISSPELT;
    out.unknown_words = {ref};
  }
  return out;
}

}  // namespace groundcell::proposer
