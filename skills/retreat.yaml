# Move the arm back to its retreat pose, clear of the table. The fallback of every other skill.
skill: retreat
version: "1.0"
summary: move the arm to its retreat pose
inputs: []
preconditions: []
postconditions:
  - at_retreat()
completion: [retreated]
failure: [timeout]
deadline: 6 s
fallback: null
caller: precondition_gate
contact: false
