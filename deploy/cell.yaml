# The services of one cell's mesh, one OS process each, started and supervised by `groundcell up`.
# Format: docs/formats/manifest.md. Gates join this list as their issues land.
manifest: default-cell
version: 1
heartbeat_period: 100 ms
stall_restart: 2 s          # a stopped service silent this long is killed and restarted (below the 3 s participant lease)
services:
  - name: watchdog
    exec: gc-watchdog
    nice: -5                    # the safety net gets the CPU first when the cell is overloaded
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: ledger
    exec: gc-ledger
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: language_proposer
    exec: gc-language_proposer
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: schema_gate
    exec: gc-schema_gate
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: perception
    exec: gc-perception
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: grounding_gate
    exec: gc-grounding_gate
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: freshness_gate
    exec: gc-freshness_gate
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: precondition_gate
    exec: gc-precondition_gate
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: geometry_gate
    exec: gc-geometry_gate
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: approval_gate
    exec: gc-approval_gate
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: controller_stub
    exec: gc-controller_stub
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
  - name: evaluator
    exec: gc-evaluator
    restart: always
    max_restarts: 20
    restart_backoff: 200 ms
    stop_timeout: 5 s
