# gc_geometry: kinematics, collision bodies, FCL collision scene and OMPL planner of the geometry gate (no DDS).
add_library(gc_geometry STATIC kinematics.cpp arm_model.cpp collision.cpp planner.cpp)
target_include_directories(gc_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_geometry SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(gc_geometry PUBLIC groundcell::config Eigen3::Eigen PRIVATE fcl ${OMPL_LIBRARIES})
add_library(groundcell::geometry ALIAS gc_geometry)

add_executable(geometry_test test/kinematics_test.cc test/collision_test.cc test/planner_test.cc)
target_link_libraries(geometry_test PRIVATE gc_geometry GTest::gtest_main)
gtest_discover_tests(geometry_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# the gate: core + node + main (below)
add_library(gc_geometry_gate_core STATIC geometry_gate_core.cpp projection_cache.cpp)
target_link_libraries(gc_geometry_gate_core PUBLIC gc_geometry groundcell::skills)
add_library(groundcell::geometry_gate_core ALIAS gc_geometry_gate_core)

add_library(gc_geometry_gate_node STATIC geometry_gate_node.cpp)
target_link_libraries(gc_geometry_gate_node PUBLIC gc_geometry_gate_core groundcell::service)

add_executable(gc-geometry_gate main.cpp)
target_link_libraries(gc-geometry_gate PRIVATE gc_geometry_gate_node)

add_executable(geometry_gate_test test/geometry_gate_core_test.cc)
target_link_libraries(geometry_gate_test PRIVATE gc_geometry_gate_core GTest::gtest_main)
gtest_discover_tests(geometry_gate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
