# fig4e.gp - Fig. 4e on the stripe (config/paper/fig4e.yaml): per row from the edge, the
# orientation of the apical long axis to the edge normal, <|cos theta|> (random 2/pi) and
# <cos 2 theta> (random 0; > 0 radial, < 0 along the edge), and the aspect ratio, one series
# per point (the substrate on and off).
panels_x = 3; panels_y = 1
load plots."/lib.gp"
# the legend of point p: the varied key's value as points.csv spells it (a boolean here,
# which labels.gp's numeric %g cannot print)
array lab[np]
do for [p = 0:np - 1] {
  lab[p + 1] = key." = ".system(sprintf("awk -F, -v k='%s' -v p=%d 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == k) c = i } NR > 1 && $1 == p { print $c; exit }' '%s'", key, p, points))
}
set multiplot layout panels_y, panels_x title title."\n{/*0.8 ".units_text."}"
set xlabel "row from the edge"
set xtics 1
set offsets 0.3, 0.3, 0, 0
set key bottom right
set title "e) <|cos {/Symbol q}|>"
set ylabel "<|cos {/Symbol q}|>"
plot for [p = 0:np - 1] profiles using "row":(at(p, "abscos")):"abscos_sem" with yerrorlines title lab[p + 1] noenhanced, \
     2/pi with lines ls 9 title "random 2/{/Symbol p}"
set title "e) <cos 2{/Symbol q}> (> 0 radial, < 0 along the edge)"
set ylabel "<cos 2{/Symbol q}>"
plot for [p = 0:np - 1] profiles using "row":(at(p, "cos2theta")):"cos2theta_sem" with yerrorlines title lab[p + 1] noenhanced, \
     0 with lines ls 9 title "random 0"
set title "aspect ratio of the apical shape"
set ylabel "aspect ratio"
set key top right
plot for [p = 0:np - 1] profiles using "row":(at(p, "aspect")):"aspect_sem" with yerrorlines title lab[p + 1] noenhanced
unset multiplot
