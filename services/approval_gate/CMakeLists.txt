# The approval gate (issue "Approval, simulated execution and independent evaluation"): its core,
# the book of requests and what each decision leads to. The node and the consoles are to come.
add_library(gc_approval_core STATIC approval_core.cpp)
target_link_libraries(gc_approval_core PUBLIC groundcell::idl_fast groundcell::core)
target_include_directories(gc_approval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(groundcell::approval_core ALIAS gc_approval_core)

add_executable(approval_gate_test test/approval_core_test.cc)
target_link_libraries(approval_gate_test PRIVATE gc_approval_core GTest::gtest_main)
gtest_discover_tests(approval_gate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
