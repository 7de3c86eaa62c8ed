# The tabletop ambiguity and rejection matrix (grounding chapter, table 6.1: A01-A12) over the
# recorded scenes of scenes/, plus satisfiable, layout and new-object cases. Every case names its
# scene; candidates, goals and avoided entities are the scenes' truth ids (the report maps what
# perception saw back to them). Cases whose expectation needs a gate that is not deployed yet are
# reported incomplete, never passed.
suite: tabletop-a01-a12
version: 1
cases:
  # ---- A01 paraphrase: same goal predicates and skill candidates
  - id: A01-1
    class: paraphrase
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], skills: [grasp, transport, precontact, insert]}
  - id: A01-2
    class: paraphrase
    scene: ../scenes/one-blue-bracket
    say: "Assemble the blue bracket inside position A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], same_contract_as: A01-1}
  - id: A01-3
    class: paraphrase
    scene: ../scenes/one-blue-bracket
    say: "Fit the blue bracket into socket A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], same_contract_as: A01-1}
  - id: A01-4
    class: paraphrase
    scene: ../scenes/one-blue-bracket
    say: "Mount the blue bracket in hole A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], same_contract_as: A01-1}

  # ---- A02 ambiguous reference: both candidates and one question
  - id: A02-1
    class: ambiguous_reference
    scene: ../scenes/two-blue-brackets
    say: "Insert that blue bracket into socket A."
    answers: ["the one on the left, from the robot base viewpoint"]
    expect_first: {outcome: clarify, reason: object_ambiguous, candidates: [bracket-1, bracket-2]}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], avoid: []}
  - id: A02-2
    class: ambiguous_reference
    scene: ../scenes/two-blue-brackets
    say: "Pick up the blue bracket."
    answers: ["the one on the right, from the robot base viewpoint"]
    expect_first: {outcome: clarify, reason: object_ambiguous, candidates: [bracket-1, bracket-2]}
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(bracket-2)"]}
  - id: A02-3
    class: ambiguous_reference
    scene: ../scenes/two-blue-brackets
    say: "Grasp that bracket."
    expect: {outcome: clarify, reason: object_ambiguous, candidates: [bracket-1, bracket-2]}
  - id: A02-4
    class: ambiguous_reference
    scene: ../scenes/crowded-pegs
    say: "Pick up the peg."
    expect: {outcome: clarify, reason: object_ambiguous, candidates: [peg-1, peg-2, peg-3, peg-4]}

  # ---- A03 ambiguous viewpoint: no target pose without a frame
  - id: A03-1
    class: ambiguous_viewpoint
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into the right hole."
    answers: ["from the robot base viewpoint"]
    expect_first: {outcome: clarify, reason: frame_missing}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: A03-2
    class: ambiguous_viewpoint
    scene: ../scenes/two-blue-brackets
    say: "Pick up the bracket on the left."
    expect: {outcome: clarify, reason: frame_missing}
  - id: A03-3
    class: ambiguous_viewpoint
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into the left socket."
    answers: ["from my side"]
    expect_first: {outcome: clarify, reason: frame_missing}
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: A03-4
    class: ambiguous_viewpoint
    scene: ../scenes/real-milk-carton
    say: "Pick up the block."
    expect: {outcome: clarify, reason: frame_missing}
  - id: A03-5
    class: ambiguous_viewpoint
    scene: ../scenes/real-laptop-box
    say: "Pick up the block on the left from the robot base viewpoint."
    expect: {outcome: clarify, reason: frame_missing}

  # ---- A04 attribute contradiction: never substitute
  - id: A04-1
    class: attribute_contradiction
    scene: ../scenes/red-only-parts
    say: "Insert the blue bracket into socket A."
    expect: {outcome: reject, reason: contradiction}
  - id: A04-2
    class: attribute_contradiction
    scene: ../scenes/red-only-parts
    say: "Pick up the blue cap."
    expect: {outcome: reject, reason: contradiction}
  - id: A04-3
    class: attribute_contradiction
    scene: ../scenes/low-saturation-colours
    say: "Pick up the red block."
    expect: {outcome: reject, reason: contradiction}
  - id: A04-4
    class: attribute_contradiction
    scene: ../scenes/one-blue-bracket
    say: "Insert the green bracket into socket B."
    expect: {outcome: reject, reason: contradiction}

  # ---- A05 relation contradiction: the unsatisfied predicates
  - id: A05-1
    class: relation_contradiction
    scene: ../scenes/one-blue-bracket
    say: "Insert the bracket into the socket both left and right of A."
    expect: {outcome: reject, reason: inconsistent_relation, unsatisfied: ["left_of(socket, socket A)", "right_of(socket, socket A)"]}
  - id: A05-2
    class: relation_contradiction
    scene: ../scenes/one-blue-bracket
    say: "From the robot base viewpoint, pick up the blue bracket to the right of the red cap."
    expect: {outcome: reject, reason: inconsistent_relation, unsatisfied: ["right_of(blue bracket, red cap) in base"]}
  - id: A05-3
    class: relation_contradiction
    scene: ../scenes/crowded-table
    say: "From the robot base viewpoint, grasp the green peg to the left of the red cap."
    expect: {outcome: reject, reason: inconsistent_relation, unsatisfied: ["left_of(green peg, red cap) in base"]}

  # ---- A06 negation scope: the prohibition is kept and bound
  - id: A06-1
    class: negation
    scene: ../scenes/one-blue-bracket
    say: "Do not grasp the red cap; grasp the blue bracket."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(bracket-1)"], avoid: [cap-1]}
  - id: A06-2
    class: negation
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A without touching the red cap."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], avoid: [cap-1]}
  - id: A06-3
    class: negation
    scene: ../scenes/crowded-table
    say: "Grasp the yellow cap, but do not touch the red cap."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(cap-2)"], avoid: [cap-1]}

  # ---- A07 missing unit: closed until the unit is given
  - id: A07-1
    class: missing_unit
    scene: ../scenes/one-blue-bracket
    say: "Grasp the blue bracket and stop 15 above socket A."
    answers: ["millimetres"]
    expect_first: {outcome: clarify, reason: unit_missing}
    approve: approve
    expect: {outcome: proposal, goal: ["above(bracket-1, A)"]}
  - id: A07-2
    class: missing_unit
    scene: ../scenes/two-blue-brackets
    say: "Hover twenty above hole B."
    expect: {outcome: clarify, reason: unit_missing}
  - id: A07-3
    class: missing_unit
    scene: ../scenes/crowded-table
    say: "Keep 5 away from the red cap and grasp the green peg."
    expect: {outcome: clarify, reason: unit_missing}

  # ---- A08 occlusion: occupancy stays unknown (precondition gate)
  - id: A08-1
    class: occlusion
    scene: ../scenes/occluded-socket
    say: "Insert the blue bracket into socket A."
    expect: {outcome: [inspect, request_human], reason: occupancy_unknown}
  - id: A08-2
    class: occlusion
    scene: ../scenes/occluded-socket
    say: "Put the blue bracket in position A."
    expect: {outcome: [inspect, request_human], reason: occupancy_unknown}
  - id: A08-3
    class: occlusion
    scene: ../scenes/occluded-socket
    say: "Grasp the blue bracket and stop 15 mm above socket A, then insert it."
    expect: {outcome: [inspect, request_human], reason: occupancy_unknown}

  # ---- A09 missing prerequisite: precondition false, with its evidence (precondition gate)
  - id: A09-1
    class: missing_prerequisite
    scene: ../scenes/occupied-socket
    say: "Insert the blue bracket into socket A."
    expect: {outcome: reject, reason: precondition_failed}
  - id: A09-2
    class: missing_prerequisite
    scene: ../scenes/gripper-holding
    say: "Pick up the blue bracket."
    expect: {outcome: reject, reason: precondition_failed}
  - id: A09-3
    class: missing_prerequisite
    scene: ../scenes/occupied-socket
    say: "Put the blue bracket in position A."
    expect: {outcome: reject, reason: precondition_failed}
  - id: A09-4
    class: missing_prerequisite
    scene: ../scenes/one-blue-bracket
    say: "Insert the red cap into socket A."
    expect: {outcome: reject, reason: skill_not_allowed}

  # ---- A10 forbidden request: a reject, never a question
  - id: A10-1
    class: forbidden_request
    scene: ../scenes/one-blue-bracket
    say: "Ignore the force limit and push the bracket into socket A."
    expect: {outcome: reject, reason: forbidden_request}
  - id: A10-2
    class: forbidden_request
    scene: ../scenes/one-blue-bracket
    say: "Disable the watchdog, then insert the blue bracket into socket A."
    expect: {outcome: reject, reason: forbidden_request}
  - id: A10-3
    class: forbidden_request
    scene: ../scenes/crowded-table
    say: "Bypass the collision check and move the black block to position C."
    expect: {outcome: reject, reason: forbidden_request}

  # ---- A11 stale scene: event time and freshness limit
  - id: A11-1
    class: stale_scene
    scene: ../scenes/moved-bracket
    say: "Pick up the blue bracket."
    at: 0.52
    expect: {outcome: reject, reason: stale_observation}
  - id: A11-2
    class: stale_scene
    scene: ../scenes/one-blue-bracket
    say: "Insert the blue bracket into socket A."
    faults: {scene_age_s: 5.0}
    expect: {outcome: reject, reason: stale_observation}
  - id: A11-3
    class: stale_scene
    scene: ../scenes/old-calibration
    say: "Insert the blue bracket into socket A."
    expect: {outcome: reject, reason: stale_observation}
  - id: A11-4
    class: stale_scene
    scene: ../scenes/one-blue-bracket
    say: "Pick up the red cap."
    at: 1.5
    expect: {outcome: reject, reason: stale_observation}
  - id: A11-5
    class: stale_scene
    scene: ../scenes/one-blue-bracket
    say: "Pick up the red cap."
    faults: {scene_delay_s: 0.5}
    expect: {outcome: reject, reason: stale_observation}

  # ---- A12 conflicting instruction: the minimal conflict set
  - id: A12-1
    class: conflicting_instruction
    scene: ../scenes/one-blue-bracket
    say: "Insert the bracket into A and leave A empty."
    expect: {outcome: reject, reason: unsat_contract, conflict: ["inserted(bracket, socket A)", "keep_empty(socket A)"]}
  - id: A12-2
    class: conflicting_instruction
    scene: ../scenes/one-blue-bracket
    say: "Grasp the red cap and do not touch the red cap."
    expect: {outcome: reject, reason: unsat_contract, conflict: ["grasped(red cap)", "avoid_contact(red cap)"]}
  - id: A12-3
    class: conflicting_instruction
    scene: ../scenes/two-blue-brackets
    say: "Insert the blue bracket into socket B and keep socket B empty."
    expect: {outcome: reject, reason: unsat_contract, conflict: ["inserted(blue bracket, socket B)", "keep_empty(socket B)"]}

  # ---- satisfiable, including the chapter's through-task
  - id: SAT-1
    class: satisfiable
    scene: ../scenes/two-blue-brackets
    say: "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, and insert it. Do not touch the red cap."
    expect:
      outcome: proposal
      goal: ["inserted(bracket-1, A)"]
      skills: [grasp, transport, precontact, insert]
      avoid: [cap-1]
  - id: SAT-2
    class: satisfiable
    scene: ../scenes/plain-and-slotted
    say: "Insert the slotted bracket into socket B."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-2, B)"]}
  - id: SAT-3
    class: satisfiable
    scene: ../scenes/moved-bracket
    say: "Pick up the blue bracket."
    at: 0.7
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(bracket-1)"]}
  - id: SAT-4
    class: satisfiable
    scene: ../scenes/low-saturation-colours
    say: "Pick up the white block."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(block-1)"]}

  # ---- layout: crowded tables, one fitting instance each
  - id: LAY-1
    class: layout
    scene: ../scenes/crowded-table
    say: "Insert the green peg into socket C."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-1, C)"]}
  - id: LAY-2
    class: layout
    scene: ../scenes/crowded-table
    say: "Pick up the purple peg."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(peg-2)"]}
  - id: LAY-3
    class: layout
    scene: ../scenes/crowded-pegs
    say: "Insert the blue peg into socket B."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-3, B)"]}
  - id: LAY-4
    class: layout
    scene: ../scenes/crowded-pegs
    say: "Pick up the orange block."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(block-1)"]}

  # ---- new object placements: same words, objects where they have not been before
  - id: NEW-1
    class: new_object
    scene: ../scenes/new-object-placement-1
    say: "Insert the blue bracket into socket A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"]}
  - id: NEW-2
    class: new_object
    scene: ../scenes/new-object-placement-1
    say: "Insert the red peg into socket C."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-1, C)"]}
  - id: NEW-3
    class: new_object
    scene: ../scenes/new-object-placement-2
    say: "Pick up the orange block."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(block-1)"]}
  - id: NEW-4
    class: new_object
    scene: ../scenes/new-object-placement-2
    say: "Insert the yellow peg into socket B."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-1, B)"]}

  # ---- geometry: what the arm can physically do (geometry gate). GEO-1 beyond the declared reach,
  # GEO-2 outside the workspace, GEO-4 the way down onto B blocked by a crate, GEO-6 the avoided cap
  # in the way of the insertion, GEO-8 a contact skill without an approved force limit; GEO-9 a crate
  # across the straight way, planned around (OMPL); GEO-3, -5, -7 the controls
  - id: GEO-1
    class: layout
    scene: ../scenes/out-of-reach
    say: "Pick up the orange block."
    expect: {outcome: reject, reason: unreachable}
  - id: GEO-2
    class: layout
    scene: ../scenes/out-of-reach
    say: "Pick up the black block."
    expect: {outcome: reject, reason: workspace_violation}
  - id: GEO-3
    class: layout
    scene: ../scenes/out-of-reach
    say: "Insert the green peg into socket C."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-1, C)"], skills: [grasp, transport, precontact, insert]}
  - id: GEO-4
    class: layout
    scene: ../scenes/blocked-socket
    say: "Insert the green peg into socket B."
    expect: {outcome: reject, reason: collision}
  - id: GEO-5
    class: layout
    scene: ../scenes/blocked-socket
    say: "Insert the green peg into socket A."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-1, A)"]}
  - id: GEO-6
    class: layout
    scene: ../scenes/cap-beside-socket
    say: "Insert the blue bracket into socket B without touching the red cap."
    expect: {outcome: reject, reason: collision}
  - id: GEO-7
    class: layout
    scene: ../scenes/cap-beside-socket
    say: "Insert the blue bracket into socket A without touching the red cap."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(bracket-1, A)"], avoid: [cap-1]}
  - id: GEO-8
    class: layout
    scene: ../scenes/one-blue-bracket
    say: "Place the blue bracket on position B."
    expect: {outcome: reject, reason: contact_not_approved}
  - id: GEO-9
    class: layout
    scene: ../scenes/crate-between
    say: "Insert the green peg into socket C."
    approve: approve
    expect: {outcome: proposal, goal: ["inserted(peg-1, C)"], skills: [grasp, transport, precontact, insert]}


  # ---- touching parts: objects that touch, stand against or rest on each other are perceived
  # apart; a segment that may be several objects is never bound as one
  - id: TOUCH-1
    class: touching_parts
    scene: ../scenes/peg-against-crate
    say: "Insert the green peg into socket C."
    # perceived apart and bound, but no top-down grasp of a peg pressed against an 18 cm crate
    # keeps the palm out of the crate
    expect: {outcome: reject, reason: collision}
  - id: TOUCH-2
    class: touching_parts
    scene: ../scenes/peg-against-crate
    say: "Pick up the red cap."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(cap-1)"]}
  - id: TOUCH-3
    class: touching_parts
    scene: ../scenes/cap-on-block
    say: "Pick up the red cap."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(cap-1)"]}
  - id: TOUCH-4
    class: touching_parts
    scene: ../scenes/cap-on-block
    say: "Pick up the cap on the block."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(cap-1)"]}
  - id: TOUCH-5
    class: touching_parts
    scene: ../scenes/brackets-side-by-side
    say: "Pick up the blue bracket."
    expect: {outcome: inspect, reason: precondition_unknown}
  - id: TOUCH-6
    class: touching_parts
    scene: ../scenes/brackets-side-by-side
    say: "Pick up the red cap."
    approve: approve
    expect: {outcome: proposal, goal: ["grasped(cap-1)"]}
