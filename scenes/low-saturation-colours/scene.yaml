# Colours with little saturation: a white block, a grey block and a black cap, plus a blue bracket.
scene: low-saturation-colours
cell: default
captured_at: 0.0
objects:
  - {id: block-1, asset: block, color: white, pose: {xyz: [0.30, 0.15, 0.00], yaw_deg: 10}}
  - {id: block-2, asset: block, color: gray, pose: {xyz: [0.45, -0.05, 0.00]}}
  - {id: cap-1, asset: cap, color: black, pose: {xyz: [0.30, -0.20, 0.00]}}
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.50, 0.22, 0.00], yaw_deg: 35}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
