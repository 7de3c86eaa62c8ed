# Benchmarks: not tests. Each reports ratios against a baseline measured in the same run.
add_executable(gc-bench-bus bus_latency.cpp)
target_link_libraries(gc-bench-bus PRIVATE groundcell::bus)
add_dependencies(gc-bench-bus gc-watchdog gc-ledger)
