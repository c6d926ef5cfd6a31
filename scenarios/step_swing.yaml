# Step-and-swing: red, 0.30 m from blue (hands down), steps 6 cm forward with its right foot and swings its right arm through blue's body during the weight transfer: 0.585 N s, 1.46 times the stationary swing from the same start (docs/results.md, "Step-and-strike with the swing").
name: step-swing
duration_s: 3.0
robots:
  distance_m: 0.30
  red: {pose: guard}
  blue: {pose: stand}
actions:
  - at_s: 0.2
    robot: red
    step_strike: {limb: RArm, target: torso, planner: swing, step_m: 0.06, lead: same}
output: {frames: true, fps: 30, camera: side}
