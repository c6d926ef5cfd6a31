# Blocked vs around the guard: a straight right meets blue's guard, then a potential-field right goes under it to the head.
name: guard
duration_s: 3.0
robots:
  distance_m: 0.275
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.2
    robot: red
    punch: {limb: RArm, target: head, planner: straight, timing: bezier}
  - at_s: 0.8
    robot: red
    pose: guard
  - at_s: 1.5
    robot: red
    punch: {limb: RArm, target: head, planner: potential_field, timing: bezier}
  - at_s: 2.3
    robot: red
    pose: guard
output: {frames: true, fps: 30, camera: side}
