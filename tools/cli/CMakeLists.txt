# faults injected into a running mesh (kill, stop, delay): the CLI and the chaos bench
add_library(gc_fault STATIC fault_injection.cpp link_loss.cpp)
target_include_directories(gc_fault PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_fault PUBLIC gc_launcher groundcell::core)

add_executable(groundcell main.cpp mesh_commands.cpp echo_command.cpp recording_commands.cpp receipt.cpp bundle.cpp html_report.cpp replay_command.cpp discovery_command.cpp say_command.cpp run_command.cpp pipeline_client.cpp suite.cpp fault_command.cpp case_fault.cpp case_check.cpp run_report.cpp
               render_command.cpp perceive_command.cpp evaluate_command.cpp projection_report.cpp console_command.cpp pki_command.cpp client_identity.cpp)
target_link_libraries(groundcell PRIVATE gc_console gc_web_console gc_pki gc_fault gc_launcher gc_render gc_score gc_perception_eval gc_perception_core groundcell::geometry
                                         groundcell::skills groundcell::ledger_core groundcell::lexicon CLI11::CLI11)
# the CLI starts these; build them with it
add_dependencies(groundcell gc-watchdog gc-ledger gc-language_proposer gc-schema_gate gc-perception gc-grounding_gate
                 gc-freshness_gate gc-precondition_gate gc-geometry_gate gc-approval_gate gc-controller_stub gc-evaluator)
