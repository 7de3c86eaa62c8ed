# A slotted bracket, a peg and a block at poses and yaws no other scene uses.
scene: new-object-placement-2
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.28, -0.12, 0.00], yaw_deg: -60}}
  - {id: peg-1, asset: peg_round, color: yellow, pose: {xyz: [0.55, 0.24, 0.00]}}
  - {id: block-1, asset: block, color: orange, pose: {xyz: [0.46, -0.33, 0.00], yaw_deg: 52}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
