# A real Kinect v1 recording (organised PCD, camera optical frame, metres): a blue detergent
# bottle, a milk carton and a white bleach bottle on a carpet floor. No camera-to-base
# calibration and no truth: perception reports camera-frame results only. Source: README.md.
scene: real-milk-carton
cell: default
captured_at: 0.0
calibration: missing
intrinsics: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}
frames:
  - {at: 0.0, cloud: milk_cartoon_all_small_clorox.pcd}
