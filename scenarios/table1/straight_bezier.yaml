# Table I, row "straight bezier": Straight punch with feature waypoints and Bezier timing at the servo limit.
name: table1-straight-bezier
duration_s: 1.5
robots:
  distance_m: 0.275      # the Table I setup (docs/planner.md): blue's guard stands in front of its head
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.0
    robot: red
    punch: {limb: RArm, target: head, planner: straight, timing: bezier}
output: {frames: true, fps: 30, camera: side}
