# Fig. 4e on a stripe: the orientation of the apical long axis to the direction normal to
# the edge, per row from the free edges of a stripe (config/stripe.yaml: 24 cells periodic
# along x, 10 rows wide, J = 0.375, K = 0.45, h0 = 0.01), with the substrate and without it
# (the control: the same stripe with no basal layer).  docs/validation.md, "Fig. 4e", reads
# it beside the radius-8 island of fig4.yaml; scripts/fig4e runs the same cases by hand.
name: fig4e
title: "Fig. 4e: orientation of edge cells (stripe 24 x 10)"
base: ../stripe.yaml
grid:
  substrate.enabled: [true, false]
seeds: {from: 1, count: 4}
cycles: {after_anneal: 34000}   # the base's protocol: 20000 cycles of basal burn-in after the anneal, then 14000 sampled
analysis: {from_cycle: {after_anneal: 20000}}   # run.sample_from of config/stripe.yaml (docs/model.md, docs/numerics.md)
plot: ../../plots/fig4e.gp
pictures:
  - {point: 0, color: aspect}
