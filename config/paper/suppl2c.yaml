# Suppl. Fig. 2c: apical-basal offset across the island at cell stiffnesses s = 0.0005,
# 0.001, 0.002 (h0 = 0.01).
name: suppl2c
title: "Suppl. Fig. 2c: offset against stiffness s"
base: ../island.yaml
grid:
  params.s: [0.0005, 0.001, 0.002]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/suppl2bc.gp
