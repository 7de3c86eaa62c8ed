# The default cell (format: docs/formats/cell.md). The language issue uses its identity, the
# authorized speakers, the default viewpoint and the task vocabulary; cameras, workspace, arm,
# gripper, fixtures and limits join with the scene and skill issues.
cell: default
version: 1
speakers: [operator, supervisor]
default_viewpoint: none
allowed_goals: [grasped, placed, inserted, at, above, released, retreated]
