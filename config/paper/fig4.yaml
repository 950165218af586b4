# Figs. 4c-f: profiles from the edge of an island of radius 8 (J = 0.375, K = 0.45,
# h0 = 0.01): traction and monolayer stress (c), apical-basal offset (d), orientation of the
# apical long axis to the radial direction (e), junctional tension (f).
name: fig4
title: "Figs. 4c-f: island profiles (radius 8)"
base: ../island.yaml
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/fig4.gp
pictures:
  - {point: 0, color: row}
  - {point: 0, color: aspect}
  - {point: 0, color: tension}
