# A knockdown backwards: blue, in guard, takes a 3 N s shove backwards on its torso and goes down on its back, head first; it gets up by itself (robots.blue.get_up): from the back it rolls over onto its front and then gets up from the front (docs/scenarios.md, "get_up"), on its feet 17.3 s after it starts, which is after the count: the referee counts ten and calls a KO at 11.04 s (docs/referee.md), and the report shows blue standing again from 18.8 s.
name: knockdown_back
duration_s: 22.5
robots:
  distance_m: 0.6
  red: {pose: guard}
  blue: {pose: guard, get_up: true}
actions:
  - {at_s: 0.5, robot: blue, push: {impulse_n_s: [-3.0, 0, 0]}}
referee: {}
output: {frames: true, fps: 15, camera: side}
