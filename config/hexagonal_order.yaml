# Fig. 2b, hard regime: a confluent monolayer deep in the hard regime (K/J = 1.33, K above
# K0 = 0.302) orders from the square lattice into mostly hexagons.  A quench at constant chi
# leaves a glass (docs/model.md, "Ordering from the square lattice"); the run anneals chi
# geometrically from 0.07 (a liquid: junction removals are frequent) to 0.03 over 10^5
# cycles, then samples 10^4 cycles at chi = 0.03 (run.sample_from: analysis_node starts there).
# The soft regime of Fig. 2b: --set params.K=0.2.
scene:
  type: confluent
  nx: 12
  ny: 12
  zeta: 1.0
params:
  J: 0.375
  K: 0.5
  chi: 0.03
run:
  cycles: 110000
  seed: 1
  publish_every: 1000
  anneal_cycles: 100000
  anneal_chi: 0.07
  sample_from: 100000
lcm:
  prefix: EPI_
