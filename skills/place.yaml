# Set the held entity down at a pose on the table (contact, force-limited).
skill: place
version: "1.2"
summary: lower the held object at the pose (on the table, or at a fixture that must be empty) until it rests
inputs:
  - {name: object, type: entity}
  - {name: target, type: fixture, optional: true}
  - {name: pose, type: pose}
preconditions:
  - holding(object)
  - socket_empty(target)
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
