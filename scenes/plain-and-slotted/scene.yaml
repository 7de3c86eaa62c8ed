# One blue plain bracket and one blue slotted bracket: only the slot tells them apart.
scene: plain-and-slotted
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_plain, color: blue, pose: {xyz: [0.38, 0.15, 0.00], yaw_deg: 100}}
  - {id: bracket-2, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, -0.15, 0.00], yaw_deg: 80}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
