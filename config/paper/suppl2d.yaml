# Suppl. Fig. 2d: junctional tension across the island before (K_scale 1) and after
# raising the contractility of the 4 central cells by 20% (K = 0.54 there).
name: suppl2d
title: "Suppl. Fig. 2d: four hyper-contractile central cells"
base: ../island_hypercontractile.yaml
grid:
  scene.overrides.0.K_scale: [1, 1.2]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/island.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/suppl2d.gp
pictures:
  - {point: 1, color: tension}
