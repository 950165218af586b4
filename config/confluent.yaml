# Confluent monolayer (paper Fig. 3): a periodic box of nx x ny cells at confluence zeta.
# The basal layer is neglected here (substrate.enabled defaults to false for confluent).
# Hard regime: K above K0 = 0.806 J (MODEL.md), so junctions are under tension.
scene:
  type: confluent
  nx: 16
  ny: 16
  zeta: 1.0
params:
  J: 0.375
  K: 0.45
run:
  cycles: 2000
  seed: 1
  publish_every: 20
lcm:
  prefix: EPI_
