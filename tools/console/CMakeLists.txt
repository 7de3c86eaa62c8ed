# Approval consoles (issue "Approval, simulated execution and independent evaluation"): what
# every console shares (console_core, no DDS) and the scripted console of `groundcell run`.
add_library(gc_console STATIC console_core.cpp scripted_console.cpp)
target_include_directories(gc_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_console PUBLIC groundcell::bus groundcell::core)

add_executable(console_test test/console_core_test.cc)
target_link_libraries(console_test PRIVATE gc_console GTest::gtest_main)
gtest_discover_tests(console_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
