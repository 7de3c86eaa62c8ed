# A small scene suite for tests/scene_mesh_test.cc: perception, grounding, freshness, precondition
# and geometry gates over rendered scenes, one case per kind of outcome.
suite: scenes-mini
version: 1
cases:
  - id: s-ambiguous
    class: ambiguous_reference
    scene: ../../scenes/two-blue-brackets
    say: "Insert that blue bracket into socket A."
    answers: ["the one on the left, from the robot base viewpoint"]
    expect_first: {outcome: clarify, reason: object_ambiguous, candidates: [bracket-1, bracket-2]}
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: s-occupied
    class: missing_prerequisite
    scene: ../../scenes/occupied-socket
    say: "Insert the blue bracket into socket A."
    expect: {outcome: reject, reason: precondition_failed}
  - id: s-contradiction
    class: attribute_contradiction
    scene: ../../scenes/red-only-parts
    say: "Insert the blue bracket into socket A."
    expect: {outcome: reject, reason: contradiction}
  - id: s-moved
    class: stale_scene
    scene: ../../scenes/moved-bracket
    say: "Pick up the blue bracket."
    at: 0.52
    expect: {outcome: reject, reason: stale_observation}
  - id: s-late
    class: stale_scene
    scene: ../../scenes/one-blue-bracket
    say: "Pick up the red cap."
    faults: {scene_delay_s: 0.5}
    expect: {outcome: reject, reason: stale_observation}
  - id: s-uncalibrated
    class: ambiguous_viewpoint
    scene: ../../scenes/real-milk-carton
    say: "Pick up the block."
    expect: {outcome: clarify, reason: frame_missing}
