# Touching parts of one colour: two blue plain brackets side by side, their long edges in contact,
# a red cap apart. Segmentation must give two brackets, not one blob bound as a bracket. Sockets empty.
scene: brackets-side-by-side
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_plain, color: blue, pose: {xyz: [0.42, 0.02, 0.00]}}
  - {id: bracket-2, asset: bracket_plain, color: blue, pose: {xyz: [0.42, -0.02, 0.00]}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.55, -0.18, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
