# A round peg that fits the round socket. Asset frame: centre of its tip face, z up.
asset: peg_round
version: 1
category: peg
nouns: [peg, pegs, pin, pins, dowel]
shape_words: [round, cylindrical, long]
geometry:
  - {cylinder: {radius_m: 0.009, length_m: 0.050}, xyz: [0.0, 0.0, 0.025]}
parts:
  - {name: head, kind: grasp, xyz: [0.0, 0.0, 0.040], axis: [0, 0, -1]}
  - {name: tip, kind: insertion_feature, xyz: [0.0, 0.0, 0.0], axis: [0, 0, -1], diameter_m: 0.018}
insertable_into: [socket_round]
insertion: {axis_error_max_deg: 2.0, depth_min_m: 0.020, depth_max_m: 0.028}
