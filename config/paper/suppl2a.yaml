# Suppl. Fig. 2a: apical-basal offset across the island, total and its components normal
# and parallel to the edge (K = 0.45, J = 0.375, h0 = 0.01, s = 0.001, c = 400).
name: suppl2a
title: "Suppl. Fig. 2a: offset components (island radius 8)"
base: ../island.yaml
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/suppl2a.gp
