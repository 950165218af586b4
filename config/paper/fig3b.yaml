# Fig. 3b: <a_n>/<a> against the number of sides n for the paper's four cases (confluent):
# I J = 0.375, K = 0.2 (soft); II J = 0.375, K = 0.45 (hard); III J = 0.075, K = 0.5;
# IV J = 0.075, K = 0.2; with the Lewis fit of each (analysis_node's lewis_slope).
name: fig3b
title: "Fig. 3b: area of n-sided cells (confluent, cases I-IV)"
base: ../confluent.yaml
zip:
  - params.J: [0.375, 0.375, 0.075, 0.075]
    params.K: [0.2, 0.45, 0.5, 0.2]
seeds: {from: 1, count: 4}
cycles: 4000
analysis: {from_cycle: 1000}
plot: ../../plots/fig3b.gp
pictures:
  - {point: 0, color: sides}
  - {point: 1, color: sides}
  - {point: 2, color: sides}
  - {point: 3, color: sides}
