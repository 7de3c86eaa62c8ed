# The approval gate (issue "Approval, simulated execution and independent evaluation"): its core
# (the book of requests, what a request carries, the freshness check at decision time, the
# picture), the node and the process.
add_library(gc_approval_core STATIC approval_core.cpp approval_request.cpp evidence_recheck.cpp approval_picture.cpp)
target_link_libraries(gc_approval_core PUBLIC groundcell::idl_fast groundcell::config PRIVATE ${OpenCV_LIBS})
target_include_directories(gc_approval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_approval_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_library(groundcell::approval_core ALIAS gc_approval_core)

add_library(gc_approval_gate_node STATIC approval_gate_node.cpp)
target_link_libraries(gc_approval_gate_node PUBLIC gc_approval_core groundcell::service groundcell::geometry)

add_executable(gc-approval_gate main.cpp)
target_link_libraries(gc-approval_gate PRIVATE gc_approval_gate_node)

add_executable(approval_gate_test test/approval_core_test.cc test/approval_request_test.cc)
target_link_libraries(approval_gate_test PRIVATE gc_approval_core GTest::gtest_main ${OpenCV_LIBS})
target_include_directories(approval_gate_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(approval_gate_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(approval_gate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
