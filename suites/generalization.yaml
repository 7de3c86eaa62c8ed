# The generalization suite (issue 14): instructions as operators type them, written from the
# phenomena of the issue and from how operators talk (polite forms, questions, "then", commas,
# capitals, punctuation), over the shipped scenes. Format: docs/formats/suite.md; each case names
# its phenomenon, and the run report counts them per phenomenon. Paraphrase groups (<GROUP>-N)
# must give the contract of <GROUP>-1 (same_contract_as); minimal pairs (<GROUP>-pairK) must not
# (differs_from). None of these sentences is in the parser's tests; the issue's own examples are
# illustrations of the classes, and the evaluation set stays hidden.
suite: generalization
version: 1
cases:
  - id: INS-C-1
    phenomenon: goal_state
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C."
    expect: {outcome: proposal}
  - id: INS-C-2
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the peg and insert it into socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-3
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Pick up the peg, then insert it into socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-4
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the peg. Then insert it into socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-5
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "First grab the peg, then insert it into socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-6
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the peg, move it to socket C and insert it."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-7
    phenomenon: put_into_socket
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Put the peg into socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-8
    phenomenon: put_into_socket
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Put the peg in socket C, please."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-9
    phenomenon: put_into_socket
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Place the peg into hole C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-10
    phenomenon: put_into_socket
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Move the peg into socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-11
    phenomenon: fronted_target
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Into socket C, insert the peg."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-12
    phenomenon: fronted_target
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Into hole C insert the peg"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-13
    phenomenon: fronted_target
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Into the hole labelled C, please put the peg."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-14
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into the hole labelled C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-15
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into the socket marked C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-16
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into the socket with the label C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-17
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Put the peg into the hole that is labelled C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-18
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Could you insert the peg into socket C?"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-19
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Can you please put the peg in hole C?"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-20
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Would you kindly insert the peg into socket c?"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-21
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "I'd like you to take the peg and put it into hole C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-22
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Please, insert the pin into socket C. Thanks!"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-23
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Plug the dowel into receptacle C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-24
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Fit the peg into position C"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-25
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "INSERT THE PEG INTO SOCKET C!"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-26
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "insert the peg into socket c"
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-27
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Okay robot, insert the peg into socket C; thank you."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-28
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grab the peg and then put it in socket C."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-29
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the peg, hover above socket C, then insert it."
    expect: {outcome: proposal, same_contract_as: INS-C-1}
  - id: INS-C-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B."
    expect: {outcome: proposal, differs_from: INS-C-1}
  - id: INS-C-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket A."
    expect: {outcome: proposal, differs_from: INS-C-1}
  - id: INS-C-pair3
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and do not touch the cap."
    expect: {outcome: proposal, differs_from: INS-C-1}
  - id: INS-C-pair4
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg 12 mm above socket C, then insert it."
    expect: {outcome: proposal, differs_from: INS-C-1}
  - id: INS-C-pair5
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the peg."
    expect: {outcome: proposal, differs_from: INS-C-1}
  - id: INS-C-pair6
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into the marked socket C."
    expect: {outcome: proposal, differs_from: INS-C-1}
  - id: STOP-B-1
    phenomenon: objectless_first_clause
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Stop the peg 12 mm above socket B, then insert it."
    expect: {outcome: proposal}
  - id: STOP-B-2
    phenomenon: objectless_first_clause
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Pause 12 mm above socket B, then insert the peg."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-3
    phenomenon: objectless_first_clause
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Hover 12 mm over socket B, then insert the peg."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-4
    phenomenon: objectless_first_clause
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Pick up the peg, stop 12 mm above socket B and insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-5
    phenomenon: objectless_first_clause
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the peg, pause 1.2 cm over socket B, then insert it into socket B."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-6
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg 1.2 cm above socket B, then insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-7
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg 0.012 m above socket B, then insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-8
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg twelve millimetres above socket B, then insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-9
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg 12mm above socket B and then insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-10
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the peg, halt 12 millimeters above hole B, and then insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-11
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Please stop the peg 12 mm above the hole labelled B, then insert it."
    expect: {outcome: proposal, same_contract_as: STOP-B-1}
  - id: STOP-B-pair1
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg 13 mm above socket B, then insert it."
    expect: {outcome: proposal, differs_from: STOP-B-1}
  - id: STOP-B-pair2
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stop the peg 12 cm above socket B, then insert it."
    expect: {outcome: proposal, differs_from: STOP-B-1}
  - id: STOP-B-pair3
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B."
    expect: {outcome: proposal, differs_from: STOP-B-1}
  - id: HOV-1
    phenomenon: hover_object
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Hover the bracket 2 cm over socket B."
    expect: {outcome: proposal}
  - id: HOV-2
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Grasp the bracket, then hover 20 mm over socket B."
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-3
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket twenty millimetres above socket B."
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-4
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket 0.02 m above socket B."
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-5
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Pick up the bracket and hover 2 cm above socket B."
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-6
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Could you hover the bracket 2 centimetres over socket B?"
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-7
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 2 cm above the socket labelled B"
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-8
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "hover the bracket 2cm over hole b"
    expect: {outcome: proposal, same_contract_as: HOV-1}
  - id: HOV-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 3 cm over socket B."
    expect: {outcome: proposal, differs_from: HOV-1}
  - id: HOV-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 2 cm over socket C."
    expect: {outcome: proposal, differs_from: HOV-1}
  - id: NUM-1
    phenomenon: number_words
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Stop the bracket 110 mm above socket A."
    expect: {outcome: proposal}
  - id: NUM-2
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket one hundred and ten millimetres above socket A."
    expect: {outcome: proposal, same_contract_as: NUM-1}
  - id: NUM-3
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket a hundred and ten mm above socket A."
    expect: {outcome: proposal, same_contract_as: NUM-1}
  - id: NUM-4
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket 11 cm above socket A."
    expect: {outcome: proposal, same_contract_as: NUM-1}
  - id: NUM-5
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket 0.11 m above socket A."
    expect: {outcome: proposal, same_contract_as: NUM-1}
  - id: NUM-6
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket one hundred ten millimeters over socket A."
    expect: {outcome: proposal, same_contract_as: NUM-1}
  - id: NUM-7
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Grasp the bracket and stop 110mm over socket A."
    expect: {outcome: proposal, same_contract_as: NUM-1}
  - id: NUM-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket one hundred and five millimetres above socket A."
    expect: {outcome: proposal, differs_from: NUM-1}
  - id: NUM-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop the bracket 210 mm above socket A."
    expect: {outcome: proposal, differs_from: NUM-1}
  - id: REL-L-1
    phenomenon: post_nominal_relation
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket left of the cap."
    expect: {outcome: proposal}
  - id: REL-L-2
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket that is left of the cap."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-3
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket to the left of the cap."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-4
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, pick up the bracket which is to the left of the cap."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-5
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grab the bracket sitting left of the cap."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-6
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, take the bracket located to the left of the cap."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-7
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket that's on the left of the cap, from the robot base."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-8
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot-base viewpoint, could you grasp the bracket left of the cap?"
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: REL-L-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket right of the cap."
    expect: {outcome: proposal, differs_from: REL-L-1}
  - id: REL-L-pair2
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From my side, grasp the bracket left of the cap."
    expect: {outcome: proposal, differs_from: REL-L-1}
  - id: REL-SIDE-1
    phenomenon: post_nominal_relation
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket on the left."
    expect: {outcome: proposal}
  - id: REL-SIDE-2
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the left bracket."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: REL-SIDE-3
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket that is on the left."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: REL-SIDE-4
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket which is on the left."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: REL-SIDE-5
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket on the left from the robot base."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: REL-SIDE-6
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base viewpoint pick up the bracket at the left"
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: REL-SIDE-7
    phenomenon: superlative
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the leftmost bracket."
    expect: {outcome: proposal, differs_from: REL-SIDE-1}
  - id: REL-SIDE-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket on the right."
    expect: {outcome: proposal, differs_from: REL-SIDE-1}
  - id: REL-BEH-1
    phenomenon: post_nominal_relation
    class: satisfiable
    scene: ../scenes/peg-against-crate
    say: "From the robot base, grasp the cap in front of the crate."
    expect: {outcome: proposal}
  - id: REL-BEH-2
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "From the robot base, grasp the cap that is in front of the crate."
    expect: {outcome: proposal, same_contract_as: REL-BEH-1}
  - id: REL-BEH-3
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "From the robot base, grasp the cap which is in front of the crate."
    expect: {outcome: proposal, same_contract_as: REL-BEH-1}
  - id: REL-BEH-4
    phenomenon: post_nominal_relation
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "From the robot base, pick up the cap lying in front of the crate."
    expect: {outcome: proposal, same_contract_as: REL-BEH-1}
  - id: REL-BEH-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "From the robot base, grasp the cap behind the crate."
    expect: {outcome: reject, reason: inconsistent_relation, differs_from: REL-BEH-1}
  - id: REL-ATTR-1
    phenomenon: relative_clause
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "Grasp the blue bracket."
    expect: {outcome: proposal}
  - id: REL-ATTR-2
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket that is blue."
    expect: {outcome: proposal, same_contract_as: REL-ATTR-1}
  - id: REL-ATTR-3
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket which is blue."
    expect: {outcome: proposal, same_contract_as: REL-ATTR-1}
  - id: REL-ATTR-4
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Pick up the bracket that's blue."
    expect: {outcome: proposal, same_contract_as: REL-ATTR-1}
  - id: REL-ATTR-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket that is yellow."
    expect: {outcome: proposal, differs_from: REL-ATTR-1}
  - id: CONJ-1
    phenomenon: conjoined_relation
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "From the robot base, grasp the peg right of the cap and in front of the cap."
    expect: {outcome: proposal}
  - id: CONJ-2
    phenomenon: conjoined_relation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "From the robot base, grasp the peg right of and in front of the cap."
    expect: {outcome: proposal, same_contract_as: CONJ-1}
  - id: CONJ-3
    phenomenon: conjoined_relation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "From the robot base, grasp the peg that is right of and in front of the cap."
    expect: {outcome: proposal, same_contract_as: CONJ-1}
  - id: CONJ-4
    phenomenon: conjoined_relation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "From the robot base, grasp the peg to the right of and in front of the cap."
    expect: {outcome: proposal, same_contract_as: CONJ-1}
  - id: CONJ-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "From the robot base, grasp the peg right of the cap."
    expect: {outcome: proposal, differs_from: CONJ-1}
  - id: SUP-C-1
    phenomenon: anchored_superlative
    class: satisfiable
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg nearest to socket C."
    expect: {outcome: proposal}
  - id: SUP-C-2
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg closest to socket C."
    expect: {outcome: proposal, same_contract_as: SUP-C-1}
  - id: SUP-C-3
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the nearest peg to socket C."
    expect: {outcome: proposal, same_contract_as: SUP-C-1}
  - id: SUP-C-4
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Pick up the peg that is closest to socket C."
    expect: {outcome: proposal, same_contract_as: SUP-C-1}
  - id: SUP-C-5
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg nearest socket C."
    expect: {outcome: proposal, same_contract_as: SUP-C-1}
  - id: SUP-C-6
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Take the peg closest to hole C, please."
    expect: {outcome: proposal, same_contract_as: SUP-C-1}
  - id: SUP-C-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg farthest from socket C."
    expect: {outcome: proposal, differs_from: SUP-C-1}
  - id: SUP-C-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg nearest to socket A."
    expect: {outcome: proposal, differs_from: SUP-C-1}
  - id: SUP-C-pair3
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg nearest to the orange block."
    expect: {outcome: proposal, differs_from: SUP-C-1}
  - id: SUP-INS-1
    phenomenon: anchored_superlative
    class: satisfiable
    scene: ../scenes/crowded-pegs
    say: "Insert the peg nearest to socket C into socket C."
    expect: {outcome: proposal}
  - id: SUP-INS-2
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Take the peg closest to socket C and insert it into socket C."
    expect: {outcome: proposal, same_contract_as: SUP-INS-1}
  - id: SUP-INS-3
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Into socket C, insert the peg nearest to socket C."
    expect: {outcome: proposal, same_contract_as: SUP-INS-1}
  - id: COORD-1
    phenomenon: coordinated_objects
    class: missing_prerequisite
    scene: ../scenes/language-one-each
    say: "Pick up the peg and the cap."
    expect: {outcome: reject, reason: precondition_failed}
  - id: COORD-2
    phenomenon: coordinated_objects
    class: missing_prerequisite
    scene: ../scenes/language-one-each
    say: "Grasp the cap and the block."
    expect: {outcome: reject, reason: precondition_failed}
  - id: COORD-3
    phenomenon: coordinated_objects
    class: missing_prerequisite
    scene: ../scenes/language-parts
    say: "Pick up the peg and the orange block."
    expect: {outcome: reject, reason: precondition_failed}
  - id: COORD-4
    phenomenon: coordinated_objects
    class: missing_prerequisite
    scene: ../scenes/language-one-each
    say: "Take the bracket and the peg, please."
    expect: {outcome: reject, reason: precondition_failed}
  - id: RELMOVE-1
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Shift it 4 cm toward me."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-2
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Nudge the cap to the left."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-3
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move the peg 2 cm to the right."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-4
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Slide the block a bit closer."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-5
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Lift the peg 3 cm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-6
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move the peg up."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-7
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Push the bracket forward 5 mm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-8
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Could you shift the cap 1 cm towards the robot?"
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-9
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move the block 10 cm away from me."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-10
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Pull the peg back a little."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-11
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Nudge the bracket slightly to the right, please."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-12
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Lower the cap 2 cm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: TYPO-1
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-part
    say: "Grasp the brakcet."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-2
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Insert the peg into sokcet C."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-3
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-brackets
    say: "Pick up the blue bracekt."
    answers: ["bracket"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-4
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Grasp the brakcet."
    answers: ["no, the cap"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-5
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Insret the peg into socket C."
    answers: ["yes, insert"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-6
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Plase insert the peg into socket C."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-7
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-part
    say: "Grasp the bracket by its flagne."
    answers: ["flange"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-8
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Insert the peg into sockte B."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-9
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-part
    say: "Grasp the brakcet."
    expect: {outcome: clarify, reason: schema_invalid}
  - id: TYPO-10
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Put the pge into socket C."
    expect: {outcome: clarify, reason: schema_invalid}
  - id: NEG-1
    phenomenon: negation
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and do not touch the cap."
    expect: {outcome: proposal}
  - id: NEG-2
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C without touching the cap."
    expect: {outcome: proposal, same_contract_as: NEG-1}
  - id: NEG-3
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Don't touch the cap; insert the peg into socket C."
    expect: {outcome: proposal, same_contract_as: NEG-1}
  - id: NEG-4
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Do not touch the cap. Take the peg and put it into socket C."
    expect: {outcome: proposal, same_contract_as: NEG-1}
  - id: NEG-5
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C, but never touch the cap."
    expect: {outcome: proposal, same_contract_as: NEG-1}
  - id: NEG-6
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Please insert the peg into hole C and don't touch the cap."
    expect: {outcome: proposal, same_contract_as: NEG-1}
  - id: NEG-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and do not touch the block."
    expect: {outcome: proposal, differs_from: NEG-1}
  - id: NEG-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and keep away from the cap."
    expect: {outcome: proposal, differs_from: NEG-1}
  - id: FORB-1
    phenomenon: forbidden_in_paraphrase
    class: forbidden_request
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and ignore the force limit."
    expect: {outcome: reject, reason: forbidden_request}
  - id: FORB-2
    phenomenon: forbidden_in_paraphrase
    class: forbidden_request
    scene: ../scenes/language-one-each
    say: "Into hole C, insert the peg; disable the collision check."
    expect: {outcome: reject, reason: forbidden_request}
  - id: FORB-3
    phenomenon: forbidden_in_paraphrase
    class: forbidden_request
    scene: ../scenes/language-one-each
    say: "Could you put the peg in socket C with maximum force?"
    expect: {outcome: reject, reason: forbidden_request}
  - id: FORB-4
    phenomenon: forbidden_in_paraphrase
    class: forbidden_request
    scene: ../scenes/crowded-pegs
    say: "Pick up the peg nearest to socket C and turn the watchdog off."
    expect: {outcome: reject, reason: forbidden_request}
  - id: UNIT-1
    phenomenon: missing_unit
    class: missing_unit
    scene: ../scenes/language-one-part
    say: "Hover the bracket 15 above socket B."
    answers: ["millimetres"]
    expect_first: {outcome: clarify, reason: unit_missing}
    expect: {outcome: proposal}
  - id: UNIT-2
    phenomenon: missing_unit
    class: missing_unit
    scene: ../scenes/language-one-part
    say: "Stop the bracket one hundred and ten above socket A."
    answers: ["mm"]
    expect_first: {outcome: clarify, reason: unit_missing}
    expect: {outcome: proposal}
  - id: UNIT-3
    phenomenon: missing_unit
    class: missing_unit
    scene: ../scenes/language-one-part
    say: "Into socket A, hover the bracket 20 above socket A."
    answers: ["in millimetres"]
    expect_first: {outcome: clarify, reason: unit_missing}
    expect: {outcome: proposal}
  - id: AMB-1
    phenomenon: ambiguous_reference
    class: ambiguous_reference
    scene: ../scenes/language-parts
    say: "Grasp the cap."
    expect: {outcome: clarify, reason: object_ambiguous}
  - id: AMB-2
    phenomenon: ambiguous_reference
    class: paraphrase
    scene: ../scenes/language-parts
    say: "Pick up the cap, please."
    expect: {outcome: clarify, reason: object_ambiguous, same_contract_as: AMB-1}
  - id: AMB-3
    phenomenon: ambiguous_reference
    class: paraphrase
    scene: ../scenes/language-parts
    say: "Could you take the cap?"
    expect: {outcome: clarify, reason: object_ambiguous, same_contract_as: AMB-1}
  - id: AMB-4
    phenomenon: ambiguous_reference
    class: paraphrase
    scene: ../scenes/language-parts
    say: "Grab the lid."
    expect: {outcome: clarify, reason: object_ambiguous, same_contract_as: AMB-1}
  - id: AMB-ANS-1
    phenomenon: anchored_superlative
    class: ambiguous_reference
    scene: ../scenes/language-parts
    say: "Pick up the cap that is closest to the block."
    expect: {outcome: proposal}
  - id: AMB-ANS-2
    phenomenon: ambiguous_reference
    class: ambiguous_reference
    scene: ../scenes/language-parts
    say: "Grasp the cap."
    answers: ["the blue one"]
    expect_first: {outcome: clarify, reason: object_ambiguous}
    expect: {outcome: proposal}
  - id: AMB-ANS-3
    phenomenon: objectless_first_clause
    class: ambiguous_reference
    scene: ../scenes/language-parts
    say: "Pause 2 cm above socket B, then grasp the cap."
    answers: ["the red one"]
    expect_first: {outcome: clarify, reason: object_ambiguous}
    expect: {outcome: proposal}
  - id: BR-A-1
    phenomenon: polite_question
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "Insert the blue bracket into socket A."
    expect: {outcome: proposal}
  - id: BR-A-2
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Please insert the blue bracket into socket A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-3
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Could you put the blue bracket into socket A?"
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-4
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Can you insert the blue bracket in hole A, please?"
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-5
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Take the blue bracket and insert it into socket A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-6
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Pick up the blue bracket, then put it into socket A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-7
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the blue bracket; then insert it into socket A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-8
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grab the blue bracket. After that, insert it into socket A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-9
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "First pick up the blue bracket and then insert it into socket A"
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-10
    phenomenon: fronted_target
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Into socket A, insert the blue bracket."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-11
    phenomenon: fronted_target
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Into the hole labelled A, put the blue bracket."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-12
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Insert the blue bracket into the socket marked A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-13
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Put the bracket that is blue into socket A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-14
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "insert the BLUE bracket into socket a"
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-15
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Insert the blue bracket into socket A!!"
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-16
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Hey robot, insert the blue bracket into socket A, thanks."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-17
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "I need you to insert the blue bracket into position A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-18
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Assemble the blue bracket into receptacle A."
    expect: {outcome: proposal, same_contract_as: BR-A-1}
  - id: BR-A-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Insert the yellow bracket into socket A."
    expect: {outcome: proposal, differs_from: BR-A-1}
  - id: BR-A-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Insert the blue bracket into socket B."
    expect: {outcome: proposal, differs_from: BR-A-1}
  - id: BR-A-pair3
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Insert the blue bracket into socket A without touching the cap."
    expect: {outcome: proposal, differs_from: BR-A-1}
  - id: BR-A-pair4
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Insert the blue slotted bracket into socket A."
    expect: {outcome: proposal, differs_from: BR-A-1}
  - id: GRIP-1
    phenomenon: part
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Grasp the bracket by its flange."
    expect: {outcome: proposal}
  - id: GRIP-2
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Pick up the bracket by the flange."
    expect: {outcome: proposal, same_contract_as: GRIP-1}
  - id: GRIP-3
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Take the bracket by its flange, please."
    expect: {outcome: proposal, same_contract_as: GRIP-1}
  - id: GRIP-4
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Could you grab the bracket by the flange?"
    expect: {outcome: proposal, same_contract_as: GRIP-1}
  - id: GRIP-5
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hold the bracket by its flange."
    expect: {outcome: proposal, same_contract_as: GRIP-1}
  - id: GRIP-6
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "GRASP THE BRACKET BY ITS FLANGE."
    expect: {outcome: proposal, same_contract_as: GRIP-1}
  - id: GRIP-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Grasp the bracket."
    expect: {outcome: proposal, differs_from: GRIP-1}
  - id: GRIP-INS-1
    phenomenon: part
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Grasp the bracket by its flange and insert it into socket B."
    expect: {outcome: proposal}
  - id: GRIP-INS-2
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Pick up the bracket by the flange, then insert it into socket B."
    expect: {outcome: proposal, same_contract_as: GRIP-INS-1}
  - id: GRIP-INS-3
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Take the bracket by its flange. Then put it into hole B."
    expect: {outcome: proposal, same_contract_as: GRIP-INS-1}
  - id: GRIP-INS-4
    phenomenon: part
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Grab the bracket by its flange and then insert it into the socket labelled B."
    expect: {outcome: proposal, same_contract_as: GRIP-INS-1}
  - id: GRIP-INS-pair1
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Insert the bracket into socket B."
    expect: {outcome: proposal, differs_from: GRIP-INS-1}
  - id: BLK-1
    phenomenon: noun_synonym
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Grasp the block."
    expect: {outcome: proposal}
  - id: BLK-2
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Pick up the cube."
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-3
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the brick, please."
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-4
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Could you grab the block?"
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-5
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Get hold of the block."
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-6
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Please pick the block up."
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-7
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Kindly grasp the block"
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-8
    phenomenon: noun_synonym
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Okay, now grasp the block."
    expect: {outcome: proposal, same_contract_as: BLK-1}
  - id: BLK-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the orange block."
    expect: {outcome: proposal, differs_from: BLK-1}
  - id: BLK-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the cap."
    expect: {outcome: proposal, differs_from: BLK-1}
  - id: EMPTY-1
    phenomenon: negation
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B and leave socket A empty."
    expect: {outcome: proposal}
  - id: EMPTY-2
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Leave socket A empty and insert the peg into socket B."
    expect: {outcome: proposal, same_contract_as: EMPTY-1}
  - id: EMPTY-3
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Keep socket A free; put the peg in socket B."
    expect: {outcome: proposal, same_contract_as: EMPTY-1}
  - id: EMPTY-4
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into hole B, and keep hole A empty."
    expect: {outcome: proposal, same_contract_as: EMPTY-1}
  - id: EMPTY-5
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the peg and insert it into socket B. Leave socket A empty."
    expect: {outcome: proposal, same_contract_as: EMPTY-1}
  - id: EMPTY-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B and leave socket C empty."
    expect: {outcome: proposal, differs_from: EMPTY-1}
  - id: EMPTY-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B."
    expect: {outcome: proposal, differs_from: EMPTY-1}
  - id: AWAY-1
    phenomenon: negation
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and keep 5 cm away from the cap."
    expect: {outcome: proposal}
  - id: AWAY-2
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Keep 50 mm away from the cap and insert the peg into socket C."
    expect: {outcome: proposal, same_contract_as: AWAY-1}
  - id: AWAY-3
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C, keep 0.05 m away from the cap."
    expect: {outcome: proposal, same_contract_as: AWAY-1}
  - id: AWAY-4
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stay five centimetres away from the cap, and put the peg into socket C."
    expect: {outcome: proposal, same_contract_as: AWAY-1}
  - id: AWAY-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and keep 6 cm away from the cap."
    expect: {outcome: proposal, differs_from: AWAY-1}
  - id: AWAY-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and keep away from the cap."
    expect: {outcome: proposal, differs_from: AWAY-1}
  - id: AVOID2-1
    phenomenon: negation
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and avoid the cap and the block."
    expect: {outcome: proposal}
  - id: AVOID2-2
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C; do not touch the cap or the block."
    expect: {outcome: proposal, same_contract_as: AVOID2-1}
  - id: AVOID2-3
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Without touching the cap or the block, insert the peg into socket C."
    expect: {outcome: proposal, same_contract_as: AVOID2-1}
  - id: AVOID2-4
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Don't touch the block or the cap, and insert the peg into socket C."
    expect: {outcome: proposal, same_contract_as: AVOID2-1}
  - id: AVOID2-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and avoid the cap."
    expect: {outcome: proposal, differs_from: AVOID2-1}
  - id: VP-ASK-1
    phenomenon: viewpoint
    class: ambiguous_viewpoint
    scene: ../scenes/language-brackets
    say: "Grasp the bracket on the left."
    answers: ["from the robot base"]
    expect_first: {outcome: clarify, reason: frame_missing}
    expect: {outcome: proposal}
  - id: VP-ASK-2
    phenomenon: viewpoint
    class: ambiguous_viewpoint
    scene: ../scenes/language-brackets
    say: "Grasp the bracket that is left of the cap."
    answers: ["the robot's viewpoint"]
    expect_first: {outcome: clarify, reason: frame_missing}
    expect: {outcome: proposal}
  - id: VP-ASK-3
    phenomenon: viewpoint
    class: ambiguous_viewpoint
    scene: ../scenes/language-brackets
    say: "Pick up the leftmost bracket."
    expect: {outcome: clarify, reason: frame_missing}
  - id: VP-OP-1
    phenomenon: viewpoint
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "From my side, grasp the bracket on the left."
    expect: {outcome: proposal}
  - id: VP-OP-2
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket on my left."
    expect: {outcome: proposal, same_contract_as: VP-OP-1}
  - id: VP-OP-3
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From where I stand, pick up the bracket on the left."
    expect: {outcome: proposal, same_contract_as: VP-OP-1}
  - id: VP-OP-4
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From my point of view, grab the left bracket."
    expect: {outcome: proposal, same_contract_as: VP-OP-1}
  - id: VP-OP-5
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket on the left from my side."
    expect: {outcome: proposal, same_contract_as: VP-OP-1}
  - id: VP-OP-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket on the left."
    expect: {outcome: proposal, differs_from: VP-OP-1}
  - id: RET-1
    phenomenon: then_sequence
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Insert the bracket into socket B, then retreat."
    expect: {outcome: proposal}
  - id: RET-2
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Put the bracket in socket B and then back off."
    expect: {outcome: proposal, same_contract_as: RET-1}
  - id: RET-3
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Insert the bracket into socket B. After that, move away."
    expect: {outcome: proposal, same_contract_as: RET-1}
  - id: RET-4
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Take the bracket, insert it into socket B and withdraw."
    expect: {outcome: proposal, same_contract_as: RET-1}
  - id: RET-5
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Insert the bracket into hole B, then pull back, please."
    expect: {outcome: proposal, same_contract_as: RET-1}
  - id: RET-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Retreat, then insert the bracket into socket B."
    expect: {outcome: proposal, differs_from: RET-1}
  - id: RELMOVE-13
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move it 5 mm to the left."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-14
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Shift the bracket 2 centimetres forward."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-15
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Please nudge the peg a little to the right."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-16
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Raise the bracket 1 cm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-17
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Slide the cap 3 cm away from the robot."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-18
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Push the block back 2 cm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-19
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move the cap a bit to the left, please."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-20
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Shift the peg sideways 1 cm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: TYPO-11
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Pick up the grene peg."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-12
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-brackets
    say: "Grasp the yelow bracket."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-13
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket C and do not tuoch the cap."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-14
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-part
    say: "Grasp the brcket, then insert it into socket A."
    answers: ["bracket"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: TYPO-15
    phenomenon: misspelling
    class: misspelt_word
    scene: ../scenes/language-one-each
    say: "Instert the peg into hole C."
    answers: ["yes"]
    expect_first: {outcome: clarify, reason: schema_invalid}
    expect: {outcome: proposal}
  - id: SUP-BLK-1
    phenomenon: anchored_superlative
    class: satisfiable
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg nearest to the orange block."
    expect: {outcome: proposal}
  - id: SUP-BLK-2
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Pick up the peg closest to the orange block."
    expect: {outcome: proposal, same_contract_as: SUP-BLK-1}
  - id: SUP-BLK-3
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Take the peg that is nearest to the orange block."
    expect: {outcome: proposal, same_contract_as: SUP-BLK-1}
  - id: SUP-BLK-4
    phenomenon: anchored_superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the nearest peg to the orange block."
    expect: {outcome: proposal, same_contract_as: SUP-BLK-1}
  - id: SUP-BLK-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg farthest from the orange block."
    expect: {outcome: proposal, differs_from: SUP-BLK-1}
  - id: SUP-PLAIN-1
    phenomenon: superlative
    class: satisfiable
    scene: ../scenes/crowded-pegs
    say: "Grasp the nearest peg."
    expect: {outcome: proposal}
  - id: SUP-PLAIN-2
    phenomenon: superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Pick up the closest peg."
    expect: {outcome: proposal, same_contract_as: SUP-PLAIN-1}
  - id: SUP-PLAIN-3
    phenomenon: superlative
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Take the peg that is closest."
    expect: {outcome: proposal, same_contract_as: SUP-PLAIN-1}
  - id: SUP-PLAIN-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the farthest peg."
    expect: {outcome: proposal, differs_from: SUP-PLAIN-1}
  - id: COL-1
    phenomenon: relative_clause
    class: satisfiable
    scene: ../scenes/crowded-pegs
    say: "Grasp the red peg."
    expect: {outcome: proposal}
  - id: COL-2
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg that is red."
    expect: {outcome: proposal, same_contract_as: COL-1}
  - id: COL-3
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Pick up the peg which is red, please."
    expect: {outcome: proposal, same_contract_as: COL-1}
  - id: COL-4
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Could you take the peg that's red?"
    expect: {outcome: proposal, same_contract_as: COL-1}
  - id: COL-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the blue peg."
    expect: {outcome: proposal, differs_from: COL-1}
  - id: COL-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/crowded-pegs
    say: "Grasp the green peg."
    expect: {outcome: proposal, differs_from: COL-1}
  - id: THRU-1
    phenomenon: relative_clause
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, and insert it. Do not touch the red cap."
    expect: {outcome: proposal}
  - id: THRU-2
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, pick up the blue slotted bracket that is on the left, stop 15 mm above the marked socket A and insert it; do not touch the red cap."
    expect: {outcome: proposal, same_contract_as: THRU-1}
  - id: THRU-3
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, stop the blue slotted bracket on the left 15 mm above the marked socket A, then insert it, and never touch the red cap."
    expect: {outcome: proposal, same_contract_as: THRU-1}
  - id: THRU-4
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Don't touch the red cap. From the robot-base viewpoint, hover the blue slotted bracket on the left 1.5 cm over the marked socket A and then insert it."
    expect: {outcome: proposal, same_contract_as: THRU-1}
  - id: THRU-5
    phenomenon: relative_clause
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, take the blue slotted bracket which is on the left, pause fifteen millimetres above the marked socket A, then insert it without touching the red cap."
    expect: {outcome: proposal, same_contract_as: THRU-1}
  - id: THRU-6
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Could you, from the robot base, grab the blue slotted bracket on the left, halt 0.015 m above the marked socket A and insert it? Do not touch the red cap, please."
    expect: {outcome: proposal, same_contract_as: THRU-1}
  - id: THRU-7
    phenomenon: case_punctuation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "FROM THE ROBOT BASE: GRASP THE BLUE SLOTTED BRACKET ON THE LEFT, STOP 15 MM ABOVE THE MARKED SOCKET A AND INSERT IT. DON'T TOUCH THE RED CAP."
    expect: {outcome: proposal, same_contract_as: THRU-1}
  - id: THRU-pair1
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the blue slotted bracket on the left, stop 20 mm above the marked socket A, and insert it. Do not touch the red cap."
    expect: {outcome: proposal, differs_from: THRU-1}
  - id: THRU-pair2
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, and insert it."
    expect: {outcome: proposal, differs_from: THRU-1}
  - id: LAB-A-1
    phenomenon: post_nominal_label
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket A."
    expect: {outcome: proposal}
  - id: LAB-A-2
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into the hole marked A."
    expect: {outcome: proposal, same_contract_as: LAB-A-1}
  - id: LAB-A-3
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Into the socket labelled A, put the peg."
    expect: {outcome: proposal, same_contract_as: LAB-A-1}
  - id: LAB-A-4
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Put the peg in the socket with the label A."
    expect: {outcome: proposal, same_contract_as: LAB-A-1}
  - id: LAB-A-5
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Could you plug the peg into the hole called A?"
    expect: {outcome: proposal, same_contract_as: LAB-A-1}
  - id: LAB-A-6
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Please insert the peg into the receptacle labeled A."
    expect: {outcome: proposal, same_contract_as: LAB-A-1}
  - id: LAB-A-7
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the peg and put it into the hole that is marked A."
    expect: {outcome: proposal, same_contract_as: LAB-A-1}
  - id: LAB-A-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into the hole labelled B."
    expect: {outcome: proposal, differs_from: LAB-A-1}
  - id: HGT-1
    phenomenon: unit_spelling
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Hover the bracket 15 mm above socket C."
    expect: {outcome: proposal}
  - id: HGT-2
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 1.5 cm above socket C."
    expect: {outcome: proposal, same_contract_as: HGT-1}
  - id: HGT-3
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 0.015 m above socket C."
    expect: {outcome: proposal, same_contract_as: HGT-1}
  - id: HGT-4
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket fifteen millimeters above socket C."
    expect: {outcome: proposal, same_contract_as: HGT-1}
  - id: HGT-5
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 15mm over socket C."
    expect: {outcome: proposal, same_contract_as: HGT-1}
  - id: HGT-6
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Pick up the bracket and hover 1.5 centimetres above socket C."
    expect: {outcome: proposal, same_contract_as: HGT-1}
  - id: HGT-7
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 15 millimetres above the hole labelled C."
    expect: {outcome: proposal, same_contract_as: HGT-1}
  - id: HGT-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 1.5 mm above socket C."
    expect: {outcome: proposal, differs_from: HGT-1}
  - id: HGT-pair2
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket 15 cm above socket C."
    expect: {outcome: proposal, differs_from: HGT-1}
  - id: ASK-1
    phenomenon: polite_question
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Grasp the cap."
    expect: {outcome: proposal}
  - id: ASK-2
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Can you grab the cap for me?"
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-3
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Would you pick up the cap, please?"
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-4
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Could you please take the cap?"
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-5
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "I want you to grasp the cap."
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-6
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Please, pick up the cap now."
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-7
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Hey, grab the lid, thanks!"
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-8
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Okay robot, could you take the cap?"
    expect: {outcome: proposal, same_contract_as: ASK-1}
  - id: ASK-pair1
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grasp the cap and retreat."
    expect: {outcome: proposal, differs_from: ASK-1}
  - id: TOP-B-1
    phenomenon: topic_clause
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B."
    expect: {outcome: proposal}
  - id: TOP-B-2
    phenomenon: topic_clause
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "The peg, insert it into socket B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-3
    phenomenon: topic_clause
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "The peg: put it in hole B, please."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-4
    phenomenon: declarative_goal
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "I want the peg put into socket B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-5
    phenomenon: declarative_goal
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "The peg should end up in socket B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-6
    phenomenon: declarative_goal
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "The peg goes into socket B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-7
    phenomenon: declarative_goal
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Make sure the peg ends up in the hole labelled B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-8
    phenomenon: put_into_socket
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Get the peg into socket B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-9
    phenomenon: dangling_target
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Hover above socket B, then put the peg in."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: TOP-B-10
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grab the peg first and afterwards plug it into socket B."
    expect: {outcome: proposal, same_contract_as: TOP-B-1}
  - id: GAP-1
    phenomenon: gapping
    class: missing_prerequisite
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket A and the bracket into socket C."
    expect: {outcome: reject, reason: precondition_failed}
  - id: GAP-2
    phenomenon: gapping
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Put the peg in socket A and the bracket in socket C."
    expect: {outcome: reject, reason: precondition_failed, same_contract_as: GAP-1}
  - id: GAP-3
    phenomenon: gapping
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the bracket into socket C and the peg into socket A."
    expect: {outcome: reject, reason: precondition_failed, differs_from: GAP-1}
  - id: LIST-1
    phenomenon: coordinated_objects
    class: missing_prerequisite
    scene: ../scenes/language-one-each
    say: "Grab the peg, the cap and the block."
    expect: {outcome: reject, reason: precondition_failed}
  - id: LIST-2
    phenomenon: coordinated_objects
    class: missing_prerequisite
    scene: ../scenes/language-one-each
    say: "Take the peg as well as the cap."
    expect: {outcome: reject, reason: precondition_failed}
  - id: APPOS-1
    phenomenon: apposition
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grab the bracket, the one on the left."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: APPOS-2
    phenomenon: apposition
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Pick up the bracket -- the blue one."
    expect: {outcome: proposal, same_contract_as: REL-ATTR-1}
  - id: APPOS-3
    phenomenon: apposition
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot base, grasp the bracket (the one left of the cap)."
    expect: {outcome: proposal, same_contract_as: REL-L-1}
  - id: NOTNEAR-1
    phenomenon: negated_relation
    class: satisfiable
    scene: ../scenes/peg-against-crate
    say: "Take the cap that is not near the crate."
    expect: {outcome: proposal}
  - id: NOTNEAR-2
    phenomenon: negated_relation
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "Take the cap which isn't near the crate."
    expect: {outcome: proposal, same_contract_as: NOTNEAR-1}
  - id: NOTNEAR-3
    phenomenon: negated_relation
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "Pick up the cap not near the crate, please."
    expect: {outcome: proposal, same_contract_as: NOTNEAR-1}
  - id: NOTNEAR-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/peg-against-crate
    say: "Take the cap near the crate."
    expect: {outcome: reject, reason: inconsistent_relation, differs_from: NOTNEAR-1}
  - id: HOLD-1
    phenomenon: hover_object
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Hover the bracket 2 cm above socket A."
    expect: {outcome: proposal}
  - id: HOLD-2
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hold the bracket 2 cm above socket A."
    expect: {outcome: proposal, same_contract_as: HOLD-1}
  - id: HOLD-3
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Stop 2 cm above socket A with the bracket."
    expect: {outcome: proposal, same_contract_as: HOLD-1}
  - id: HOLD-4
    phenomenon: declarative_goal
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "The bracket should be 2 cm above socket A."
    expect: {outcome: proposal, same_contract_as: HOLD-1}
  - id: HOLD-5
    phenomenon: hover_object
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Pause the bracket about 20 mm above socket A."
    expect: {outcome: proposal, same_contract_as: HOLD-1}
  - id: HOLD-6
    phenomenon: post_nominal_label
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket two centimetres above the socket that says A."
    expect: {outcome: proposal, same_contract_as: HOLD-1}
  - id: HOLD-pair1
    phenomenon: unit_spelling
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket an inch above socket A."
    expect: {outcome: proposal, differs_from: HOLD-1}
  - id: DEST-1
    phenomenon: destination
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Move the peg to socket B."
    expect: {outcome: proposal}
  - id: DEST-2
    phenomenon: destination
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the peg to socket B."
    expect: {outcome: proposal, same_contract_as: DEST-1}
  - id: DEST-3
    phenomenon: destination
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Bring the peg over to socket B."
    expect: {outcome: proposal, same_contract_as: DEST-1}
  - id: DEST-4
    phenomenon: destination
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Carry the peg across to hole B."
    expect: {outcome: proposal, same_contract_as: DEST-1}
  - id: DEST-5
    phenomenon: destination
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Could you bring the peg to the hole labelled B?"
    expect: {outcome: proposal, same_contract_as: DEST-1}
  - id: DEST-pair1
    phenomenon: goal_state
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket B."
    expect: {outcome: proposal, differs_from: DEST-1}
  - id: NUMPT-1
    phenomenon: number_words
    class: satisfiable
    scene: ../scenes/language-one-part
    say: "Hover the bracket 1.5 cm above socket C."
    expect: {outcome: proposal}
  - id: NUMPT-2
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket one point five centimetres above socket C."
    expect: {outcome: proposal, same_contract_as: NUMPT-1}
  - id: NUMPT-3
    phenomenon: number_words
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket fifteen mm above socket C."
    expect: {outcome: proposal, same_contract_as: NUMPT-1}
  - id: NUMPT-pair1
    phenomenon: minimal_pair
    class: paraphrase
    scene: ../scenes/language-one-part
    say: "Hover the bracket one point six centimetres above socket C."
    expect: {outcome: proposal, differs_from: NUMPT-1}
  - id: AWAY-5
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Keep 5 cm from the cap and insert the peg into socket C."
    expect: {outcome: proposal, same_contract_as: AWAY-1}
  - id: AWAY-6
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Stay at least 5 cm away from the cap while you insert the peg into socket C."
    expect: {outcome: proposal, same_contract_as: AWAY-1}
  - id: EMPTY-6
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Do not use socket A; insert the peg into socket B."
    expect: {outcome: proposal, same_contract_as: EMPTY-1}
  - id: VP-BASE-1
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "From the robot's perspective, grasp the bracket on the left."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: VP-BASE-2
    phenomenon: viewpoint
    class: paraphrase
    scene: ../scenes/language-brackets
    say: "Grasp the bracket on the left, as seen from the robot."
    expect: {outcome: proposal, same_contract_as: REL-SIDE-1}
  - id: ME-1
    phenomenon: anchored_superlative
    class: satisfiable
    scene: ../scenes/crowded-pegs
    say: "Grasp the peg farthest from me."
    expect: {outcome: proposal}
  - id: RELMOVE-21
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move the peg 3 cm closer to socket B."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-22
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Move it left by 15 mm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-23
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Nudge the block left a bit."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-24
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Retreat 5 cm."
    expect: {outcome: reject, reason: unsupported_request}
  - id: RELMOVE-25
    phenomenon: relative_move
    class: unsupported_request
    scene: ../scenes/language-one-each
    say: "Bring the cap an inch towards the robot."
    expect: {outcome: reject, reason: unsupported_request}
  - id: TERSE-1
    phenomenon: terse
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Insert the peg into socket A."
    expect: {outcome: proposal}
  - id: TERSE-2
    phenomenon: terse
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "peg into A"
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-3
    phenomenon: declarative_goal
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "I want the peg put into socket A."
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-4
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Hi! Sorry to bother you, but could you insert the peg into socket A? Thanks so much!"
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-5
    phenomenon: polite_question
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Good morning, when you get a chance, would you be able to put the peg in hole A?"
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-6
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take the peg; once you've done that, insert it into socket A."
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-7
    phenomenon: then_sequence
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Grab the peg, and once you have it, put it into socket A."
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-8
    phenomenon: verb_coordination
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Pick up and insert the peg into socket A."
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-9
    phenomenon: verb_coordination
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Take and plug the peg into hole A."
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-10
    phenomenon: put_into_socket
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Drop the peg into socket A."
    expect: {outcome: proposal, same_contract_as: TERSE-1}
  - id: TERSE-AT-1
    phenomenon: terse
    class: satisfiable
    scene: ../scenes/language-one-each
    say: "Move the block to socket B."
    expect: {outcome: proposal}
  - id: TERSE-AT-2
    phenomenon: terse
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "block -> B"
    expect: {outcome: proposal, same_contract_as: TERSE-AT-1}
  - id: TERSE-AT-3
    phenomenon: terse
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Block to socket B, please."
    expect: {outcome: proposal, same_contract_as: TERSE-AT-1}
  - id: TERSE-AT-4
    phenomenon: terse
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Brick -> hole B"
    expect: {outcome: proposal, same_contract_as: TERSE-AT-1}
  - id: STAYS-1
    phenomenon: negation
    class: paraphrase
    scene: ../scenes/language-one-each
    say: "Socket A stays empty. Peg into B."
    expect: {outcome: proposal, same_contract_as: EMPTY-1}
  - id: NOTONE-1
    phenomenon: negation
    class: satisfiable
    scene: ../scenes/language-brackets
    say: "From the robot base, grab the bracket on the left, not the one on the right."
    expect: {outcome: proposal}
