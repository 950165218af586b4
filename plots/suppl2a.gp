# suppl2a.gp - Suppl. Fig. 2a: apical-basal offset against row, total and its components
# normal and parallel to the edge.
load plots."/lib.gp"
set title title."\n{/*0.8 ".units_text."}"
set xlabel "row from the edge"
set ylabel "offset (length)"
set xtics 1
set offsets 0.3, 0.3, 0, 0
plot profiles using "row":"offset":"offset_sem" with yerrorlines title "total", \
     "" using "row":"offset_normal":"offset_normal_sem" with yerrorlines title "normal to edge", \
     "" using "row":"offset_parallel":"offset_parallel_sem" with yerrorlines title "parallel to edge"
