# Touching parts: a green peg stands against the near face of a grey crate (no gap between them),
# a red cap apart. Segmentation must give the peg and the crate as two objects. Sockets empty.
scene: peg-against-crate
cell: default
captured_at: 0.0
objects:
  - {id: crate-1, asset: crate, color: gray, pose: {xyz: [0.50, 0.12, 0.00]}}
  - {id: peg-1, asset: peg_round, color: green, pose: {xyz: [0.50, 0.071, 0.00]}}
  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.38, -0.15, 0.00]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
