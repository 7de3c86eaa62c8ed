# Fuzzing the language proposer's parser.
#  - parser_corpus_test (every build): replays the seed corpus and every committed crash input.
#  - parser_fuzz (GROUNDCELL_FUZZ=ON, clang only): the libFuzzer target; tools/fuzz configures a
#    build dir for it (the whole dir with -fsanitize=address,undefined so the libraries it links,
#    the generated IDL types included, carry the same instrumentation) and runs it.
set(GC_PARSER_SOURCES ${PROJECT_SOURCE_DIR}/services/language_proposer/parser.cpp
                      ${PROJECT_SOURCE_DIR}/services/lexicon/lexicon.cpp)

add_executable(parser_corpus_test parser_corpus_test.cc)
target_link_libraries(parser_corpus_test PRIVATE groundcell::language_proposer_core GTest::gtest_main)
target_compile_definitions(parser_corpus_test PRIVATE GC_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(parser_corpus_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)

if(GROUNDCELL_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "GROUNDCELL_FUZZ=ON needs clang (libFuzzer): parser_fuzz not built; use tools/fuzz")
elseif(GROUNDCELL_FUZZ)
  # the parser and the lexicon are compiled here, with the fuzzer's coverage instrumentation;
  # the rest (config, qos, core, generated types) comes from the libraries
  add_executable(parser_fuzz parser_fuzz.cc ${GC_PARSER_SOURCES})
  target_include_directories(parser_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/services/language_proposer
                                                 ${PROJECT_SOURCE_DIR}/services/lexicon)
  target_link_libraries(parser_fuzz PRIVATE groundcell::config groundcell::qos groundcell::core)
  set(GC_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(parser_fuzz PRIVATE ${GC_FUZZ_FLAGS})
  target_link_options(parser_fuzz PRIVATE ${GC_FUZZ_FLAGS})
endif()
