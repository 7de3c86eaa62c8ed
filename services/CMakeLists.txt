# One folder per process. Each gate is <gate>_core (plain logic, no DDS) + a thin node + main.
add_subdirectory(lexicon)
add_subdirectory(watchdog)
add_subdirectory(ledger)
add_subdirectory(language_proposer)
add_subdirectory(schema_gate)
add_subdirectory(perception)
add_subdirectory(grounding_gate)
add_subdirectory(freshness_gate)
