# An L-shaped bracket whose base plate has a through slot, open at the end away from the flange:
# two side rails and a solid end block under the upright flange, so the slot (14 mm wide, 50 mm
# long along x) shows from above and tells it from bracket_plain. Overall footprint 80 x 40 mm.
# Asset frame: origin at the centre of the base plate's underside, z up, x along the plate
# towards the upright flange.
asset: bracket_slotted
version: 2
category: bracket
nouns: [bracket, brackets, angle bracket, l-bracket]
shape_words: [slotted]
geometry:
  - {box: [0.080, 0.013, 0.005], xyz: [0.0, 0.0135, 0.0025]}    # side rail, y 7..20 mm
  - {box: [0.080, 0.013, 0.005], xyz: [0.0, -0.0135, 0.0025]}   # side rail, y -20..-7 mm
  - {box: [0.030, 0.014, 0.005], xyz: [0.025, 0.0, 0.0025]}     # end block, x 10..40 mm; slot x -40..10 mm
  - {box: [0.005, 0.040, 0.040], xyz: [0.0375, 0.0, 0.025]}     # upright flange
parts:
  - {name: flange, kind: grasp, xyz: [0.0375, 0.0, 0.035], axis: [0, 0, -1]}
  - {name: slot, kind: insertion_feature, xyz: [0.0, 0.0, 0.0], axis: [0, 0, -1], diameter_m: 0.020}
  - {name: base, kind: support, xyz: [0.0, 0.0, 0.005]}
insertable_into: [socket_round]
insertion: {axis_error_max_deg: 3.0, depth_min_m: 0.015, depth_max_m: 0.025}
