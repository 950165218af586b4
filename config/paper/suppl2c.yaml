# Suppl. Fig. 2c: apical-basal offset across the island at cell stiffnesses s = 0.0005,
# 0.001, 0.002 (h0 = 0.01).
name: suppl2c
title: "Suppl. Fig. 2c: offset against stiffness s"
base: ../island.yaml
grid:
  params.s: [0.0005, 0.001, 0.002]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 6000}   # counted from the end of an anneal of chi, if the base has one
analysis: {from_cycle: {after_anneal: 2000}}
plot: ../../plots/suppl2bc.gp
