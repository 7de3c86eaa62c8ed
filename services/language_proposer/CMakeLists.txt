add_library(gc_language_proposer_core STATIC parser.cpp)
target_include_directories(gc_language_proposer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_language_proposer_core PUBLIC groundcell::lexicon groundcell::core)
add_library(groundcell::language_proposer_core ALIAS gc_language_proposer_core)

add_executable(parser_test test/parser_test.cc)
# the paraphrase tests hash intents with the schema gate's canonical form
target_link_libraries(parser_test PRIVATE gc_language_proposer_core gc_schema_gate_core GTest::gtest_main)
gtest_discover_tests(parser_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(gc-parse tools_parse.cpp)
target_link_libraries(gc-parse PRIVATE gc_language_proposer_core)

add_library(gc_language_proposer_node STATIC language_proposer_node.cpp)
target_link_libraries(gc_language_proposer_node PUBLIC gc_language_proposer_core groundcell::service)

add_executable(gc-language_proposer main.cpp)
target_link_libraries(gc-language_proposer PRIVATE gc_language_proposer_node)
