# one-blue-bracket observed again during an approval review, after someone moved the bracket
# 6 cm towards the robot: an approval given now must not send the projection made on the old view.
scene: review-moved-bracket
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.46, 0.12, 0.00], yaw_deg: 30}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.45, -0.15, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
