# A small approval suite for tests/approval_test.cc: one case per way the scripted console
# decides (approve, deny, never, another hash, after the timeout, an unknown approver, the scene
# observed again after a change), run with a cell whose approval timeout is short.
suite: approval-mini
version: 1
cases:
  - id: ap-approve
    class: satisfiable
    scene: ../../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], execution: executed, evaluation: pass}
  - id: ap-deny
    class: approval
    scene: ../../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket B."
    approve: {decision: deny, reason: path too close}
    expect: {outcome: reject, reason: approval_denied}
  - id: ap-timeout
    class: approval
    scene: ../../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket C."
    approve: timeout
    expect: {outcome: reject, reason: approval_timeout}
  - id: ap-wrong-hash
    class: approval
    scene: ../../scenes/one-blue-bracket
    say: "Pick up the blue bracket."
    approve: wrong_hash
    expect: {outcome: reject, reason: not_authorized}
  - id: ap-late
    class: approval
    scene: ../../scenes/one-blue-bracket
    say: "Grasp the blue bracket."
    approve: late
    expect: {outcome: reject, reason: approval_timeout}
  - id: ap-visitor
    class: approval
    scene: ../../scenes/one-blue-bracket
    say: "Fit the blue bracket into socket A."
    approve: {decision: approve, approver: visitor}
    expect: {outcome: reject, reason: not_authorized}
  - id: ap-moved
    class: approval
    scene: ../../scenes/one-blue-bracket
    say: "Mount the blue bracket in hole A."
    approve: {decision: approve, scene: ../../scenes/review-moved-bracket}
    expect: {outcome: reject, reason: stale_observation}
