# Fig. 2d: mean junctional tension against K at J = 0.375 (confluent, 12 x 12), without
# the basal layer (as the paper's analysis) and with it at two motilities h0 and two
# stiffnesses s (the figure's inset table): the sign change near K0 = 0.302 should not move.
name: fig2d
title: "Fig. 2d: tension against K (confluent, J = 0.375)"
base: ../confluent.yaml
set: {scene.nx: 12, scene.ny: 12}
# Protocol (docs/model.md, "The confluent sampling chi"): config/confluent.yaml's anneal of
# chi from 0.07 over 20000 cycles to chi = K / 9, zipped with K, then 4000 cycles sampled.
zip:
  - params.K: [0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
    params.chi: [0.02222, 0.02778, 0.03333, 0.03889, 0.04444, 0.05, 0.05556]
  - substrate.enabled: [false, true, true, true]
    params.h0: [0.01, 0.01, 0.02, 0.01]
    params.s: [0.001, 0.001, 0.001, 0.002]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 4000}
analysis: {from_cycle: {after_anneal: 0}}
plot: ../../plots/fig2d.gp
pictures:
  - {point: 0, color: tension}
  - {point: 24, color: tension}
