# A staged knockdown and a get-up: blue, in guard, takes a 3 N s shove forward on its torso (a push action: docs/scenarios.md) and goes down on its front; the report says when, which way and which link met the floor first; the referee counts, and blue, once it lies still, gets up by itself (robots.blue.get_up) and is on its feet before ten, so there is no KO (docs/referee.md). scenarios/knockdown_back.yaml shoves it backwards instead.
name: knockdown
duration_s: 13.0
robots:
  distance_m: 1.5
  red: {pose: guard}
  blue: {pose: guard, get_up: true}
actions:
  - {at_s: 0.5, robot: blue, push: {impulse_n_s: [3.0, 0, 0]}}
referee: {}
output: {frames: true, fps: 15, camera: side}
