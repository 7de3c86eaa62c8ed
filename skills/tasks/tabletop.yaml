# The tabletop task (format: docs/formats/task.md): how each goal of the cell's task vocabulary
# becomes a chain of allowlisted skills, where every skill argument comes from, and the
# tolerance that makes each goal observable. The precondition gate chains the goals of one
# instruction in step order; a skill call already in the chain (same skill, same object and
# target) is not repeated.
task: tabletop
version: 1

# named parameters a chain may use as an argument (quantities with units)
parameters:
  transport_height: 0.10 m     # the free-space move ends this far above the target
  precontact_offset: 15 mm     # stop this far above a socket before contact, unless the instruction says

# tolerances of the goal predicates; inserted() takes its tolerance from the object's asset
tolerances:
  grasped: {position_tol: 5 mm}
  above: {position_tol: 3 mm}
  at: {position_tol: 10 mm}
  placed: {position_tol: 10 mm}
  released: {position_tol: 10 mm}
  retreated: {position_tol: 20 mm}

# Argument sources: subject, subject_part, target, target_pose (the target fixture's pose),
# offset (the goal's own quantity, else the parameter after "|"), or a parameter name.
goals:
  grasped:
    - {skill: grasp@2.1, args: {object: subject, grip: subject_part}}
  above:
    - {skill: grasp@2.1, args: {object: subject}}
    - {skill: transport@3.0, args: {object: subject, target: target, height: transport_height}}
    - {skill: precontact@1.4, args: {object: subject, target: target, offset: offset|precontact_offset}}
  at:
    - {skill: grasp@2.1, args: {object: subject}}
    - {skill: transport@3.0, args: {object: subject, target: target, height: transport_height}}
  inserted:
    - {skill: grasp@2.1, args: {object: subject}}
    - {skill: transport@3.0, args: {object: subject, target: target, height: transport_height}}
    - {skill: precontact@1.4, args: {object: subject, target: target, offset: offset|precontact_offset}}
    - {skill: insert@2.3, args: {object: subject, feature: subject_part, target: target}}
  placed:
    - {skill: grasp@2.1, args: {object: subject}}
    - {skill: transport@3.0, args: {object: subject, target: target, height: transport_height}}
    - {skill: place@1.2, args: {object: subject, target: target, pose: target_pose}}
  released:
    - {skill: release@1.0, args: {object: subject}}
  retreated:
    - {skill: retreat@1.0, args: {}}
