# Set the held entity down at a pose on the table (contact, force-limited).
skill: place
version: "1.2"
summary: lower the held object onto the table at the pose until it rests
inputs:
  - {name: object, type: entity}
  - {name: pose, type: pose}
preconditions:
  - holding(object)
  - reachable(pose)
  - clear_of_avoided()
postconditions:
  - placed_at(object, pose)
completion: [placed]
failure: [force_limit, timeout]
deadline: 8 s
fallback: retreat@1.0
caller: precondition_gate
contact: true
