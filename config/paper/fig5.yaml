# Figs. 5a-b: centre stress and centre junctional tension against island size (radius in
# rows), J = 0.375, K = 0.45, h0 = 0.01.
name: fig5
title: "Figs. 5a-b: island centre against size"
base: ../island.yaml
grid:
  scene.radius: [2, 3, 4, 5, 6, 8, 10]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/fig5.gp
