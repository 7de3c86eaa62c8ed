add_library(gc_watchdog_core STATIC watchdog_core.cpp inflight_core.cpp)
target_link_libraries(gc_watchdog_core PUBLIC groundcell::idl_fast groundcell::config)
target_include_directories(gc_watchdog_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(groundcell::watchdog_core ALIAS gc_watchdog_core)

add_library(gc_watchdog_node STATIC watchdog_node.cpp)
target_link_libraries(gc_watchdog_node PUBLIC gc_watchdog_core groundcell::service)
add_library(groundcell::watchdog_node ALIAS gc_watchdog_node)

add_executable(gc-watchdog main.cpp)
target_link_libraries(gc-watchdog PRIVATE gc_watchdog_node)

add_executable(watchdog_test test/watchdog_core_test.cc test/watchdog_node_test.cc test/inflight_core_test.cc)
target_link_libraries(watchdog_test PRIVATE gc_watchdog_node GTest::gtest_main)
target_compile_definitions(watchdog_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(watchdog_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
