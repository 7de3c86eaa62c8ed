# Geometry: a tall crate stands between a green peg and socket C, across the straight way from one
# to the other; the arm has to go around or over it. Sockets empty.
scene: crate-between
cell: default
captured_at: 0.0
objects:
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.35, -0.05, 0.00]}}
  - {id: crate-1, asset: crate, color: gray, pose: {xyz: [0.50, 0.075, 0.00], yaw_deg: 45}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
