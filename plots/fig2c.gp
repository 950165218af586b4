# fig2c.gp - Fig. 2c: the (J, K) phase diagram of mean junctional tension (confluent),
# with the soft/hard boundary: measured (where the tension changes sign), Eq. 24 for
# hexagons (K0 = 0.806 J), and K0_eff from the measured shape index (MODEL.md).
panels_x = 1.3; panels_y = 1.3
load plots."/lib.gp"
if (!exists("a0")) a0 = 1.0
if (!exists("zeta")) zeta = 1.0
eta6 = (6.0 / 4) / tan(pi / 6)
k0hex(J) = sqrt(eta6 / (4 * a0 * zeta)) * J
# the grid: J outer, K inner (as the spec lists them); half steps for the boxes
stats points using "params.J" nooutput
Jmin = STATS_min; Jmax = STATS_max; n = STATS_records
stats points using "params.K" nooutput
Kmin = STATS_min; Kmax = STATS_max
stats points using (column("params.J") == Jmin ? 1 : NaN) nooutput
nK = STATS_records; nJ = n / nK
dK = nK > 1 ? (Kmax - Kmin) / (nK - 1) / 2 : 0.02
dJ = nJ > 1 ? (Jmax - Jmin) / (nJ - 1) / 2 : 0.02
stats points using "mean_tension" nooutput
tmax = abs(STATS_min) > abs(STATS_max) ? abs(STATS_min) : abs(STATS_max)
awk = sprintf("< awk -F, -v G=params.J -v X=params.K -v a0=%g -v zeta=%g -f %s/crossing.awk", a0, zeta, plots)
set title title."\n{/*0.8 ".units_text."; colour: mean tension (energy / length)}"
set xlabel "contractility K"
set ylabel "adhesion J"
set palette defined (-1 "#2166ac", 0 "#f7f7f7", 1 "#b2182b")
set cbrange [-tmax:tmax]
set cblabel "mean tension"
set xrange [Kmin - dK:Kmax + dK]
set yrange [Jmin - dJ:Jmax + dJ]
set key outside bottom center horizontal
set bmargin 7.5
plot points using "params.K":"params.J":(dK):(dJ):"mean_tension" with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     awk." -v Y=mean_tension -v mode=col ".points using 2:1 with linespoints ls 6 lw 2 title "measured T = 0", \
     [Jmin - dJ:Jmax + dJ] '+' using (k0hex($1)):1 with lines ls 2 dt 2 lw 2 title "Eq. 24, hexagons", \
     awk." -v mode=k0eff ".points using 2:1 with linespoints ls 3 dt 3 lw 2 title "K_0^{eff} from the shape index"
