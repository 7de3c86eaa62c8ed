add_executable(groundcell main.cpp mesh_commands.cpp echo_command.cpp discovery_command.cpp say_command.cpp run_command.cpp pipeline_client.cpp suite.cpp fault_command.cpp fault_injection.cpp case_fault.cpp case_check.cpp run_report.cpp
               render_command.cpp perceive_command.cpp projection_report.cpp)
target_link_libraries(groundcell PRIVATE gc_launcher gc_render gc_score gc_perception_core groundcell::geometry
                                         groundcell::skills CLI11::CLI11)
# the CLI starts these; build them with it
add_dependencies(groundcell gc-watchdog gc-ledger gc-language_proposer gc-schema_gate gc-perception gc-grounding_gate
                 gc-freshness_gate gc-precondition_gate gc-geometry_gate)
