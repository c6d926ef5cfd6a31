# Table I, row "bezier potential field": Potential-field punch around the guard with Bezier timing at the servo limit.
name: table1-bezier-potential-field
duration_s: 1.5
robots:
  distance_m: 0.275      # the Table I setup (docs/planner.md): blue's guard stands in front of its head
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.0
    robot: red
    punch: {limb: RArm, target: head, planner: potential_field, timing: bezier}
output: {frames: true, fps: 30, camera: side}
