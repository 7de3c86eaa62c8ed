# The versioned skill library shared by the precondition and geometry gates.
add_library(gc_skills STATIC skill_library.cpp task_config.cpp)
target_include_directories(gc_skills PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_skills PUBLIC groundcell::config groundcell::qos)
add_library(groundcell::skills ALIAS gc_skills)

add_executable(skills_test test/skill_library_test.cc)
target_link_libraries(skills_test PRIVATE gc_skills GTest::gtest_main)
gtest_discover_tests(skills_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
