# fig5.gp - Figs. 5a-b: stress (Eq. 26) and junctional tension at the island centre against
# the island radius in rows.
panels_x = 2
load plots."/lib.gp"
set multiplot layout 1, 2 title title."\n{/*0.8 ".units_text."}"
set xlabel "island radius (rows)"
set title "a) centre stress"
set ylabel "stress (force / length)"
plot points using "scene.radius":"center_stress":"center_stress_sem" with yerrorlines notitle
set title "b) centre junctional tension"
set ylabel "tension (energy / length)"
plot points using "scene.radius":"center_tension":"center_tension_sem" with yerrorlines notitle
unset multiplot
