# The language suite's scene with one of each: a blue slotted bracket, a red cap, a green peg and
# an orange block, so that "the bracket", "the cap", "the peg" and "the block" each name one.
scene: language-one-each
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.38, 0.18, 0.00], yaw_deg: 20}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.48, 0.02, 0.00]}}
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.32, -0.05, 0.00]}}
  - {id: block-1, asset: block, color: orange, pose: {xyz: [0.40, -0.20, 0.00], yaw_deg: -15}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
