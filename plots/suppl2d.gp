# suppl2d.gp - Suppl. Fig. 2d: junctional tension against row before (point 0, K_scale 1)
# and after (point 1) raising K of the 4 central cells by 20%, and the change per row.
panels_x = 2
load plots."/lib.gp"
load plots."/labels.gp"
set multiplot layout 1, 2 title title."\n{/*0.8 ".units_text."}"
set xlabel "row from the edge"
set xtics 1
set offsets 0.3, 0.3, 0, 0
set title "tension"
set ylabel "tension (energy / length)"
plot for [p = 0:1] profiles using "row":(at(p, "tension")):"tension_sem" with yerrorlines title lab[p + 1] noenhanced
# the change: the two profiles by row, through arrays
stats profiles using "row" nooutput
nr = int(STATS_max)
array T0[nr]; array S0[nr]; array T1[nr]; array S1[nr]
# a row that only one of the two points has (the centre cell of an island with one row more)
# stays NaN, and its change is not drawn
do for [i = 1:nr] { T0[i] = NaN; S0[i] = NaN; T1[i] = NaN; S1[i] = NaN }
stats profiles using (column("point") == 0 ? (T0[int(column("row"))] = column("tension"), S0[int(column("row"))] = column("tension_sem")) : \
                      (T1[int(column("row"))] = column("tension"), S1[int(column("row"))] = column("tension_sem"))) nooutput
set title "change with the 4 central cells at 1.2 K"
set ylabel "{/Symbol D} tension (energy / length)"
set xzeroaxis ls 9
set datafile nocolumnheaders # an array has no header line
plot T1 using 1:(T1[$1] - T0[$1]):(sqrt(S0[$1]**2 + S1[$1]**2)) with yerrorlines ls 2 title "after - before"
unset multiplot
