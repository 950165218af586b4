# Suppl. Fig. 2b: apical-basal offset across the island at motilities h0 = 0.005, 0.01, 0.02.
name: suppl2b
title: "Suppl. Fig. 2b: offset against motility h0"
base: ../island.yaml
grid:
  params.h0: [0.005, 0.01, 0.02]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 6000}   # counted from the end of an anneal of chi, if the base has one
analysis: {from_cycle: {after_anneal: 2000}}
plot: ../../plots/suppl2bc.gp
