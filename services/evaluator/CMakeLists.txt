# The independent evaluator (issue "Approval, simulated execution and independent evaluation"):
# its own process and code path, on Cyclone DDS's C API (the mesh's gates use Fast DDS), linking
# no gate's core. The core sees records as JSON; the node is the Cyclone participant.
add_library(gc_evaluator_core STATIC evaluator_core.cpp scoring.cpp)
target_include_directories(gc_evaluator_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_evaluator_core PUBLIC groundcell::config yaml-cpp Eigen3::Eigen)
add_library(groundcell::evaluator_core ALIAS gc_evaluator_core)

add_executable(gc-evaluator evaluator_node.cpp)
target_link_libraries(gc-evaluator PRIVATE gc_evaluator_core groundcell::idl_cyclone groundcell::cyclone_qos
                                           CLI11::CLI11)

add_executable(evaluator_test test/evaluator_core_test.cc)
target_link_libraries(evaluator_test PRIVATE gc_evaluator_core GTest::gtest_main)
target_compile_definitions(evaluator_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(evaluator_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
