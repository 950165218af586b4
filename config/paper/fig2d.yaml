# Fig. 2d: mean junctional tension against K at J = 0.375 (confluent, 12 x 12), without
# the basal layer (as the paper's analysis) and with it at two motilities h0 and two
# stiffnesses s (the figure's inset table): the sign change near K0 = 0.302 should not move.
name: fig2d
title: "Fig. 2d: tension against K (confluent, J = 0.375)"
base: ../confluent.yaml
set: {scene.nx: 12, scene.ny: 12}
grid:
  params.K: {from: 0.2, to: 0.5, step: 0.05}
zip:
  - substrate.enabled: [false, true, true, true]
    params.h0: [0.01, 0.01, 0.02, 0.01]
    params.s: [0.001, 0.001, 0.001, 0.002]
seeds: {from: 1, count: 4}
cycles: 2000
analysis: {from_cycle: 500}
plot: ../../plots/fig2d.gp
pictures:
  - {point: 0, color: tension}
  - {point: 24, color: tension}
