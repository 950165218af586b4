# fig2b.gp - Fig. 2b: hexagonal order against K (annealed confluent monolayers): the
# fraction of hexagons and the shape index P / sqrt(A) (regular hexagon 3.722).
panels_x = 2
load plots."/lib.gp"
set multiplot layout 1, 2 title title."\n{/*0.8 ".units_text."}"
set xlabel "contractility K"
set title "hexagon fraction"
set ylabel "fraction of cells with 6 sides"
set yrange [0:1]
plot points using "params.K":"hexagon_fraction":"hexagon_fraction_sem" with yerrorlines notitle
set yrange [*:*]
set title "shape index"
set ylabel "P / A^{1/2} (dimensionless)"
plot points using "params.K":"shape_index":"shape_index_sem" with yerrorlines notitle, \
     2*sqrt(2*sqrt(3)) with lines ls 9 title "regular hexagon"
unset multiplot
