// gc-parse "TEXT": prints the language proposer's reading of one instruction as JSON (a
// developer tool: the parser without DDS).
#include <cstdio>
#include <string>

#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"
#include "parser.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gc-parse \"INSTRUCTION\"\n");
    return 2;
  }
  try {
    const auto lex = groundcell::lexicon::LoadLexicon(groundcell::lexicon::DefaultLexiconFile());
    const auto out = groundcell::proposer::ParseInstruction(argv[1], lex);
    nlohmann::json j;
    j["status"] = std::string(groundcell::idl::ToString(out.status));
    j["flagged_forbidden"] = out.flagged_forbidden;
    j["flag_match"] = out.flag_match;
    j["unknown_words"] = out.unknown_words;
    j["note"] = out.note;
    j["intent"] = groundcell::idl::ToJson(out.intent);
    std::printf("%s\n", j.dump(2).c_str());
  } catch (const groundcell::Error& e) {
    std::fprintf(stderr, "gc-parse: %s\n", e.what());
    return 1;
  }
  return 0;
}
