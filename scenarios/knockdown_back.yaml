# A knockdown backwards: blue, in guard, takes a 3 N s shove backwards on its torso and goes down on its back, head first; it tries to get up by itself (robots.blue.get_up), but the get-up from the back does not yet sit the Nao up in this physics (docs/scenarios.md, "get_up"): the report records the failed attempts and the referee counts ten and calls a KO (docs/referee.md).
name: knockdown_back
duration_s: 11.5
robots:
  distance_m: 0.6
  red: {pose: guard}
  blue: {pose: guard, get_up: true}
actions:
  - {at_s: 0.5, robot: blue, push: {impulse_n_s: [-3.0, 0, 0]}}
referee: {}
output: {frames: true, fps: 15, camera: side}
