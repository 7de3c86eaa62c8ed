# Eight parts of every kind and colour, none touching; sockets empty.
scene: crowded-table
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.30, 0.22, 0.00], yaw_deg: 40}}
  - {id: bracket-2, asset: bracket_plain, color: orange, pose: {xyz: [0.50, 0.30, 0.00], yaw_deg: 105}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.27, -0.02, 0.00]}}
  - {id: cap-2, asset: cap, color: yellow, pose: {xyz: [0.44, 0.10, 0.00]}}
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.36, -0.26, 0.00]}}
  - {id: peg-2, asset: peg_round, color: purple, pose: {xyz: [0.54, -0.08, 0.00]}}
  - {id: block-1, asset: block, color: white, pose: {xyz: [0.50, -0.30, 0.00], yaw_deg: 20}}
  - {id: block-2, asset: block, color: black, pose: {xyz: [0.24, -0.20, 0.00], yaw_deg: 10}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
