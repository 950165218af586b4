# Suppl. Fig. 2b: apical-basal offset across the island at motilities h0 = 0.005, 0.01, 0.02.
name: suppl2b
title: "Suppl. Fig. 2b: offset against motility h0"
base: ../island.yaml
grid:
  params.h0: [0.005, 0.01, 0.02]
seeds: {from: 1, count: 4}
cycles: 6000
analysis: {from_cycle: 2000}
plot: ../../plots/suppl2bc.gp
