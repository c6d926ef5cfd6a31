# Table I, row "straight": The report's unaccelerated straight punch: one 0.5 mm IK step per servo tick, straight at the head.
name: table1-straight
duration_s: 3.5
robots:
  distance_m: 0.275      # the Table I setup (docs/planner.md): blue's guard stands in front of its head
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - at_s: 0.0
    robot: red
    punch: {limb: RArm, target: head, planner: straight, timing: none}
output: {frames: true, fps: 30, camera: side}
