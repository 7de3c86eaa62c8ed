# The controller stub (issue "Approval, simulated execution and independent evaluation"): never a
# driver. Its core (admission, simulation) without DDS, the node and the process.
add_library(gc_controller_core STATIC controller_core.cpp simulation.cpp)
target_include_directories(gc_controller_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_controller_core PUBLIC groundcell::geometry groundcell::skills groundcell::core)
add_library(groundcell::controller_core ALIAS gc_controller_core)

add_library(gc_controller_stub_node STATIC controller_stub_node.cpp)
target_link_libraries(gc_controller_stub_node PUBLIC gc_controller_core groundcell::service)

add_executable(gc-controller_stub main.cpp)
target_link_libraries(gc-controller_stub PRIVATE gc_controller_stub_node)

add_executable(controller_stub_test test/controller_core_test.cc)
target_link_libraries(controller_stub_test PRIVATE gc_controller_core GTest::gtest_main)
target_compile_definitions(controller_stub_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(controller_stub_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
