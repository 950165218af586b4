# crossing.awk - for fig2c.gp: in points.csv, for each value of the group column G (J),
# the x (K) where f changes sign between two neighbouring x, by linear interpolation.
# f = column Y (mode "col"), or f = x - K0_eff with K0_eff the column k0_effective when the
# summaries have it, else 3 J / (q sqrt(a0 zeta)) from the shape index q (mode "k0eff").
#   awk -F, -v G=params.J -v X=params.K -v Y=mean_tension -v mode=col -f crossing.awk points.csv
BEGIN { OFS = ","; if (a0 == "") a0 = 1; if (zeta == "") zeta = 1 }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; print G, X; next }   # a header: gnuplot reads one
{
  g = $c[G]; x = $c[X]
  if (mode == "col") f = $c[Y]
  else {
    k0 = ("k0_effective" in c) ? $c["k0_effective"] : "nan"
    if (k0 == "nan" || k0 == "") k0 = 3 * g / ($c["shape_index"] * sqrt(a0 * zeta))
    f = x - k0
  }
  if (f == "nan") next
  if (g == lastg && (lastf < 0) != (f < 0)) print g, lastx + (x - lastx) * (0 - lastf) / (f - lastf)
  lastg = g; lastx = x; lastf = f
}
