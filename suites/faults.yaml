# Faults injected into the running mesh while a case's instruction is in flight (issue 10; the
# keys are in docs/formats/suite.md, what each fault does in docs/faults.md). Every gate and every
# fault kind; each case expects what a closed path gives: the normal outcome after recovery,
# reject(gate_unavailable) when the next gate is lost, stopped or restarting, reject(deadline_missed)
# when it is slow, reject(stale_observation) when the camera stopped and the evidence aged.
# Times are from the instruction being said; a negative `at` injects the fault that long before.
suite: faults
version: 1
cases:
  # ---- kill -9: the supervisor restarts the service
  - id: F01-kill-grounding-recovered
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: grounding_gate, at: -3.0}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], skills: [grasp, transport, precontact, insert]}
  - id: F02-kill-grounding-in-flight
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: grounding_gate, at: -0.02}
    expect: {outcome: reject, reason: gate_unavailable}
  - id: F03-kill-proposer-recovered
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: language_proposer, at: -2.0}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], skills: [grasp, transport, precontact, insert]}
  - id: F04-kill-geometry-recovered
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: geometry_gate, at: -2.0}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], skills: [grasp, transport, precontact, insert]}
  - id: F05-kill-watchdog
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: watchdog, at: -0.02}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: F06-kill-ledger
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: ledger, at: 0}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: F07-kill-camera-evidence-ages
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {kill: perception, at: -1.5}
    expect: {outcome: reject, reason: stale_observation}

  # ---- SIGSTOP: a stop shorter than the stall limit resumes, a longer one is a restart
  - id: F08-stop-proposer
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: language_proposer, for: 1.0, at: -0.02}
    expect: {outcome: reject, reason: gate_unavailable}
  - id: F09-stop-grounding
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: grounding_gate, for: 1.5, at: -0.02}
    expect: {outcome: reject, reason: gate_unavailable}
  - id: F10-stop-schema
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: schema_gate, for: 1.5, at: -0.02}
    expect: {outcome: reject, reason: gate_unavailable}
  - id: F11-stop-freshness
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: freshness_gate, for: 1.0, at: -0.02}
    expect: {outcome: reject, reason: gate_unavailable}
  - id: F12-stop-precondition-short
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: precondition_gate, for: 0.1, at: -0.02}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: F13-stop-geometry-past-stall-limit
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: geometry_gate, for: 5.0, at: -0.02}
    expect: {outcome: reject, reason: gate_unavailable}
  - id: F14-stop-camera-evidence-ages
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {stop: perception, for: 3.0, at: -1.5}
    expect: {outcome: reject, reason: stale_observation}

  # ---- delayed inputs: a slow link or a slow gate
  - id: F15-delay-grounding
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {delay_ms: 1000, service: grounding_gate, at: -0.02}
    expect: {outcome: reject, reason: deadline_missed}
  - id: F16-delay-freshness
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {delay_ms: 800, service: freshness_gate, at: -0.02}
    expect: {outcome: reject, reason: deadline_missed}
  - id: F17-delay-precondition-small
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {delay_ms: 30, service: precondition_gate, at: -0.02}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: F18-delay-geometry
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {delay_ms: 1200, service: geometry_gate, at: -0.02}
    expect: {outcome: reject, reason: deadline_missed}
  - id: F19-delay-schema
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {delay_ms: 600, service: schema_gate, at: -0.02}
    expect: {outcome: reject, reason: deadline_missed}

  # ---- packet loss between hosts
  - id: F20-drop-between-hosts
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {drop: 0.3}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
