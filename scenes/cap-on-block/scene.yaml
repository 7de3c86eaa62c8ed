# Stacked parts: a red cap rests on top of an orange block, a blue bracket apart. Segmentation must
# give the cap and the block as two objects, the cap on the block. Sockets empty.
scene: cap-on-block
cell: default
captured_at: 0.0
objects:
  - {id: block-1, asset: block, color: orange, pose: {xyz: [0.45, -0.10, 0.00], yaw_deg: 10}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.45, -0.10, 0.040]}}
  - {id: bracket-1, asset: bracket_plain, color: blue, pose: {xyz: [0.38, 0.15, 0.00], yaw_deg: 20}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
