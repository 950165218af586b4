# suppl2bc.gp - Suppl. Figs. 2b, 2c: apical-basal offset against row, one series per value
# of the varied key (motility h0 in 2b, stiffness s in 2c).
load plots."/lib.gp"
load plots."/labels.gp"
set title title."\n{/*0.8 ".units_text."}"
set xlabel "row from the edge"
set ylabel "offset |{/Symbol D}r| (length)"
set xtics 1
set offsets 0.3, 0.3, 0, 0
plot for [p = 0:np - 1] profiles using "row":(at(p, "offset")):"offset_sem" with yerrorlines title lab[p + 1] noenhanced
