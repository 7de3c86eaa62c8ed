# Dialogues of issue 14, through the whole mesh (tests/language_mesh_test.cc): the answer lands on
# the reference its question was about, and a misspelt word is asked about, never corrected silently.
suite: dialogue
version: 1
cases:
  - id: d-objectless-first-clause
    class: ambiguous_reference
    scene: ../../scenes/crowded-pegs
    say: "Pause 12 mm above socket B, then insert the peg."
    answers: ["the green one"]
    expect_first: {outcome: clarify, reason: object_ambiguous, candidates: [peg-1, peg-2, peg-3, peg-4]}
    expect: {outcome: proposal, goal: ["inserted(peg-2, B)"]}
  - id: d-typo-yes
    class: misspelt_word
    scene: ../../scenes/language-one-each
    say: "Insert the peg into sokcet C."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal, goal: ["inserted(peg-1, C)"], same_contract_as: d-plain}
  - id: d-typo-other-word
    class: misspelt_word
    scene: ../../scenes/language-one-each
    say: "Grasp the brakcet."
    answers: ["no, I meant the cap"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal, goal: ["grasped(cap-1)"]}
  - id: d-typo-unanswered
    class: misspelt_word
    scene: ../../scenes/language-one-each
    say: "Grasp the brakcet."
    answers: ["hmm", "what?"]
    expect: {outcome: request_human, reason: schema_invalid}
  - id: d-plain
    class: satisfiable
    scene: ../../scenes/language-one-each
    say: "Take the peg and insert it into socket C."
    expect: {outcome: proposal, goal: ["inserted(peg-1, C)"]}
