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
  # sampling noise chi = K / 9 (docs/model.md, "The confluent sampling chi"): just above
  # where junction removals start (chi ~ K / 11), so the sampled window keeps remodelling;
  # 0.05 at K = 0.45, the islands' chi.  A run at another K sets chi with it.
  chi: 0.05
run:
  # Remodelled-scene protocol (docs/model.md, "Remodelled scenes"): chi falls from 0.07 to
  # params.chi over the first 20000 cycles (no basal layer here); the window from
  # run.sample_from on is what analysis_node averages by default.
  cycles: 24000
  seed: 1
  publish_every: 20
  anneal_cycles: 20000
  anneal_chi: 0.07
  sample_from: 20000
lcm:
  prefix: EPI_
