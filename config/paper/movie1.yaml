# Suppl. Movie 1: an expanding island (10 x 10 cells compressed to zeta = 0.7, released at
# cycle 200), with the basal contours; pink shading is the apical aspect ratio, green the
# long axis.  scripts/reproduce movie1 makes the MP4 and stills at cycles 0, 200, 400, 1000.
name: movie1
title: "Suppl. Movie 1: expanding island"
base: ../expanding_island.yaml
set: {substrate.contours: true}
seeds: [1]
analysis: {from_cycle: 1000}
pictures:
  - {point: 0, cycle: 0, color: aspect}
  - {point: 0, cycle: 200, color: aspect}
  - {point: 0, cycle: 400, color: aspect}
  - {point: 0, cycle: 1000, color: aspect}
  - {point: 0, color: aspect}
movie: {point: 0, every: 1, color: aspect}
