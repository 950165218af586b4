# fig6.gp - Figs. 6a, 6b: traction, stress (i), offset (ii) and tension (iii) against row,
# one series per value of the varied key (h0 for 6a, K for 6b).
panels_x = 2; panels_y = 2
load plots."/lib.gp"
load plots."/labels.gp"
set multiplot layout panels_y, panels_x title title."\n{/*0.8 ".units_text."}"
set xlabel "row from the edge"
set xtics 1
set offsets 0.3, 0.3, 0, 0
set title "i) radial traction"
set ylabel "traction (force)"
plot for [p = 0:np - 1] profiles using "row":(at(p, "traction")):"traction_sem" with yerrorlines title lab[p + 1] noenhanced
set key top left
set title "i) monolayer stress"
set ylabel "stress (force / length)"
plot for [p = 0:np - 1] profiles using "row":(at(p, "stress")):"stress_sem" with yerrorlines title lab[p + 1] noenhanced
set key top right
set title "ii) apical-basal offset"
set ylabel "offset (length)"
plot for [p = 0:np - 1] profiles using "row":(at(p, "offset")):"offset_sem" with yerrorlines title lab[p + 1] noenhanced
set key top left
set title "iii) junctional tension"
set ylabel "tension (energy / length)"
plot for [p = 0:np - 1] profiles using "row":(at(p, "tension")):"tension_sem" with yerrorlines title lab[p + 1] noenhanced
unset multiplot
