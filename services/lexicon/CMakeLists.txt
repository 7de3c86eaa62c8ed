# The lexicon and text normalisation shared by the language proposer and the schema gate.
add_library(gc_lexicon STATIC lexicon.cpp)
target_include_directories(gc_lexicon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_lexicon PUBLIC groundcell::config groundcell::qos)
add_library(groundcell::lexicon ALIAS gc_lexicon)

add_executable(lexicon_test test/lexicon_test.cc)
target_link_libraries(lexicon_test PRIVATE gc_lexicon GTest::gtest_main)
gtest_discover_tests(lexicon_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
