# The language suite's bracket scene: a blue slotted bracket on the left (from the robot base),
# a yellow plain bracket on the right, and a red cap between them, nearer the sockets. Every
# bracket phrase of the suite (colour, shape, side, ordinal, viewpoint) names exactly one of them.
scene: language-brackets
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.15, 0.00], yaw_deg: 30}}
  - {id: bracket-2, asset: bracket_plain, color: yellow, pose: {xyz: [0.42, -0.15, 0.00], yaw_deg: -10}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.52, 0.00, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
