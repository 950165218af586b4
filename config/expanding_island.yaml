# Expanding island (Suppl. Movie 1): an nx x nx square of cells compressed to zeta < 1,
# confined to that square until release_cycle, then free to spread.
scene:
  type: expanding_island
  nx: 10
  zeta: 0.7
  release_cycle: 20000        # the end of the anneal (run.anneal_cycles)
params:
  J: 0.375
  K: 0.45
  h0: 0.01
  # sampling noise: at 0.005 (the old calibration) the remodelled island is frozen (no
  # junction removal in 10^6 cell-cycles); at 0.05 it keeps remodelling, with the same
  # profiles (docs/calibration.md)
  chi: 0.05
substrate:
  enabled: true
  integrator: exact
run:
  # Remodelled-scene protocol (docs/model.md): chi falls from 0.07 to params.chi over the
  # first 20000 cycles inside the confinement while the basal layer waits; the release and
  # the basal layer start together, and the expansion is the sampled window.
  cycles: 23000
  seed: 1
  publish_every: 20
  anneal_cycles: 20000
  anneal_chi: 0.07
  anneal_substrate: wait
  sample_from: 20000
lcm:
  prefix: EPI_
