# render: the scene renderer (truth -> rgb, depth and truth-id frames) and the perception scorer.
# Tools only: no service links these.

add_library(gc_render STATIC render.cpp)
target_include_directories(gc_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_render PUBLIC groundcell::config opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(gc_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_library(groundcell::render ALIAS gc_render)

add_library(gc_score STATIC score.cpp)
target_link_libraries(gc_score PUBLIC gc_render nlohmann_json::nlohmann_json)
add_library(groundcell::score ALIAS gc_score)

# perception drawn on its frame, and perception scored against labelled clouds (evaluate-clouds)
add_library(gc_perception_eval STATIC overlay.cpp labelled_eval.cpp)
target_include_directories(gc_perception_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_perception_eval PUBLIC gc_perception_core groundcell::config nlohmann_json::nlohmann_json
                      PRIVATE opencv_imgproc opencv_imgcodecs)

add_executable(labelled_eval_test test/labelled_eval_test.cc)
target_link_libraries(labelled_eval_test PRIVATE gc_perception_eval GTest::gtest_main)
target_include_directories(labelled_eval_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(labelled_eval_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;eval")

add_executable(render_test test/render_test.cc test/noise_test.cc test/score_test.cc)
target_link_libraries(render_test PRIVATE gc_score GTest::gtest_main)
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(render_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# the CLI on bad input: runs the groundcell binary
add_executable(render_cli_test test/render_cli_test.cc)
target_link_libraries(render_cli_test PRIVATE gc_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(render_cli_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(render_cli_test groundcell)
gtest_discover_tests(render_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS bad_input TIMEOUT 120)

add_executable(touching_test test/touching_test.cc)
target_link_libraries(touching_test PRIVATE gc_perception_eval gc_score GTest::gtest_main)
target_include_directories(touching_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(touching_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(touching_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
