# Table I, row "potential field": Potential-field punch around the guard, one raw waypoint per servo tick.
name: table1-potential-field
duration_s: 6.0
robots:
  distance_m: 0.275      # the Table I setup (docs/planner.md): blue's guard stands in front of its head
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.0
    robot: red
    punch: {limb: RArm, target: head, planner: potential_field, timing: none}
output: {frames: true, fps: 30, camera: side}
