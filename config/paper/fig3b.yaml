# Fig. 3b: <a_n>/<a> against the number of sides n for the paper's four cases (confluent):
# I J = 0.375, K = 0.2 (soft); II J = 0.375, K = 0.45 (hard); III J = 0.075, K = 0.5;
# IV J = 0.075, K = 0.2; with the Lewis fit of each (analysis_node's lewis_slope).
name: fig3b
title: "Fig. 3b: area of n-sided cells (confluent, cases I-IV)"
base: ../confluent.yaml
# Protocol (docs/model.md, "The confluent sampling chi"): config/confluent.yaml's anneal of
# chi from 0.07 over 20000 cycles to chi = K / 9, then 4000 cycles sampled.
zip:
  - params.J: [0.375, 0.375, 0.075, 0.075]
    params.K: [0.2, 0.45, 0.5, 0.2]
    params.chi: [0.02222, 0.05, 0.05556, 0.02222]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 4000}
analysis: {from_cycle: {after_anneal: 0}}
plot: ../../plots/fig3b.gp
pictures:
  - {point: 0, color: sides}
  - {point: 1, color: sides}
  - {point: 2, color: sides}
  - {point: 3, color: sides}
