# Geometry: an orange block on the table's far left corner, beyond the arm's reach though inside
# the workspace bounds, and a black block close to the robot base, inside reach but short of the
# workspace (x < 0.20 m). Sockets empty.
scene: out-of-reach
cell: default
captured_at: 0.0
objects:
  - {id: block-1, asset: block, color: orange, pose: {xyz: [0.78, 0.38, 0.00], yaw_deg: 10}}
  - {id: block-2, asset: block, color: black, pose: {xyz: [0.15, 0.10, 0.00], yaw_deg: 0}}
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.40, -0.10, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
