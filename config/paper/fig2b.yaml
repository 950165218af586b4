# Fig. 2b: freeze frames of a confluent monolayer at K = 0.2, 0.3, 0.4 (J = 0.375): ordered
# hexagons in the hard regime, irregular packing in the soft one.  Annealed as in
# config/hexagonal_order.yaml (chi 0.07 -> 0.03 over 10^5 cycles, then 10^4 sampled).
# scripts/reproduce 2b: hexagon fraction and shape index against K, and a picture of each K
# coloured by number of sides (seed 1).
name: fig2b
title: "Fig. 2b: order against K (confluent, annealed, J = 0.375)"
base: ../hexagonal_order.yaml
grid:
  params.K: [0.2, 0.3, 0.4]
seeds: {from: 1, count: 4}
analysis: {from_cycle: {after_anneal: 0}}   # the sampling after the anneal
plot: ../../plots/fig2b.gp
pictures:
  - {point: 0, color: sides}
  - {point: 1, color: sides}
  - {point: 2, color: sides}
