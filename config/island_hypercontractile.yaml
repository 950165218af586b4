# Island with four hyper-contractile central cells (paper Fig. 2): K = 1.2 x params.K on
# the four cells nearest the island centre, everything else as in island.yaml.
scene:
  type: island
  radius: 8
  zeta: 1.0
  overrides:
    - center: 4
      K_scale: 1.2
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
  # Remodelled-scene protocol (docs/model.md, "Remodelled scenes"): chi falls from 0.07 to
  # params.chi over the first 20000 cycles while the basal layer waits; then the island
  # spreads under its traction for 20000 cycles (the burn-in scripts/bench_errors detects
  # ends by cycle 38000, docs/numerics.md); the window from run.sample_from on is what
  # analysis_node averages by default: 14000 cycles, 20 autocorrelation times of the
  # slowest estimate analysis_node measured on 40000-46000 (hexagon fraction, 670 cycles).
  cycles: 54000
  seed: 1
  publish_every: 20
  anneal_cycles: 20000
  anneal_chi: 0.07
  anneal_substrate: wait
  sample_from: 40000
lcm:
  prefix: EPI_
