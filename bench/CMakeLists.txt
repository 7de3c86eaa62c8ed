# Benchmarks: not tests. Each reports ratios against a baseline measured in the same run.
# gc_bench_pingpong: the raw Fast DDS ping-pong (the baseline), its echo process and the summary.
add_library(gc_bench_pingpong STATIC pingpong.cpp)
target_include_directories(gc_bench_pingpong PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_bench_pingpong PUBLIC groundcell::core groundcell::qos fastrtps)
# gc_bench_mesh: gate processes started beside a benchmark, paced phases, record sizes for the baseline
add_library(gc_bench_mesh STATIC mesh_client.cpp)
target_link_libraries(gc_bench_mesh PUBLIC gc_bench_pingpong)

# gc_bench_scene: the calibrated snapshot of the cell the mesh benchmarks show the gates
add_library(gc_bench_scene STATIC cell_scene.cpp)
target_include_directories(gc_bench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_bench_scene PUBLIC groundcell::config)

add_executable(gc-bench-bus bus_latency.cpp)
target_link_libraries(gc-bench-bus PRIVATE gc_bench_pingpong groundcell::bus)
add_dependencies(gc-bench-bus gc-watchdog gc-ledger)

# the language proposer and the schema gate as processes: latency per outcome and throughput
add_executable(gc-bench-gates gate_latency.cpp)
target_link_libraries(gc-bench-gates PRIVATE gc_bench_mesh groundcell::bus)
add_dependencies(gc-bench-gates gc-language_proposer gc-schema_gate)

# the grounding, freshness, precondition and geometry gates behind the first two, as processes: hop
# latency per outcome, against raw one-hop ping-pongs and the gates' cores in process; sustained throughput
add_executable(gc-bench-grounding grounding_latency.cpp)
target_link_libraries(gc-bench-grounding PRIVATE gc_bench_mesh gc_bench_scene groundcell::grounding_gate_core
                      groundcell::precondition_gate_core groundcell::geometry_gate_core groundcell::bus)
add_dependencies(gc-bench-grounding gc-language_proposer gc-schema_gate gc-grounding_gate gc-freshness_gate
                 gc-precondition_gate gc-geometry_gate)

# perception of one RGB-D frame (real recording and a rendered cell frame) against a bare
# back-projection + PCL plane fit and the image read, in the same run
add_executable(gc-bench-perception perception_frame.cpp)
target_link_libraries(gc-bench-perception PRIVATE groundcell::perception_core groundcell::render ${PCL_LIBRARIES})
target_include_directories(gc-bench-perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# the geometry of one grasp -> pre-contact projection (IK, collision, OMPL plan) against the collision check
# of the straight joint-space segment, in process
add_executable(gc-bench-geometry geometry_latency.cpp)
target_link_libraries(gc-bench-geometry PRIVATE groundcell::geometry)

# the whole mesh as groundcell up runs it, offered instructions at fixed rates: every outcome the
# one the evidence deserves or an honest overload reject; none lost, wrong or doubled
# the operator and live camera of the whole-mesh benches (overload, chaos)
add_library(gc_bench_operator STATIC mesh_operator.cpp)
target_include_directories(gc_bench_operator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_bench_operator PUBLIC gc_bench_scene groundcell::bus groundcell::config)

add_executable(gc-bench-overload overload.cpp)
target_link_libraries(gc-bench-overload PRIVATE gc_bench_mesh gc_bench_scene gc_bench_operator groundcell::bus)
add_dependencies(gc-bench-overload groundcell)

# chaos: sustained load while random path services are killed or stopped; every instruction ends honestly
add_executable(gc-bench-chaos chaos.cpp)
target_link_libraries(gc-bench-chaos PRIVATE gc_bench_mesh gc_bench_scene gc_bench_operator gc_fault groundcell::bus)
add_dependencies(gc-bench-chaos groundcell)

# the approval hop and instruction -> evaluation through the whole mesh with the scripted console,
# against raw one-hop ping-pongs of the same record sizes
add_executable(gc-bench-approval approval_latency.cpp)
target_link_libraries(gc-bench-approval PRIVATE gc_bench_mesh gc_bench_operator gc_console groundcell::bus)
add_dependencies(gc-bench-approval groundcell)

# what DDS Security costs one hop and a participant's start-up, plain and secure in the same run
add_executable(gc-bench-secure secure_latency.cpp)
target_link_libraries(gc-bench-secure PRIVATE gc_bench_pingpong gc_bench_operator gc_pki groundcell::bus)

# what a gate spends on a record besides its core, in process: CDR, JSON, lineage and replay hashes,
# against SHA-256 of the record's CDR bytes
add_executable(gc-bench-records record_costs.cpp)
target_link_libraries(gc-bench-records PRIVATE gc_bench_pingpong groundcell::core fastrtps)
