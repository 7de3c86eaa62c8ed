# Approval consoles (issue "Approval, simulated execution and independent evaluation"): what
# every console shares (console_core, no DDS), the scripted console of `groundcell run`, and the
# web console of `groundcell console` (web_console_core: its logic without HTTP or DDS).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(OpenSSL REQUIRED)

add_library(gc_console STATIC console_core.cpp scripted_console.cpp web_console_core.cpp)
target_include_directories(gc_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_console PUBLIC groundcell::bus groundcell::core OpenSSL::Crypto)

set(web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/console.js
              ${CMAKE_CURRENT_SOURCE_DIR}/web/console.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the web console's page")
add_library(gc_web_console STATIC web_console.cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
target_include_directories(gc_web_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_web_console PUBLIC gc_console PkgConfig::HTTPLIB)

add_executable(console_test test/console_core_test.cc test/web_console_core_test.cc)
target_link_libraries(console_test PRIVATE gc_console GTest::gtest_main)
gtest_discover_tests(console_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
