# The report's adaptive IK step (its section V): red's potential-field right goes round blue's guard to the body with IK steps of up to 4 mm, each halved until the inverse Jacobian is stable there, instead of the fixed 0.5 mm. The path has 5 feature waypoints instead of 19, so the same blow lands at 0.27 s instead of 0.55 s (docs/planner.md, "Adaptive IK step").
name: adaptive-step
duration_s: 1.5
robots:
  distance_m: 0.275      # the Table I setup: blue's guard stands in front of its head and body
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.0
    robot: red
    punch: {limb: RArm, target: torso, planner: potential_field, adaptive_step_m: 0.004}
output: {frames: true, fps: 30, camera: side}
