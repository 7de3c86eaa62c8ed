# Benchmarks: not tests. Each reports ratios against a baseline measured in the same run.
# gc_bench_pingpong: the raw Fast DDS ping-pong (the baseline), its echo process and the summary.
add_library(gc_bench_pingpong STATIC pingpong.cpp)
target_include_directories(gc_bench_pingpong PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_bench_pingpong PUBLIC groundcell::core groundcell::qos fastrtps)

add_executable(gc-bench-bus bus_latency.cpp)
target_link_libraries(gc-bench-bus PRIVATE gc_bench_pingpong groundcell::bus)
add_dependencies(gc-bench-bus gc-watchdog gc-ledger)

# the language proposer and the schema gate as processes: latency per outcome and throughput
add_executable(gc-bench-gates gate_latency.cpp)
target_link_libraries(gc-bench-gates PRIVATE gc_bench_pingpong groundcell::bus)
add_dependencies(gc-bench-gates gc-language_proposer gc-schema_gate)
