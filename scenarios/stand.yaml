# Both robots stand in guard for 10 s: the arena's standing test, as a scenario.
name: stand
duration_s: 10.0
robots:
  distance_m: 0.32
  red: {pose: guard}
  blue: {pose: guard}
output: {frames: true, fps: 30, camera: side}
