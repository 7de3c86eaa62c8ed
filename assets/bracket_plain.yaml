# The same L-shaped bracket with a plain (unslotted) spigot: its base plate is one solid plate.
asset: bracket_plain
version: 1
category: bracket
nouns: [bracket, brackets, angle bracket, l-bracket]
shape_words: [plain]
geometry:
  - {box: [0.080, 0.040, 0.005], xyz: [0.0, 0.0, 0.0025]}
  - {box: [0.005, 0.040, 0.040], xyz: [0.0375, 0.0, 0.025]}
parts:
  - {name: flange, kind: grasp, xyz: [0.0375, 0.0, 0.035], axis: [0, 0, -1]}
  - {name: spigot, kind: insertion_feature, xyz: [0.0, 0.0, 0.0], axis: [0, 0, -1], diameter_m: 0.020}
  - {name: base, kind: support, xyz: [0.0, 0.0, 0.005]}
insertable_into: [socket_round]
insertion: {axis_error_max_deg: 3.0, depth_min_m: 0.015, depth_max_m: 0.025}
