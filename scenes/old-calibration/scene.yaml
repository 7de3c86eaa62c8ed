# Like one-blue-bracket, but captured with camera calibration generation 0 while the cell's camera is at generation 1.
scene: old-calibration
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.12, 0.00], yaw_deg: 30}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.45, -0.15, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
calibration_generation: 0
