add_library(gc_grounding_gate_core STATIC grounding_gate_core.cpp)
target_include_directories(gc_grounding_gate_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_grounding_gate_core PUBLIC groundcell::config groundcell::schema_gate_core)
add_library(groundcell::grounding_gate_core ALIAS gc_grounding_gate_core)

add_library(gc_grounding_gate_node STATIC grounding_gate_node.cpp)
target_link_libraries(gc_grounding_gate_node PUBLIC gc_grounding_gate_core groundcell::service)

add_executable(gc-grounding_gate main.cpp)
target_link_libraries(gc-grounding_gate PRIVATE gc_grounding_gate_node)

add_executable(grounding_gate_test test/grounding_gate_core_test.cc)
target_link_libraries(grounding_gate_test PRIVATE gc_grounding_gate_node groundcell::language_proposer_core GTest::gtest_main)
gtest_discover_tests(grounding_gate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(grounding_chain_test test/grounding_chain_node_test.cc test/restart_node_test.cc)
target_include_directories(grounding_chain_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grounding_chain_test PRIVATE gc_grounding_gate_node gc_freshness_gate_node gc_schema_gate_node
                      gc_language_proposer_node GTest::gtest_main)
gtest_discover_tests(grounding_chain_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
