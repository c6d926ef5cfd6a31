# Footwork: red walks in from 0.6 m (a move action: eight steps of 0.4 s, the feet passing, the centre of mass planned by ZMP preview control), throws a left jab and a right cross at blue's head, and walks back to where it started (docs/scenarios.md, "move").
name: footwork
duration_s: 14.0
robots:
  distance_m: 0.6
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - {at_s: 0.2, robot: red, move: {forward_m: 0.31}}
  - {at_s: 5.2, robot: red, punch: {limb: LArm, target: head, kind: jab, planner: straight, timing: bezier}}
  - {at_s: 6.6, robot: red, punch: {limb: RArm, target: head, kind: cross, planner: potential_field, timing: bezier}}
  - {at_s: 8.6, robot: red, move: {forward_m: -0.31}}
output: {frames: true, fps: 15, camera: side}
