# Fig. 6b: traction, stress (i), offset (ii) and tension (iii) against row at three
# contractilities K (island radius 8, J = 0.375, h0 = 0.01, s = 0.001, c = 400).
name: fig6b
title: "Fig. 6b: profiles against contractility K"
base: ../island.yaml
grid:
  params.K: [0.3, 0.45, 0.6]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/fig6.gp
