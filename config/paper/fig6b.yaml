# Fig. 6b: traction, stress (i), offset (ii) and tension (iii) against row at three
# contractilities K (island radius 8, J = 0.375, h0 = 0.01, s = 0.001, c = 400).
name: fig6b
title: "Fig. 6b: profiles against contractility K"
base: ../island.yaml
grid:
  params.K: [0.3, 0.45, 0.6]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 6000}   # counted from the end of an anneal of chi, if the base has one
analysis: {from_cycle: {after_anneal: 2000}}
plot: ../../plots/fig6.gp
