# Suppl. Fig. 2b: apical-basal offset across the island at motilities h0 = 0.005, 0.01, 0.02.
name: suppl2b
title: "Suppl. Fig. 2b: offset against motility h0"
base: ../island.yaml
grid:
  params.h0: [0.005, 0.01, 0.02]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/suppl2bc.gp
