# Stripe (paper Fig. 4): periodic along x (nx cells), free in y, `width` rows wide,
# with the basal layer.
scene:
  type: stripe
  nx: 24
  width: 10
  zeta: 1.0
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
