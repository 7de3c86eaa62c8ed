# The default cell (format: docs/formats/cell.md). Base frame: origin at the robot base on the
# table top, x forward over the table, y to the robot's left, z up; the table top is z = 0.
cell: default
version: 1
speakers: [operator, supervisor]
default_viewpoint: none
allowed_goals: [grasped, placed, inserted, at, above, released, retreated]

# one camera across the table, looking obliquely down at it
cameras:
  - id: cam-1
    width: 640
    height: 480
    fx: 525
    fy: 525
    cx: 319.5
    cy: 239.5
    calibration_generation: 1
    pose: {xyz: [1.30, 0.0, 0.75], look_at: [0.50, 0.0, 0.0]}

# the table top the arm may work over
workspace: {x_m: [0.20, 0.80], y_m: [-0.40, 0.40], z_m: [0.0, 0.50]}

# UR5-class arm at the base origin (standard Denavit-Hartenberg)
arm:
  model: ur5
  dh:
    - {a_m: 0.0, alpha_deg: 90, d_m: 0.089159}
    - {a_m: -0.425, alpha_deg: 0, d_m: 0.0}
    - {a_m: -0.39225, alpha_deg: 0, d_m: 0.0}
    - {a_m: 0.0, alpha_deg: 90, d_m: 0.10915}
    - {a_m: 0.0, alpha_deg: -90, d_m: 0.09465}
    - {a_m: 0.0, alpha_deg: 0, d_m: 0.0823}
  joint_limits:
    - {min_deg: -360, max_deg: 360}
    - {min_deg: -360, max_deg: 360}
    - {min_deg: -180, max_deg: 180}
    - {min_deg: -360, max_deg: 360}
    - {min_deg: -360, max_deg: 360}
    - {min_deg: -360, max_deg: 360}
  max_reach_m: 0.85          # the flange's distance from the shoulder
  home_deg: [180, -90, 90, -90, -90, 0]   # waiting above the table, TCP (0.49, 0.11, 0.34) pointing down

# parallel gripper on the tool flange
gripper: {max_opening_m: 0.085, finger_length_m: 0.045, finger_width_m: 0.02, finger_thickness_m: 0.008,
          palm_depth_m: 0.06}

# three round sockets on the table
fixtures:
  - {label: A, asset: socket_round, pose: {xyz: [0.65, -0.20, 0.0]}, bore_diameter_m: 0.022, bore_depth_m: 0.030}
  - {label: B, asset: socket_round, pose: {xyz: [0.65, 0.00, 0.0]}, bore_diameter_m: 0.022, bore_depth_m: 0.030}
  - {label: C, asset: socket_round, pose: {xyz: [0.65, 0.20, 0.0]}, bore_diameter_m: 0.022, bore_depth_m: 0.030}

# where perception may read recordings from (besides the mesh's run directory and the roots
# `groundcell up --frame-root` or `run` add); relative to this file
frame_roots: [../scenes]

# how old each kind of evidence may be when it is used
freshness:
  scene_snapshot: 1.0 s
  instance: 1.0 s
  relation: 1.0 s
  fixture: 2.0 s
  gripper: 0.5 s
  tool: 0.5 s
  calibration: 86400 s

# contact skills with approved force limits; contact without one is reject(contact_not_approved).
# place@1.2 also makes contact (it lowers the held object until it rests) but has no force limit
# commissioned in this cell yet, so a placement is refused by the geometry gate.
contact_skills:
  - {skill: insert@2.3, max_force: 25 N}

approval_timeout: 30 s
# who may decide approval requests: a person signed in at the web console, and the scripted
# console of `groundcell run`; a decision from anyone else is reject(not_authorized)
approvers: [shift_lead, suite_runner]

# the controller stub's simulated execution: each motion ends off its target by a seeded
# Gaussian draw (standard deviations), the same on every run
execution_noise: {seed: 7, position: 0.2 mm, angle: 0.1 deg}

# wall-clock budgets: how long the stage a record goes to may take to answer it (it waits for
# evidence within it), and a whole turn from when it is said to its terminal outcome. A record
# not answered in time ends its turn in reject(deadline_missed), or reject(gate_unavailable) when
# the stage's service is lost; the pipeline topics' DEADLINE and reader LIFESPAN in qos/ are the
# same budget, and their writers keep each record for the end-to-end budget.
budgets:
  end_to_end: 2 s
  proposer: 250 ms
  schema: 250 ms
  grounding: 750 ms
  freshness: 500 ms
  precondition: 500 ms
  geometry: 750 ms
  approval: 250 ms           # the approval gate composing a request (the person has approval_timeout)
  # admission control: turns let past the schema gate at once (Little's law: at 250 turns/s and
  # 250 ms each, 64 are in flight); a turn beyond them is reject(overloaded) at once
  in_flight: 64
