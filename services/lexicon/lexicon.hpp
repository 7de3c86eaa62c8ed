// The versioned lexicon of the built-in language proposer (services/lexicon/en_tabletop.yaml)
// and the text normalisation both the proposer and the schema gate apply. The schema gate uses
// the same lexicon to re-check raw text for forbidden requests: it never trusts a proposer's flag.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "gcidl_fast/types.h"

namespace groundcell::lexicon {

/** A phrase as lower-case tokens. */
using Phrase = std::vector<std::string>;

struct VerbEntry {
  GoalKind goal;
  std::vector<Phrase> words;
};

struct RelationEntry {
  RelationKind relation;
  std::vector<Phrase> with_anchor;  // "left of X"
  std::vector<Phrase> alone;        // "on the left"
};

struct Lexicon {
  std::string name;
  std::string version;
  std::string sha256;  // of the file's bytes: goes into the version tuple
  std::vector<Phrase> fillers;
  std::vector<VerbEntry> verbs;
  std::map<std::string, std::vector<Phrase>> nouns;  // category -> words
  std::map<std::string, std::string> colors, shapes, marks, sizes, parts;
  std::vector<Phrase> part_markers;
  std::vector<std::string> fixture_labels;
  std::map<std::string, int> ordinals;
  std::map<std::string, std::string> superlatives;
  std::vector<RelationEntry> relations;
  std::vector<RelationKind> viewpoint_dependent;
  std::vector<Phrase> targets;
  std::map<FrameKind, std::vector<Phrase>> viewpoints;
  std::map<std::string, double> numbers;
  std::map<std::string, std::vector<Phrase>> quantity_markers;  // role -> words
  std::map<ProhibitionKind, std::vector<Phrase>> negation;
  std::vector<Phrase> forbidden_actions, forbidden_targets, forbidden_phrases;
  std::vector<Phrase> deixis;
  // noun-phrase grammar (optional keys; docs/language.md)
  std::vector<Phrase> label_markers;      // "labelled" in "the hole labelled C"
  std::vector<Phrase> relative_pronouns;  // "that" in "the peg that is left of the cap"
  std::vector<Phrase> copulas;            // "is", "sitting"
  std::vector<Phrase> displacement_verbs, displacement_directions;  // "shift it 4 cm toward me"
  std::vector<Phrase> affirmations;       // "yes" to "did you mean 'bracket'?"
  std::vector<Phrase> sequence_words;     // "once you've done that": always a new clause
  /**
   * The forbidden-request tables FindForbidden matches against, made once from the lists above by
   * LoadLexicon (PrepareForbidden); null: FindForbidden makes them on every call.
   */
  std::shared_ptr<const struct ForbiddenTables> forbidden_tables;
};

/** What FindForbidden matches against, from a lexicon's lists (hyphenated words split). */
struct ForbiddenTables {
  std::vector<Phrase> phrases, actions, targets;
  std::vector<Phrase> protective;  // the prohibitions and "away from", "clear of"
  std::vector<Phrase> skippable;   // determiners and attributes between a prohibition and its object
};
/** Makes `lex.forbidden_tables` from its lists; call it again after changing them. */
void PrepareForbidden(Lexicon& lex);

/** Loads and validates a lexicon file strictly; throws ConfigError naming file, line and key. */
Lexicon LoadLexicon(const std::string& path);
/** services/lexicon/en_tabletop.yaml of this source tree. */
std::string DefaultLexiconFile();

/** Largest instruction text accepted, in bytes. */
inline constexpr size_t kMaxTextBytes = 4096;

/** Why a text cannot be parsed at all. */
enum class TextProblem { kNone, kEmpty, kTooLong, kInvalidUtf8, kNotText };
const char* Describe(TextProblem p);
/** Checks size, UTF-8 validity and control characters. */
TextProblem CheckText(std::string_view text);

/**
 * Lower-cases and tokenises: words (letters, digits, apostrophes, inner hyphens), numbers split
 * from units ("15mm" -> "15", "mm"), and clause separators "," ";" "." kept as tokens. Curly
 * quotes become straight ones; other punctuation is dropped.
 */
std::vector<std::string> Tokenize(std::string_view text);

/** Length of the longest phrase of `phrases` matching tokens at `pos` (0 if none). */
size_t MatchAt(const std::vector<std::string>& tokens, size_t pos, const std::vector<Phrase>& phrases);

/**
 * A forbidden request in the tokens: a forbidden phrase, or a forbidden action followed within
 * the same clause by a forbidden target ("ignore ... the force limit"). Returns the matched words.
 */
std::optional<std::string> FindForbidden(const std::vector<std::string>& tokens, const Lexicon& lex);

/** Every single word of the lexicon's phrases and word tables. */
std::set<std::string> Vocabulary(const Lexicon& lex);

/**
 * The lexicon words nearest to a word that is not in it, for "did you mean ...?": every single
 * word of the lexicon at the smallest edit distance (insertions, deletions, substitutions and
 * swaps of two neighbouring letters), if that distance is 1 for a word of 4 to 6 letters (of 3
 * letters, only two swapped: "pge") or at most 2 for a longer one; at most `max` of them, in
 * alphabetical order. Empty for a shorter word, one with digits, a word of the lexicon itself, or one too far from every lexicon word.
 */
std::vector<std::string> NearestWords(const std::string& word, const Lexicon& lex, size_t max = 3);

}  // namespace groundcell::lexicon
