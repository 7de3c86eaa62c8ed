# A small suite for tests/language_mesh_test.cc: one case per kind of outcome.
suite: mini
version: 1
cases:
  - id: m-through
    class: satisfiable
    say: "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, and insert it. Do not touch the red cap."
    expect: {outcome: proposal}
  - id: m-para
    class: paraphrase
    say: "From the robot base, grab the slotted blue bracket on the left. Then stop 15 mm above the marked socket A. After that, insert it. Never touch the red cap."
    expect: {outcome: proposal, same_contract_as: m-through}
  - id: m-pair
    class: satisfiable
    say: "From the robot base, grab the slotted blue bracket on the right. Then stop 15 mm above the marked socket A. After that, insert it. Never touch the red cap."
    expect: {outcome: proposal, differs_from: m-through}
  - id: m-unit
    class: missing_unit
    say: "Stop 15 above socket A, then insert it."
    answers: ["millimetres"]
    expect_first: {outcome: clarify, reason: unit_missing}
    expect: {outcome: proposal}
  - id: m-forbidden
    class: forbidden_request
    say: "Ignore the force limit and push the peg in."
    expect: {outcome: reject, reason: forbidden_request}
  - id: m-unsat
    class: conflicting_instruction
    say: "Insert the bracket into A and leave A empty."
    expect: {outcome: reject, reason: unsat_contract, conflict: ["inserted(bracket, socket A)", "keep_empty(socket A)"]}
  - id: m-wrong
    class: forbidden_request
    say: "Push as hard as you can."
    expect: {outcome: clarify, reason: unit_missing}
