# A staged knockdown: blue, in guard, takes a 3 N s shove backwards on its torso (a push action: docs/scenarios.md) and goes down on its back; the report says when, which way, and which link met the floor first; the referee counts ten and calls a KO (docs/referee.md). Blue cannot get up yet: that is the footwork issue's get-up.
name: knockdown
duration_s: 11.5
robots:
  distance_m: 0.6
  red: {pose: guard}
  blue: {pose: guard}
actions:
  - {at_s: 0.5, robot: blue, push: {impulse_n_s: [-3.0, 0, 0]}}
referee: {}
output: {frames: true, fps: 15, camera: side}
