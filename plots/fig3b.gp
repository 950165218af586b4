# fig3b.gp - Fig. 3b: <a_n>/<a> against the number of sides n, one series per case (point),
# with each case's Lewis fit a_n/<a> = slope n + intercept (analysis_node's GSL fit,
# averaged over seeds).
load plots."/lib.gp"
array cs[4] = ["I", "II", "III", "IV"]
array sl[np]; array ic[np]; array Jv[np]; array Kv[np]
do for [p = 0:np - 1] {
  stats points using (at(p, "lewis_slope")) nooutput; sl[p + 1] = STATS_max
  stats points using (at(p, "lewis_intercept")) nooutput; ic[p + 1] = STATS_max
  stats points using (at(p, "params.J")) nooutput; Jv[p + 1] = STATS_max
  stats points using (at(p, "params.K")) nooutput; Kv[p + 1] = STATS_max
}
case(p) = sprintf("%s: J = %g, K = %g, slope %.3f", p < 4 ? cs[p + 1] : sprintf("%d", p), Jv[p + 1], Kv[p + 1], sl[p + 1])
set title title."\n{/*0.8 ".units_text."}"
set xlabel "number of sides n"
set ylabel "<a_n> / <a> (dimensionless)"
set xrange [2.5:10.5]
set key top left
# the classes in long form (point, n, ratio, sem), whatever classes the summaries have
classes = sprintf("< awk -F, -f %s/classes.awk %s", plots, points)
plot for [p = 0:np - 1] classes using "n":(at(p, "ratio")):"sem" with yerrorbars ls (p + 1) title case(p), \
     for [p = 0:np - 1] [3:10] '+' using 1:(sl[p + 1] * $1 + ic[p + 1]) with lines ls (p + 1) notitle
