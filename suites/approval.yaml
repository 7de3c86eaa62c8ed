# Approval: the person at the console between a projection and the robot (docs/approval.md),
# here the scripted console of `groundcell run`. A projection is sent only for an approval of the
# exact content shown, by one of the cell's approvers, within the approval timeout (30 s in the
# default cell), while the evidence still holds; everything else fails closed. Two cases wait
# the whole timeout (timeout, late).
suite: approval
version: 1
cases:
  - id: APR-0
    class: satisfiable
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], skills: [grasp, transport, precontact, insert], execution: executed, evaluation: pass}
  - id: APR-1
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    approve: {decision: deny, reason: wrong target}
    expect: {outcome: reject, reason: approval_denied}
  - id: APR-2
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket B."
    approve: timeout
    expect: {outcome: reject, reason: approval_timeout}
  - id: APR-3
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket C."
    approve: wrong_hash
    expect: {outcome: reject, reason: not_authorized}
  - id: APR-4
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Pick up the blue bracket."
    approve: late
    expect: {outcome: reject, reason: approval_timeout}
  - id: APR-5
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into hole A."
    approve: {decision: approve, approver: visitor}
    expect: {outcome: reject, reason: not_authorized}
  - id: APR-6
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Fit the blue bracket into socket A."
    approve: {decision: approve, scene: ../scenes/review-moved-bracket}
    expect: {outcome: reject, reason: stale_observation}
  - id: APR-7
    class: approval
    scene: ../scenes/one-blue-bracket
    say: "Mount the blue bracket in hole A."
    approve: {decision: approve, after: 1.5 s}
    expect: {outcome: reject, reason: stale_observation}

  # ---- execution faults: the controller stub's step fails or overruns its deadline; the step's
  # declared fallback (retreat) runs and the execution ends failed
  - id: EXE-1
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket B."
    approve: approve
    faults: {exec_fail: 4}
    expect: {outcome: proposal, execution: failed, evaluation: fail}
  - id: EXE-2
    class: fault
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket C."
    approve: approve
    faults: {exec_overrun: 2}
    expect: {outcome: proposal, execution: failed, evaluation: fail}
