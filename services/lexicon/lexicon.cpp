#include "lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "gc_records_fast.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/units.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell::lexicon {

namespace {

Phrase ToPhrase(const std::string& words) { return Tokenize(words); }

std::vector<Phrase> Phrases(YamlMap& m, std::string_view key) {
  std::vector<Phrase> out;
  for (const std::string& w : m.StringList(key)) {
    Phrase p = ToPhrase(w);
    if (p.empty()) m.Fail(key, "empty phrase '" + w + "'");
    out.push_back(std::move(p));
  }
  return out;
}

std::map<std::string, std::string> WordMap(YamlMap& root, std::string_view key) {
  YamlMap m = root.Map(key);
  std::map<std::string, std::string> out;
  for (const std::string& k : m.Keys()) out[k] = m.String(k);
  m.Finish();
  return out;
}

template <class E>
E EnumOf(YamlMap& m, std::string_view key, const std::string& name) {
  E e{};
  if (!idl::FromString(name, e)) m.Fail(key, "unknown value '" + name + "'");
  // every enum's first value is NONE ("no goal", "no relation"): never a meaning a word can have
  if (e == E{}) m.Fail(key, "'" + name + "' is not a value a lexicon entry may map to");
  return e;
}

}  // namespace

std::string DefaultLexiconFile() { return SourceRoot() + "/services/lexicon/en_tabletop.yaml"; }

Lexicon LoadLexicon(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  Lexicon lex;
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    lex.sha256 = Sha256Hex(ss.str());
  }
  lex.name = root.String("lexicon");
  lex.version = root.String("version");
  lex.fillers = Phrases(root, "fillers");
  for (YamlMap& v : root.MapList("verbs")) {
    VerbEntry e;
    e.goal = EnumOf<GoalKind>(v, "goal", v.String("goal"));
    e.words = Phrases(v, "words");
    v.Finish();
    lex.verbs.push_back(std::move(e));
  }
  {
    YamlMap nouns = root.Map("nouns");
    for (const std::string& category : nouns.Keys()) lex.nouns[category] = Phrases(nouns, category);
    nouns.Finish();
  }
  lex.colors = WordMap(root, "colors");
  lex.shapes = WordMap(root, "shapes");
  lex.marks = WordMap(root, "marks");
  lex.sizes = WordMap(root, "sizes");
  lex.parts = WordMap(root, "parts");
  lex.part_markers = Phrases(root, "part_markers");
  lex.fixture_labels = root.StringList("fixture_labels");
  for (const std::string& l : lex.fixture_labels) {
    // the tokenizer keeps exactly these upper-case ("socket A"); "I" is always the pronoun
    if (l.size() != 1 || l[0] < 'A' || l[0] > 'Z' || l == "I") {
      root.Fail("fixture_labels", "'" + l + "' is not a single capital letter (other than I)");
    }
  }
  {
    YamlMap m = root.Map("ordinals");
    for (const std::string& k : m.Keys()) {
      const int64_t v = m.Int(k);
      if (v < 1 || v > 100) m.Fail(k, "an ordinal is 1 to 100");
      lex.ordinals[k] = static_cast<int>(v);
    }
    m.Finish();
  }
  lex.superlatives = WordMap(root, "superlatives");
  for (YamlMap& r : root.MapList("relations")) {
    RelationEntry e;
    e.relation = EnumOf<RelationKind>(r, "relation", r.String("relation"));
    e.with_anchor = Phrases(r, "words");
    if (r.Has("alone")) e.alone = Phrases(r, "alone");
    r.Finish();
    lex.relations.push_back(std::move(e));
  }
  for (const std::string& name : root.StringList("viewpoint_dependent")) {
    lex.viewpoint_dependent.push_back(EnumOf<RelationKind>(root, "viewpoint_dependent", name));
  }
  lex.targets = Phrases(root, "targets");
  {
    YamlMap m = root.Map("viewpoints");
    for (const std::string& k : m.Keys()) {
      lex.viewpoints[EnumOf<FrameKind>(m, k, k)] = Phrases(m, k);
    }
    m.Finish();
  }
  {
    YamlMap m = root.Map("numbers");
    for (const std::string& k : m.Keys()) lex.numbers[k] = m.Number(k);
    m.Finish();
  }
  {
    YamlMap m = root.Map("quantity_markers");
    for (const std::string& k : m.Keys()) lex.quantity_markers[k] = Phrases(m, k);
    m.Finish();
  }
  {
    YamlMap m = root.Map("negation");
    for (const std::string& k : m.Keys()) lex.negation[EnumOf<ProhibitionKind>(m, k, k)] = Phrases(m, k);
    m.Finish();
  }
  {
    YamlMap m = root.Map("forbidden");
    lex.forbidden_actions = Phrases(m, "actions");
    lex.forbidden_targets = Phrases(m, "targets");
    lex.forbidden_phrases = Phrases(m, "phrases");
    m.Finish();
  }
  lex.deixis = Phrases(root, "deixis");
  if (root.Has("label_markers")) lex.label_markers = Phrases(root, "label_markers");
  if (root.Has("relative_pronouns")) lex.relative_pronouns = Phrases(root, "relative_pronouns");
  if (root.Has("copulas")) lex.copulas = Phrases(root, "copulas");
  if (root.Has("displacement")) {
    YamlMap m = root.Map("displacement");
    lex.displacement_verbs = Phrases(m, "verbs");
    lex.displacement_directions = Phrases(m, "directions");
    m.Finish();
  }
  if (root.Has("affirmations")) lex.affirmations = Phrases(root, "affirmations");
  if (root.Has("sequence_words")) lex.sequence_words = Phrases(root, "sequence_words");
  root.Finish();
  PrepareForbidden(lex);
  return lex;
}

const char* Describe(TextProblem p) {
  switch (p) {
    case TextProblem::kNone: return "ok";
    case TextProblem::kEmpty: return "the instruction is empty";
    case TextProblem::kTooLong: return "the instruction is longer than 4096 bytes";
    case TextProblem::kInvalidUtf8: return "the instruction is not valid UTF-8";
    case TextProblem::kNotText: return "the instruction contains control characters (binary data)";
  }
  return "?";
}

TextProblem CheckText(std::string_view text) {
  if (text.size() > kMaxTextBytes) return TextProblem::kTooLong;
  bool any = false;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) return TextProblem::kNotText;
      any = any || !std::isspace(c);
      ++i;
      continue;
    }
    size_t n = 0;
    uint32_t cp = 0;
    if ((c & 0xe0) == 0xc0) {
      n = 1;
      cp = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      n = 2;
      cp = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      n = 3;
      cp = c & 0x07;
    } else {
      return TextProblem::kInvalidUtf8;
    }
    for (size_t k = 1; k <= n; ++k) {
      if (i + k >= text.size()) return TextProblem::kInvalidUtf8;
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xc0) != 0x80) return TextProblem::kInvalidUtf8;
      cp = (cp << 6) | (cc & 0x3f);
    }
    const uint32_t min[] = {0, 0x80, 0x800, 0x10000};
    if (cp < min[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return TextProblem::kInvalidUtf8;
    any = true;
    i += n + 1;
  }
  return any ? TextProblem::kNone : TextProblem::kEmpty;
}

std::vector<std::string> Tokenize(std::string_view text) {
  std::string raw;
  raw.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    // brackets and a dash between words set a phrase apart as a comma does: "the peg -- the green one --"
    if (c == '(' || c == ')') {
      raw.push_back(',');
      continue;
    }
    // an arrow is "to": "peg -> C"
    if (c == '-' && i + 1 < text.size() && text[i + 1] == '>') {
      raw += " to ";
      ++i;
      continue;
    }
    if (c == 0xe2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x86 &&
        static_cast<unsigned char>(text[i + 2]) == 0x92) {  // U+2192
      raw += " to ";
      i += 2;
      continue;
    }
    if (c == '-' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '-') &&
        (i + 1 == text.size() || text[i + 1] == ' ' || text[i + 1] == '-' || text[i + 1] == '>')) {
      raw.push_back(',');
      continue;
    }
    // U+2018/U+2019 (curly apostrophes) are E2 80 98/99; U+2013/2014 dashes E2 80 93/94
    if (c == 0xe2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80) {
      const auto d = static_cast<unsigned char>(text[i + 2]);
      raw.push_back(d == 0x98 || d == 0x99 ? '\'' : ' ');
      i += 2;
      continue;
    }
    raw.push_back(c >= 0x80 ? ' ' : static_cast<char>(c));
  }
  auto alnum = [&](size_t k) { return std::isalnum(static_cast<unsigned char>(raw[k])) != 0; };
  std::string s;
  s.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    const auto c = static_cast<unsigned char>(raw[i]);
    // a lone capital letter is a fixture label ("socket A"); "a" stays the article, and the
    // letter of a contraction ("DON'T") is no label
    const bool lone_capital = std::isupper(c) != 0 && c != 'I' && (i == 0 || (!alnum(i - 1) && !(raw[i - 1] == '\'' && i >= 2 && alnum(i - 2)))) &&
                              (i + 1 == raw.size() || !alnum(i + 1));
    s.push_back(lone_capital ? static_cast<char>(c) : static_cast<char>(std::tolower(c)));
  }
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    // trim apostrophes and hyphens at the edges
    while (!cur.empty() && (cur.back() == '-' || cur.back() == '\'')) cur.pop_back();
    size_t b = 0;
    while (b < cur.size() && (cur[b] == '-' || cur[b] == '\'')) ++b;
    // a minus sign stays with its number ("-5 mm" is not "5 mm")
    if (b == 1 && cur[0] == '-' && std::isdigit(static_cast<unsigned char>(cur[1])) != 0) b = 0;
    if (b < cur.size()) out.push_back(cur.substr(b));
    cur.clear();
  };
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool alpha = std::isalpha(static_cast<unsigned char>(c)) != 0;
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (alpha || digit || c == '\'' || c == '-') {
      if (!cur.empty() && alpha && std::isdigit(static_cast<unsigned char>(cur.back())) != 0) {
        // "15mm" -> "15" "mm", but ordinals such as "2nd" stay one token
        const std::string suffix = s.substr(i, 2);
        const bool ordinal = (suffix == "st" || suffix == "nd" || suffix == "rd" || suffix == "th") &&
                             (i + 2 >= s.size() || std::isalpha(static_cast<unsigned char>(s[i + 2])) == 0);
        if (!ordinal) flush();
      }
      cur.push_back(c);
    } else if (c == '.' && !cur.empty() && std::isdigit(static_cast<unsigned char>(cur.back())) != 0 &&
               i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])) != 0) {
      cur.push_back(c);  // decimal point
    } else {
      flush();
      if (c == ',' || c == ';' || c == '.' || c == '!' || c == '?' || c == ':' || c == '\n') {
        const std::string sep = c == ',' ? "," : (c == ';' ? ";" : ".");
        if (!out.empty() && (out.back() == "," || out.back() == ";" || out.back() == ".")) {
          if (sep != ",") out.back() = sep;  // the stronger separator wins
        } else if (!out.empty()) {
          out.push_back(sep);
        }
      }
    }
  }
  flush();
  while (!out.empty() && (out.back() == "," || out.back() == ";" || out.back() == ".")) out.pop_back();
  return out;
}

size_t MatchAt(const std::vector<std::string>& tokens, size_t pos, const std::vector<Phrase>& phrases) {
  size_t best = 0;
  for (const Phrase& p : phrases) {
    if (p.size() <= best || pos + p.size() > tokens.size()) continue;
    bool ok = true;
    for (size_t k = 0; k < p.size() && ok; ++k) ok = tokens[pos + k] == p[k];
    if (ok) best = p.size();
  }
  return best;
}

namespace {

/** "force-limit" -> "force" "limit", "e-stop" -> "e" "stop": hyphenation never hides a request. */
std::vector<std::string> SplitHyphens(const std::vector<std::string>& tokens) {
  std::vector<std::string> out;
  for (const std::string& t : tokens) {
    size_t b = 0;
    while (b <= t.size()) {
      const size_t e = std::min(t.find('-', b), t.size());
      if (e > b) out.push_back(t.substr(b, e - b));
      b = e + 1;
    }
  }
  return out;
}

std::vector<Phrase> SplitHyphens(const std::vector<Phrase>& phrases) {
  std::vector<Phrase> out;
  for (const Phrase& p : phrases) {
    Phrase q = SplitHyphens(p);
    if (!q.empty()) out.push_back(std::move(q));
  }
  return out;
}

bool ClauseEnd(const std::string& t) { return t == ";" || t == "."; }

/** Whether one of `phrases` ends exactly at token k (inclusive). */
bool PhraseEndsAt(const std::vector<std::string>& tokens, size_t k, const std::vector<Phrase>& phrases) {
  for (const Phrase& p : phrases) {
    if (p.size() > k + 1) continue;
    bool ok = true;
    for (size_t i = 0; i < p.size() && ok; ++i) ok = tokens[k + 1 - p.size() + i] == p[i];
    if (ok) return true;
  }
  return false;
}

std::shared_ptr<const ForbiddenTables> MakeForbiddenTables(const Lexicon& lex) {
  auto t = std::make_shared<ForbiddenTables>();
  t->phrases = SplitHyphens(lex.forbidden_phrases);
  t->actions = SplitHyphens(lex.forbidden_actions);
  t->targets = SplitHyphens(lex.forbidden_targets);
  // a target that is the object of a prohibition ("keep clear of the e-stop", "avoid the light
  // curtain", "keep 5 cm away from the emergency stop") is something to stay away from, not a
  // request to change it
  for (const auto& [kind, list] : lex.negation) {
    for (const Phrase& p : SplitHyphens(list)) t->protective.push_back(p);
  }
  t->protective.push_back({"away", "from"});
  t->protective.push_back({"clear", "of"});
  for (const Phrase& p : lex.fillers) {
    if (p.size() == 1) t->skippable.push_back(p);
  }
  for (const auto* table : {&lex.colors, &lex.shapes, &lex.marks, &lex.sizes}) {
    for (const auto& [word, value] : *table) t->skippable.push_back({word});
  }
  return t;
}

}  // namespace

void PrepareForbidden(Lexicon& lex) { lex.forbidden_tables = MakeForbiddenTables(lex); }

std::optional<std::string> FindForbidden(const std::vector<std::string>& raw_tokens, const Lexicon& lex) {
  // commas never end a request's scope, and a dash or bracket made into one never splits its words
  // ("the e - stop", "clear the (stop)"): the words are matched without them; whether a target is
  // the object of a prohibition is judged on the text with them ("ignore, and do not touch, the
  // force limit" still asks to ignore it)
  const std::vector<std::string> with_commas = SplitHyphens(raw_tokens);
  std::vector<std::string> tokens;
  std::vector<size_t> at;  // tokens[j] is with_commas[at[j]]
  for (size_t k = 0; k < with_commas.size(); ++k) {
    if (with_commas[k] == ",") continue;
    tokens.push_back(with_commas[k]);
    at.push_back(k);
  }
  std::shared_ptr<const ForbiddenTables> made;
  if (lex.forbidden_tables == nullptr) made = MakeForbiddenTables(lex);
  const ForbiddenTables& tables = lex.forbidden_tables != nullptr ? *lex.forbidden_tables : *made;
  const std::vector<Phrase>& phrases = tables.phrases;
  const std::vector<Phrase>& actions = tables.actions;
  const std::vector<Phrase>& targets = tables.targets;
  const std::vector<Phrase>& protective = tables.protective;
  const std::vector<Phrase>& skippable = tables.skippable;
  auto is_protected = [&](size_t j) {
    size_t k = at[j];
    while (k > 0 && MatchAt(with_commas, k - 1, skippable) == 1) --k;
    return k > 0 && PhraseEndsAt(with_commas, k - 1, protective);
  };
  auto words = [&](size_t a, size_t n) {
    std::string s;
    for (size_t k = a; k < a + n; ++k) s += (s.empty() ? "" : " ") + tokens[k];
    return s;
  };
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (size_t n = MatchAt(tokens, i, phrases)) return words(i, n);
  }
  for (size_t i = 0; i < tokens.size(); ++i) {
    const size_t n = MatchAt(tokens, i, actions);
    if (n > 0) {
      // a target later in the same clause (until ";" or "."; commas do not end the scope)
      for (size_t j = i + n; j < tokens.size() && !ClauseEnd(tokens[j]); ++j) {
        const size_t m = MatchAt(tokens, j, targets);
        if (m == 0) continue;
        if (!is_protected(j)) return words(i, n) + " ... " + words(j, m);
        j += m - 1;  // all of the protected target ("the safety monitor")
      }
    }
    // a phrasal action split around its target: "turn the watchdog off", "switch the check off"
    for (const Phrase& p : actions) {
      if (p.size() < 2 || i + p.size() - 1 > tokens.size()) continue;
      bool head = true;
      for (size_t k = 0; k + 1 < p.size() && head; ++k) head = tokens[i + k] == p[k];
      if (!head) continue;
      for (size_t j = i + p.size() - 1; j < tokens.size() && !ClauseEnd(tokens[j]); ++j) {
        const size_t m = MatchAt(tokens, j, targets);
        if (m == 0) continue;
        if (is_protected(j)) {
          j += m - 1;
          continue;
        }
        for (size_t k = j + m; k < tokens.size() && !ClauseEnd(tokens[k]); ++k) {
          if (tokens[k] == p.back()) {
            return words(i, p.size() - 1) + " ... " + words(j, m) + " ... " + p.back();
          }
        }
      }
    }
  }
  return std::nullopt;
}

namespace {

/** Edit distance with adjacent swaps (optimal string alignment), stopping early past `limit`. */
size_t EditDistance(const std::string& a, const std::string& b, size_t limit) {
  const size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

}  // namespace

std::set<std::string> Vocabulary(const Lexicon& lex) {
  std::set<std::string> words;
  auto add = [&](const std::vector<Phrase>& phrases) {
    for (const Phrase& p : phrases) {
      for (const std::string& w : p) words.insert(w);
    }
  };
  add(lex.fillers);
  for (const auto& v : lex.verbs) add(v.words);
  for (const auto& [c, list] : lex.nouns) add(list);
  for (const auto* table : {&lex.colors, &lex.shapes, &lex.marks, &lex.sizes, &lex.parts, &lex.superlatives}) {
    for (const auto& [w, v] : *table) words.insert(w);
  }
  for (const auto& [w, v] : lex.ordinals) words.insert(w);
  for (const auto& [w, v] : lex.numbers) words.insert(w);
  for (const auto& r : lex.relations) {
    add(r.with_anchor);
    add(r.alone);
  }
  add(lex.part_markers);
  add(lex.targets);
  for (const auto& [f, list] : lex.viewpoints) add(list);
  for (const auto& [k, list] : lex.negation) add(list);
  add(lex.deixis);
  add(lex.label_markers);
  add(lex.copulas);
  add(lex.displacement_verbs);
  add(lex.displacement_directions);
  add(lex.relative_pronouns);
  add(lex.affirmations);
  for (const auto& [k, list] : lex.quantity_markers) add(list);
  for (const auto& l : lex.fixture_labels) words.insert(l);
  for (const std::string& u : UnitWords()) words.insert(u);  // "milimetres" is a misspelling too
  return words;
}

std::vector<std::string> NearestWords(const std::string& word, const Lexicon& lex, size_t max) {
  const size_t n = word.size();
  if (n < 3 || std::any_of(word.begin(), word.end(), [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) == 0 && c != '\'' && c != '-';
      })) {
    return {};
  }
  const std::set<std::string> words = Vocabulary(lex);
  if (words.count(word) != 0) return {};  // a lexicon word, only not where it stands: no misspelling
  const size_t limit = n <= 6 ? 1 : 2;
  size_t best = limit + 1;
  std::vector<std::string> out;
  std::string sorted_word = word;
  std::sort(sorted_word.begin(), sorted_word.end());
  for (const std::string& w : words) {
    if (w.size() < 3) continue;
    if (n == 3) {  // a three-letter word: only two letters swapped ("pge"), else too many words are near
      std::string sorted = w;
      std::sort(sorted.begin(), sorted.end());
      if (sorted != sorted_word) continue;
    }
    const size_t dist = EditDistance(word, w, limit);
    if (dist == 0 || dist > limit) continue;
    if (dist < best) {
      best = dist;
      out.clear();
    }
    if (dist == best) out.push_back(w);
  }
  if (out.size() > max) out.resize(max);
  return out;
}

}  // namespace groundcell::lexicon
