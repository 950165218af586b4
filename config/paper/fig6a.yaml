# Fig. 6a: traction, stress (i), offset (ii) and tension (iii) against row at three
# motilities h0 (island radius 8, J = 0.375, K = 0.45, s = 0.001, c = 400).
name: fig6a
title: "Fig. 6a: profiles against motility h0"
base: ../island.yaml
grid:
  params.h0: [0.005, 0.01, 0.02]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/fig6.gp
