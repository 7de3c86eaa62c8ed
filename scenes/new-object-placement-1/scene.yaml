# A slotted bracket, a peg and a block at poses and yaws no other scene uses.
scene: new-object-placement-1
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.55, -0.05, 0.00], yaw_deg: 75}}
  - {id: peg-1, asset: peg_round, color: red, pose: {xyz: [0.30, 0.30, 0.00]}}
  - {id: block-1, asset: block, color: green, pose: {xyz: [0.26, -0.30, 0.00], yaw_deg: 33}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
