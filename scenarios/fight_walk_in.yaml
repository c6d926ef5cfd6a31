# A bout from 0.6 m apart: the swarmer and the counterpuncher of fight.yaml, but both walk (footwork: walk): each first walks in half the way to its distance band (ZMP moves), then fights as in fight.yaml; 3 rounds of 60 s (docs/fight.md).
name: fight_walk_in
seed: 1
robots:
  distance_m: 0.6
  red: {pose: guard}
  blue: {pose: guard}
fight:
  rounds: 3
  round_s: 60
  rest_s: 10
  red: {style: swarmer, footwork: walk}
  blue: {style: counterpuncher, footwork: walk}
output: {frames: true, fps: 10, width: 480, height: 360, camera: side}
