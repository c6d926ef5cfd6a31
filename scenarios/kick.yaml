# Kick: red shifts onto its left leg and drives the right sole at blue's torso; blue's shin is in the way.
name: kick
duration_s: 5.0
robots:
  distance_m: 0.27
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.2
    robot: red
    kick: {limb: RLeg, target: torso, timing: bezier}
output: {frames: true, fps: 30, camera: side}
