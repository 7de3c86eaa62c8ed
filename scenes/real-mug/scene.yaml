# A real PR2 stereo recording with a textured-light projector (organised PCD, camera optical
# frame, metres): one mug on a table. The intrinsics are fitted from the cloud. No calibration,
# no truth. Source: README.md.
scene: real-mug
cell: default
captured_at: 0.0
calibration: missing
intrinsics: {fx: 964.4, fy: 964.4, cx: 319.8, cy: 223.4}
frames:
  - {at: 0.0, cloud: table_scene_mug_stereo_textured.pcd}
