# Suppl. Movie 1: an expanding island (10 x 10 cells compressed to zeta = 0.7), annealed while
# confined and released at cycle 20000, the end of the anneal (config/expanding_island.yaml;
# docs/model.md, "Remodelled scenes"), with the basal contours; pink shading is the apical
# aspect ratio, green the long axis.  scripts/reproduce movie1 makes the MP4 and stills at
# the release and 200, 400, 1000 and 3000 cycles after it.
name: movie1
title: "Suppl. Movie 1: expanding island"
base: ../expanding_island.yaml
set: {substrate.contours: true}
seeds: [1]
analysis: {from_cycle: {after_anneal: 0}}   # from the release
pictures:
  - {point: 0, cycle: 20000, color: aspect}
  - {point: 0, cycle: 20200, color: aspect}
  - {point: 0, cycle: 20400, color: aspect}
  - {point: 0, cycle: 21000, color: aspect}
  - {point: 0, color: aspect}
movie: {point: 0, every: 1, color: aspect}
