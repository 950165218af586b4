# classes.awk - for fig3b.gp: points.csv's area_ratio.N columns (whichever classes N the
# summaries have) in long form, one line per point and class: point,n,ratio,sem.
BEGIN { OFS = ","; print "point", "n", "ratio", "sem" }
NR == 1 {
  for (i = 1; i <= NF; i++) {
    c[$i] = i
    if ($i ~ /^area_ratio\.[0-9]+$/) { n = substr($i, 12); cls[n] = i }
  }
  next
}
{ for (n in cls) if ($cls[n] != "nan") print $c["point"], n, $cls[n], $(cls[n] + 1) }
