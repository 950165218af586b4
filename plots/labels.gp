# labels.gp - lab[p + 1] = "KEY = value" of each point p, for legends (needs key, np).
array lab[np]
do for [p = 0:np - 1] {
  stats points using (at(p, key)) nooutput
  lab[p + 1] = sprintf("%s = %g", key, STATS_max)
}
