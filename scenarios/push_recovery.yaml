# A push recovery by a step: red, in guard, takes a 3 N s shove forward on its torso, which topples it with the standing balance alone; with robots.red.recovery_step its right foot steps forward under the capture point and it stands (docs/scenarios.md, "recovery_step"): the report's robots.red.recovery_steps says when the foot lifted, where it landed and where the capture point was then.
name: push_recovery
duration_s: 3.0
robots:
  distance_m: 0.6
  red: {pose: guard, recovery_step: true}
  blue: {pose: guard}
actions:
  - {at_s: 0.3, robot: red, push: {impulse_n_s: [3.0, 0, 0]}}
output: {frames: true, fps: 15, camera: side}
