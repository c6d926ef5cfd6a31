# Step-and-strike: red steps 4 cm forward with its right foot and throws a right to the head during the weight transfer.
name: step-strike
duration_s: 4.5
robots:
  distance_m: 0.29   # from here a stationary punch meets the guard; the step carries the fist round it
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.2
    robot: red
    step_strike: {limb: RArm, target: head, step_m: 0.04, lead: same, planner: potential_field, timing: bezier}
output: {frames: true, fps: 30, camera: side}
