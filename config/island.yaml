# Island (paper Fig. 1, 2): the cells of a square lattice within `radius` rows of the centre,
# free on all sides, with the basal layer (protrusions, CIL, traction).
scene:
  type: island
  radius: 8
  zeta: 1.0
params:
  J: 0.375
  K: 0.45
  h0: 0.01
substrate:
  enabled: true
  contours: false
  integrator: exact
run:
  cycles: 2000
  seed: 1
  publish_every: 20
lcm:
  prefix: EPI_
