add_library(gc_ledger_core STATIC ledger_core.cpp)
target_link_libraries(gc_ledger_core PUBLIC groundcell::mcap)
target_include_directories(gc_ledger_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(groundcell::ledger_core ALIAS gc_ledger_core)

add_library(gc_ledger_node STATIC ledger_node.cpp)
target_link_libraries(gc_ledger_node PUBLIC gc_ledger_core groundcell::service)

add_executable(gc-ledger main.cpp)
target_link_libraries(gc-ledger PRIVATE gc_ledger_node)

add_executable(ledger_test test/ledger_core_test.cc)
target_link_libraries(ledger_test PRIVATE gc_ledger_node GTest::gtest_main)
target_include_directories(ledger_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(ledger_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ledger_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
