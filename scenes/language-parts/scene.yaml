# The language suite's parts scene: one green peg, a red cap halfway between it and an orange
# block, and a blue cap apart, for the phrases that tell caps apart by colour, order or place.
scene: language-parts
cell: default
captured_at: 0.0
objects:
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.34, 0.20, 0.00]}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.44, 0.08, 0.00]}}
  - {id: block-1, asset: block, color: orange, pose: {xyz: [0.56, -0.06, 0.00], yaw_deg: 10}}
  - {id: cap-2, asset: cap, color: blue, pose: {xyz: [0.32, -0.18, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
