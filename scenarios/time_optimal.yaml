# Time-optimal timing: red's potential-field right goes round blue's guard to the body, timed as fast as every arm joint's speed and torque limits allow (TOPP-RA: docs/planner.md, "Time-optimal timing"). With Bezier timing (timing: bezier) the same path lands 0.35 s later (0.55 s against 0.20 s), and 8% softer.
name: time-optimal
duration_s: 1.5
robots:
  distance_m: 0.275      # the Table I setup: blue's guard stands in front of its head and body
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.0
    robot: red
    punch: {limb: RArm, target: torso, planner: potential_field, timing: topp}
output: {frames: true, fps: 30, camera: side}
