# The launcher: manifest, supervisor daemon and mesh state, used by the groundcell CLI.
add_library(gc_launcher STATIC manifest.cpp mesh_state.cpp supervisor.cpp)
target_include_directories(gc_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_launcher PUBLIC groundcell::config groundcell::service)
add_library(groundcell::launcher ALIAS gc_launcher)

add_executable(launcher_test test/manifest_test.cc test/mesh_state_test.cc)
target_link_libraries(launcher_test PRIVATE gc_launcher GTest::gtest_main)
target_include_directories(launcher_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(launcher_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(launcher_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
