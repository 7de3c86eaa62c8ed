# A grey box hangs between the camera and socket A and hides its bore; a blue bracket elsewhere.
scene: occluded-socket
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.15, 0.00], yaw_deg: 15}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
occluders:
  - {box: [0.10, 0.10, 0.02], xyz: [0.86, -0.135, 0.24]}
