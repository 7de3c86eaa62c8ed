# A red slotted bracket and a red cap; nothing blue on the table.
scene: red-only-parts
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: red, pose: {xyz: [0.40, 0.12, 0.00], yaw_deg: 20}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.45, -0.15, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
