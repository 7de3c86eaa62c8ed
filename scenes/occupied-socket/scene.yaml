# A yellow round peg stands in socket A (tip on the bore bottom); a blue bracket elsewhere.
scene: occupied-socket
cell: default
captured_at: 0.0
objects:
  - {id: peg-1, asset: peg_round, color: yellow, pose: {xyz: [0.65, -0.20, 0.00]}}
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.12, 0.00], yaw_deg: 0}}
fixtures:
  A: {occupied_by: peg-1}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
