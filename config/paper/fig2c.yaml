# Fig. 2c: the (J, K) phase diagram of mean junctional tension (confluent, 12 x 12 cells
# from the square lattice), against the Eq. 24 hexagon line K0 = 0.806 J and the line
# K0_eff = 3 J / (q sqrt(a0 zeta)) from the measured shape index q (MODEL.md).
name: fig2c
title: "Fig. 2c: phase diagram of mean tension (confluent)"
base: ../confluent.yaml
set: {scene.nx: 12, scene.ny: 12}
grid:
  params.J: {from: 0.075, to: 0.375, step: 0.075}
  params.K: {from: 0.02, to: 0.35, step: 0.03}
seeds: {from: 1, count: 4}
cycles: 2000
analysis: {from_cycle: 500}
plot: ../../plots/fig2c.gp
