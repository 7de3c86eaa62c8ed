# perception: frames -> SceneSnapshot. The core is a plain library (OpenCV, PCL; no DDS); PCL
# stays inside its .cpp files.
add_library(gc_perception_core STATIC perception_core.cpp frame_reader.cpp color_naming.cpp segment_split.cpp)
target_include_directories(gc_perception_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_perception_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_include_directories(gc_perception_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(gc_perception_core PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(gc_perception_core PUBLIC groundcell::config opencv_core
                      PRIVATE opencv_imgproc opencv_imgcodecs ${PCL_LIBRARIES})
add_library(groundcell::perception_core ALIAS gc_perception_core)

add_executable(perception_test test/perception_core_test.cc test/color_naming_test.cc)
target_link_libraries(perception_test PRIVATE gc_perception_core opencv_imgproc GTest::gtest_main)
gtest_discover_tests(perception_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(frame_reader_test test/frame_reader_test.cc)
target_link_libraries(frame_reader_test PRIVATE gc_perception_core GTest::gtest_main)
gtest_discover_tests(frame_reader_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;bad_input")

# the process: playback requests in, snapshots out (perception_node.{hpp,cpp}, main.cpp)
add_library(gc_perception_node STATIC perception_node.cpp)
target_link_libraries(gc_perception_node PUBLIC gc_perception_core groundcell::service opencv_imgcodecs)

add_executable(gc-perception main.cpp)
target_link_libraries(gc-perception PRIVATE gc_perception_node)
