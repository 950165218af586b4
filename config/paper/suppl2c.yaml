# Suppl. Fig. 2c: apical-basal offset across the island at cell stiffnesses s = 0.0005,
# 0.001, 0.002 (h0 = 0.01).
name: suppl2c
title: "Suppl. Fig. 2c: offset against stiffness s"
base: ../island.yaml
grid:
  params.s: [0.0005, 0.001, 0.002]
seeds: {from: 1, count: 4}
cycles: 6000
analysis: {from_cycle: 2000}
plot: ../../plots/suppl2bc.gp
