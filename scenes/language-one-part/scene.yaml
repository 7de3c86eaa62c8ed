# The language suite's scene with a single part, a blue slotted bracket, for the instructions that
# name no object ("Stop 15 mm above socket A."): the only part on the table is the one meant.
scene: language-one-part
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.12, 0.00], yaw_deg: 30}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: null}
  C: {occupied_by: null}
gripper: {holding: null}
tool: {ready: true}
