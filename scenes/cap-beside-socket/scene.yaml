# Geometry: a red cap right beside socket B, closer to its bore than an inserted bracket's plate
# reaches; a blue bracket to insert. Sockets empty.
scene: cap-beside-socket
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.12, 0.00], yaw_deg: 30}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.65, -0.045, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
