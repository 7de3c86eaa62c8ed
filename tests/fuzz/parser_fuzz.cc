// libFuzzer target for the language proposer's parser (built with -DGROUNDCELL_FUZZ=ON and clang;
// run it with tools/fuzz). Every input goes through ParseInstruction and, with its first byte
// choosing the open question, through ParseAnswer with the instruction's intent as the previous
// turn (tests/fuzz/parser_harness.hpp). A crash, a sanitizer report, a hang, a leak or a broken
// output property (abort) is a finding: tools/fuzz copies the input to tests/fuzz/crashes/parser/,
// where parser_corpus_test replays it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "parser_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const groundcell::lexicon::Lexicon lex =
      groundcell::lexicon::LoadLexicon(groundcell::lexicon::DefaultLexiconFile());
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const groundcell::fuzz::ParserRun run = groundcell::fuzz::RunParser(bytes, lex);
  const std::vector<std::string> bad = groundcell::fuzz::Violations(bytes, run, lex);
  if (!bad.empty()) {
    for (const std::string& b : bad) std::fprintf(stderr, "parser_fuzz: property broken: %s\n", b.c_str());
    std::abort();
  }
  return 0;
}
