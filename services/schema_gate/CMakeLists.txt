add_library(gc_schema_gate_core STATIC schema_gate_core.cpp)
target_include_directories(gc_schema_gate_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_schema_gate_core PUBLIC groundcell::lexicon groundcell::config)
add_library(groundcell::schema_gate_core ALIAS gc_schema_gate_core)

add_library(gc_schema_gate_node STATIC schema_gate_node.cpp)
target_link_libraries(gc_schema_gate_node PUBLIC gc_schema_gate_core groundcell::service)

add_executable(gc-schema_gate main.cpp)
target_link_libraries(gc-schema_gate PRIVATE gc_schema_gate_node)

add_executable(schema_gate_test test/schema_gate_core_test.cc test/schema_gate_node_test.cc test/admission_test.cc)
target_include_directories(schema_gate_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(schema_gate_test PRIVATE gc_schema_gate_node gc_language_proposer_node groundcell::language_proposer_core
                      GTest::gtest_main)
gtest_discover_tests(schema_gate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# the shipped language suites judged in process at the schema gate (the mesh runs them whole)
add_executable(suite_language_test test/suite_language_test.cc)
target_link_libraries(suite_language_test PRIVATE gc_schema_gate_core groundcell::language_proposer_core GTest::gtest_main)
target_compile_definitions(suite_language_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(suite_language_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
