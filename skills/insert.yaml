# Insert the held entity's insertion feature into the fixture along its axis (contact, force-limited).
skill: insert
version: "2.3"
summary: push the held object into the fixture along its axis until seated, within the approved force
inputs:
  - {name: object, type: entity}
  - {name: feature, type: part, of: object, optional: true}
  - {name: target, type: fixture}
preconditions:
  - holding(object)
  - aligned(object, target)
  - socket_empty(target)
postconditions:
  - inserted(object, target)
  - socket_occupied_by(target, object)
completion: [seated]
failure: [jammed, force_limit, timeout]
deadline: 10 s
fallback: retreat@1.0
caller: precondition_gate
contact: true
