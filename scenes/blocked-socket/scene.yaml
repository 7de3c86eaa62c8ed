# Geometry: a tall crate stands right beside socket B, so nothing can be brought down onto B;
# socket A is clear. A green peg to insert.
scene: blocked-socket
cell: default
captured_at: 0.0
objects:
  - {id: crate-1, asset: crate, color: gray, pose: {xyz: [0.65, 0.075, 0.00], yaw_deg: 0}}
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.40, 0.05, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
