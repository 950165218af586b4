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
substrate:
  enabled: true
  integrator: exact
run:
  cycles: 2000
  seed: 1
  publish_every: 20
lcm:
  prefix: EPI_
