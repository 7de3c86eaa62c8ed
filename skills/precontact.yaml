# Stop at the pre-contact pose: the held entity's insertion feature on the fixture's axis, offset above it.
skill: precontact
version: "1.4"
summary: stop with the held object aligned on the fixture axis, the given offset above it
inputs:
  - {name: object, type: entity}
  - {name: target, type: fixture}
  - {name: offset, type: quantity, unit: mm}
preconditions:
  - holding(object)
  - socket_empty(target)
  - reachable(target)
postconditions:
  - above(object, target, offset)
  - aligned(object, target)
completion: [at_precontact]
failure: [misaligned, timeout]
deadline: 5 s
fallback: retreat@1.0
caller: precondition_gate
contact: false
