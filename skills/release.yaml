# Open the gripper and let go of the held entity.
skill: release
version: "1.0"
summary: open the gripper
inputs:
  - {name: object, type: entity}
preconditions:
  - holding(object)
postconditions:
  - released(object)
  - gripper_empty()
completion: [opened]
failure: [stuck, timeout]
deadline: 2 s
fallback: retreat@1.0
caller: precondition_gate
contact: false
