# Close the parallel gripper on an entity, by one of its grasp parts.
skill: grasp
version: "2.1"
summary: close the gripper on the object at its grasp part
inputs:
  - {name: object, type: entity}
  - {name: grip, type: part, of: object, optional: true}
preconditions:
  - gripper_empty()
  - tool_ready()
  - visible(object)
  - reachable(object)
  - clear_of_avoided()
postconditions:
  - holding(object)
completion: [grasp_confirmed]
failure: [missed, slipped, timeout]
deadline: 8 s
fallback: retreat@1.0
caller: precondition_gate
contact: false
