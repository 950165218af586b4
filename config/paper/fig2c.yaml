# Fig. 2c: the (J, K) phase diagram of mean junctional tension (confluent, 12 x 12 cells
# from the square lattice), against the Eq. 24 hexagon line K0 = 0.806 J and the line
# K0_eff = 3 J / (q sqrt(a0 zeta)) from the measured shape index q (MODEL.md).
name: fig2c
title: "Fig. 2c: phase diagram of mean tension (confluent)"
base: ../confluent.yaml
set: {scene.nx: 12, scene.ny: 12}
# Protocol (docs/model.md, "The confluent sampling chi"): config/confluent.yaml's anneal of
# chi from 0.07 over 20000 cycles to chi = K / 9, zipped with K, then 4000 cycles sampled.
grid:
  params.J: {from: 0.075, to: 0.375, step: 0.075}
zip:
  - params.K: [0.02, 0.05, 0.08, 0.11, 0.14, 0.17, 0.2, 0.23, 0.26, 0.29, 0.32, 0.35]
    params.chi: [0.002222, 0.005556, 0.008889, 0.01222, 0.01556, 0.01889, 0.02222, 0.02556, 0.02889, 0.03222, 0.03556, 0.03889]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 4000}
analysis: {from_cycle: {after_anneal: 0}}
plot: ../../plots/fig2c.gp
