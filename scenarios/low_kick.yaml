# Low kick: red, upright on its left leg, raises the right thigh to 80 degrees and unfolds the knee into blue's left thigh.
name: low-kick
duration_s: 6.0
robots:
  distance_m: 0.29
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.2
    robot: red
    kick: {limb: RLeg, target: thigh, timing: bezier}
output: {frames: true, fps: 30, camera: side}
