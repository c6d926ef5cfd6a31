# Kick: red leans back, folds its right knee, raises the thigh and unfolds the knee into blue's torso, over blue's bent knees; 0.34 m, since closer the rising foot meets blue's thighs first.
name: kick
duration_s: 6.0
robots:
  distance_m: 0.34
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.2
    robot: red
    kick: {limb: RLeg, target: torso, timing: bezier}
output: {frames: true, fps: 30, camera: side}
