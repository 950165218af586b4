# Expanding island (Suppl. Movie 1): an nx x nx square of cells compressed to zeta < 1,
# confined to that square until release_cycle, then free to spread.
scene:
  type: expanding_island
  nx: 10
  zeta: 0.7
  release_cycle: 200
params:
  J: 0.375
  K: 0.45
  h0: 0.01
substrate:
  enabled: true
  integrator: exact
run:
  cycles: 3000
  seed: 1
  publish_every: 20
lcm:
  prefix: EPI_
