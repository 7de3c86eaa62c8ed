# The cell's PKI for DDS Security (docs/security.md): CA, identities, signed governance and
# permissions, CRL, with OpenSSL's library; `groundcell pki` is its command line.
add_library(gc_pki STATIC pki_core.cpp)
target_include_directories(gc_pki PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_pki PUBLIC groundcell::core OpenSSL::Crypto nlohmann_json::nlohmann_json)

add_executable(pki_test test/pki_core_test.cc)
target_link_libraries(pki_test PRIVATE gc_pki GTest::gtest_main)
gtest_discover_tests(pki_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
