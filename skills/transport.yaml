# Carry a held entity through free space to a waypoint above a fixture (OMPL path).
skill: transport
version: "3.0"
summary: carry the held object through free space to above the target fixture
inputs:
  - {name: object, type: entity}
  - {name: target, type: fixture}
  - {name: height, type: quantity, unit: m}
preconditions:
  - holding(object)
  - visible(target)
  - reachable(target)
  - clear_of_avoided()
postconditions:
  - holding(object)
  - above(object, target, height)
completion: [arrived]
failure: [path_blocked, dropped, timeout]
deadline: 10 s
fallback: retreat@1.0
caller: precondition_gate
contact: false
