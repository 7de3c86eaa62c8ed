# Cross-process tests: real processes, real DDS. Each test file uses its own DDS domain.
add_library(gc_test_support STATIC support/process.cpp support/netns_hosts.cpp)
target_include_directories(gc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gc_test_support PRIVATE GC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

add_executable(cyclone_peer interop/cyclone_peer.cpp)
target_link_libraries(cyclone_peer PRIVATE groundcell::idl_cyclone groundcell::cyclone_qos groundcell::core)

add_executable(interop_test interop_test.cc)
target_link_libraries(interop_test PRIVATE groundcell::bus gc_test_support GTest::gtest_main)
add_dependencies(interop_test cyclone_peer)
gtest_discover_tests(interop_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 120)

add_executable(mesh_test mesh_test.cc)
target_link_libraries(mesh_test PRIVATE groundcell::bus groundcell::mcap gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
add_dependencies(mesh_test groundcell gc-watchdog gc-ledger)
gtest_discover_tests(mesh_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 180 RUN_SERIAL TRUE)

add_executable(cli_input_test cli_input_test.cc)
target_link_libraries(cli_input_test PRIVATE gc_test_support GTest::gtest_main)
target_compile_definitions(cli_input_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_input_test groundcell gc-watchdog gc-ledger)
gtest_discover_tests(cli_input_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS bad_input TIMEOUT 120)

add_executable(netns_test netns_test.cc)
target_link_libraries(netns_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(netns_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(netns_test groundcell gc-watchdog gc-ledger)
gtest_discover_tests(netns_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 120)

add_subdirectory(fuzz)

add_executable(language_mesh_test language_mesh_test.cc)
target_link_libraries(language_mesh_test PRIVATE groundcell::bus gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(language_mesh_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(language_mesh_test groundcell gc-watchdog gc-ledger gc-language_proposer gc-schema_gate)
gtest_discover_tests(language_mesh_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 300 RUN_SERIAL TRUE)

add_executable(scene_mesh_test scene_mesh_test.cc)
target_link_libraries(scene_mesh_test PRIVATE groundcell::bus groundcell::config gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(scene_mesh_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(scene_mesh_test groundcell)
gtest_discover_tests(scene_mesh_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 300 RUN_SERIAL TRUE)

add_executable(stall_test stall_test.cc)
target_link_libraries(stall_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(stall_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(stall_test groundcell)
gtest_discover_tests(stall_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 180 RUN_SERIAL TRUE)

add_executable(deadline_test deadline_test.cc)
target_link_libraries(deadline_test PRIVATE groundcell::bus gc_launcher gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(deadline_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(deadline_test groundcell)
gtest_discover_tests(deadline_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 180 RUN_SERIAL TRUE)

add_executable(restart_test restart_test.cc)
target_link_libraries(restart_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(restart_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(restart_test groundcell)
gtest_discover_tests(restart_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 180 RUN_SERIAL TRUE)

add_executable(fault_test fault_test.cc)
target_link_libraries(fault_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(fault_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fault_test groundcell)
gtest_discover_tests(fault_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 600 RUN_SERIAL TRUE)

add_executable(chaos_test chaos_test.cc)
target_link_libraries(chaos_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
add_dependencies(chaos_test gc-bench-chaos)
gtest_discover_tests(chaos_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 240 RUN_SERIAL TRUE)

add_executable(hosts_test hosts_test.cc)
target_link_libraries(hosts_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(hosts_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hosts_test groundcell gc-watchdog gc-ledger gc-language_proposer gc-schema_gate gc-perception
                 gc-grounding_gate gc-freshness_gate gc-precondition_gate gc-geometry_gate gc-approval_gate gc-controller_stub gc-evaluator)
gtest_discover_tests(hosts_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 900)

add_executable(approval_test approval_test.cc)
target_link_libraries(approval_test PRIVATE groundcell::bus groundcell::mcap gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(approval_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(approval_test groundcell)
gtest_discover_tests(approval_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 240 RUN_SERIAL TRUE)

# The web approval console in Debian's headless chromium, driven by playwright-core from npm
# (tests/browser; tools/setup installs both). Screenshots land in build/test-output/browser.
find_program(GC_NODE node REQUIRED)
add_test(NAME browser_console_test COMMAND ${GC_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/console_test.mjs)
set_tests_properties(browser_console_test PROPERTIES LABELS browser TIMEOUT 240 RUN_SERIAL TRUE
                     ENVIRONMENT "GC_BIN=${CMAKE_BINARY_DIR}/bin;GC_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/browser;GC_BROWSER_DOMAIN=78")

# The MCAP recordings read and decoded by standard tooling (npm @mcap/core, @foxglove/omgidl-*:
# tests/browser, installed by tools/setup), a cut and a changed copy refused.
add_test(NAME mcap_reader_test COMMAND ${GC_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/mcap_test.mjs)
set_tests_properties(mcap_reader_test PROPERTIES LABELS node TIMEOUT 300 RUN_SERIAL TRUE
                     ENVIRONMENT "GC_BIN=${CMAKE_BINARY_DIR}/bin;GC_MCAP_DOMAIN=84")

# report.html in Debian's headless chromium: self-contained, no console error, every section and link
add_test(NAME browser_report_test COMMAND ${GC_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/report_test.mjs)
set_tests_properties(browser_report_test PROPERTIES LABELS browser TIMEOUT 300 RUN_SERIAL TRUE
                     ENVIRONMENT "GC_BIN=${CMAKE_BINARY_DIR}/bin;GC_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/report;GC_REPORT_DOMAIN=86")

# DDS Security across the two vendors: the Cyclone evaluator and a Fast DDS participant with
# identities from the cell's PKI; a participant without credentials sees nothing
add_executable(security_test security_test.cc)
target_link_libraries(security_test PRIVATE gc_pki groundcell::bus gc_test_support GTest::gtest_main)
add_dependencies(security_test gc-evaluator)
gtest_discover_tests(security_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 120 RUN_SERIAL TRUE)

# Rogues against a secure mesh, each its own process (gc-rogue), each attack 20 times
add_executable(gc-rogue rogue/rogue.cpp)
target_link_libraries(gc-rogue PRIVATE groundcell::service CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(rogue_test rogue_test.cc)
target_link_libraries(rogue_test PRIVATE gc_pki groundcell::bus gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rogue_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rogue_test groundcell gc-rogue cyclone_peer gc-watchdog gc-ledger)
gtest_discover_tests(rogue_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 240 RUN_SERIAL TRUE)

# The grounding_receipt and `groundcell verify`, its restore test, on a copy of the tree's inputs
add_executable(receipt_test receipt_test.cc)
target_link_libraries(receipt_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(receipt_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(receipt_test groundcell)
gtest_discover_tests(receipt_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 300 RUN_SERIAL TRUE)

# `groundcell replay`: a run's recording into a fresh mesh, the hashes again, a changed version named
add_executable(replay_test replay_test.cc)
target_link_libraries(replay_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(replay_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(replay_test groundcell)
gtest_discover_tests(replay_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cross_process TIMEOUT 300 RUN_SERIAL TRUE)
