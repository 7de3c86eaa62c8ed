# The gripper holds a red cap 0.15 m above the table; a blue bracket lies on the table.
scene: gripper-holding
cell: default
captured_at: 0.0
objects:
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.55, -0.05, 0.15]}}
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.15, 0.00], yaw_deg: 25}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: cap-1}
tool: {ready: true}
