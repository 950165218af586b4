# Suppl. Fig. 2a: apical-basal offset across the island, total and its components normal
# and parallel to the edge (K = 0.45, J = 0.375, h0 = 0.01, s = 0.001, c = 400).
name: suppl2a
title: "Suppl. Fig. 2a: offset components (island radius 8)"
base: ../island.yaml
seeds: {from: 1, count: 4}
cycles: 8000
analysis: {from_cycle: 2000}
plot: ../../plots/suppl2a.gp
