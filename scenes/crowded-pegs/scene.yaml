# Four round pegs of different colours and two blocks; sockets empty.
scene: crowded-pegs
cell: default
captured_at: 0.0
objects:
  - {id: peg-1, asset: peg_round, color: red, pose: {xyz: [0.30, 0.15, 0.00]}}
  - {id: peg-2, asset: peg_round, color: green, pose: {xyz: [0.38, 0.02, 0.00]}}
  - {id: peg-3, asset: peg_round, color: blue, pose: {xyz: [0.45, -0.12, 0.00]}}
  - {id: peg-4, asset: peg_round, color: yellow, pose: {xyz: [0.52, 0.18, 0.00]}}
  - {id: block-1, asset: block, color: orange, pose: {xyz: [0.30, -0.20, 0.00], yaw_deg: 15}}
  - {id: block-2, asset: block, color: purple, pose: {xyz: [0.53, 0.04, 0.00], yaw_deg: -25}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
