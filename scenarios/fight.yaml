# A bout: two autonomous boxers, a swarmer (red: presses, steps in with a punch, hooks, uppercuts and crosses, never blocks) against a counterpuncher (blue: blocks, jabs and crosses, keeps its distance), 3 rounds of 60 s, scored by the referee (docs/fight.md, docs/referee.md).
name: fight
seed: 1
robots:
  distance_m: 0.29
  red: {pose: guard}
  blue: {pose: guard}
fight:
  rounds: 3
  round_s: 60
  rest_s: 10
  red: swarmer
  blue: counterpuncher
output: {frames: true, fps: 10, width: 480, height: 360, camera: side}
