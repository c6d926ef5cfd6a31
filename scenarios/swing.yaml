# The swing: every joint of the arm at its speed limit through a contact posture chosen for momentum, hitting through; red's right to blue's body, then blue's left to red's.
name: swing
duration_s: 2.5
robots:
  distance_m: 0.275
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.2
    robot: red
    punch: {limb: RArm, target: torso, planner: swing}
  - at_s: 1.3
    robot: blue
    punch: {limb: LArm, target: torso, planner: swing}
output: {frames: true, fps: 30, camera: side}
