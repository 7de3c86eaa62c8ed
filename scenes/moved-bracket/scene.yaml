# A blue bracket and a red cap; at 0.5 s the bracket is moved 0.30 m across the table.
scene: moved-bracket
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.35, 0.15, 0.00], yaw_deg: 10}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.50, -0.05, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
events:
  - {at: 0.5, move: {id: bracket-1, xyz: [0.32, -0.15, 0.0], yaw_deg: -30}}
