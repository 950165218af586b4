# fig4.gp - Figs. 4c-f: profiles against row from the island edge (profiles.csv), one
# series per point: traction and stress (c), apical-basal offset (d), orientation of the
# apical long axis to the radial direction (e, random orientation marked), tension (f).
panels_x = 3; panels_y = 2
load plots."/lib.gp"
set multiplot layout panels_y, panels_x title title."\n{/*0.8 ".units_text."}"
set xlabel "row from the edge"
set xtics 1
set offsets 0.3, 0.3, 0, 0
set title "c) radial traction |F_{p,r}|"
set ylabel "traction (force)"
plot profiles using "row":"traction":"traction_sem" with yerrorlines notitle
set title "c) monolayer stress (Eq. 26)"
set ylabel "stress (force / length)"
plot profiles using "row":"stress":"stress_sem" with yerrorlines notitle
set title "d) apical-basal offset |{/Symbol D}r|"
set ylabel "offset (length)"
plot profiles using "row":"offset":"offset_sem" with yerrorlines title "total", \
     "" using "row":"offset_normal":"offset_normal_sem" with yerrorlines title "normal to edge", \
     "" using "row":"offset_parallel":"offset_parallel_sem" with yerrorlines title "parallel"
set title "e) long axis against the radial direction"
set ylabel "orientation"
set yrange [-1:1]
set key bottom right
plot profiles using "row":"abscos":"abscos_sem" with yerrorlines title "<|cos {/Symbol q}|>", \
     "" using "row":"cos2theta":"cos2theta_sem" with yerrorlines title "<cos 2{/Symbol q}>", \
     2/pi with lines ls 9 title "random |cos {/Symbol q}| = 2/{/Symbol p}", \
     0 with lines ls 9 lc rgb "#bbbbbb" title "random cos 2{/Symbol q} = 0"
set yrange [*:*]
set key top left
set title "f) junctional tension"
set ylabel "tension (energy / length)"
plot profiles using "row":"tension":"tension_sem" with yerrorlines notitle
unset multiplot
