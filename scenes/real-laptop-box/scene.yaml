# A real Kinect v1 RGB-D pair (16-bit depth in millimetres, BGR colour): an open laptop and a
# white/blue box on a dark carpet. Intrinsics from the recording's .xml. No calibration, no
# truth. Source: README.md.
scene: real-laptop-box
cell: default
captured_at: 0.0
calibration: missing
intrinsics: {fx: 525, fy: 525, cx: 320, cy: 240}
frames:
  - {at: 0.0, rgb: frame_20121214T142255.814212_rgb.tiff, depth: frame_20121214T142255.814212_depth.tiff}
