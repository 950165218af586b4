# lib.gp - loaded by every figure script (plots/*.gp) after it sets panels_x, panels_y:
# the tables, the terminal, the number of seeds and of points, and the styles.
#
# Variables (gnuplot -e, as scripts/reproduce sets them; defaults for running by hand):
#   dir   the sweep's output directory with points.csv, profiles.csv, runs.csv (".")
#   out   the plot's path without extension (dir/NAME)
#   ext   png (pngcairo) or pdf (pdfcairo)
#   key   the first varied key of the spec (epi_sweep get SPEC keys), for legends
#   title the spec's title
if (!exists("dir")) dir = "."
if (!exists("ext")) ext = "png"
if (!exists("out")) out = dir."/plot"
if (!exists("title")) title = ""
if (!exists("panels_x")) panels_x = 1
if (!exists("panels_y")) panels_y = 1
points = dir."/points.csv"
profiles = dir."/profiles.csv"
runs = dir."/runs.csv"
set datafile separator ","
set datafile columnheaders
set datafile missing "nan"
if (ext eq "pdf") {
  eval sprintf('set terminal pdfcairo enhanced color font "Sans,8" size %gcm,%gcm', 9*panels_x, 7*panels_y + 1)
} else {
  set terminal pngcairo enhanced color font "Sans,11" size int(560*panels_x),int(420*panels_y + 50)
}
set output out.".".ext
stats points using "n_seeds" nooutput
seeds_text = STATS_min == STATS_max ? sprintf("%d seed%s", STATS_min, STATS_min == 1 ? "" : "s") \
                                    : sprintf("%d-%d seeds", STATS_min, STATS_max)
stats points using "point" nooutput
np = int(STATS_max) + 1
units_text = "model units (lengths in a0^{1/2}); mean {/Symbol \261} sem over ".seeds_text
# the value of column c at point p (NaN elsewhere), for one series per point
at(p, c) = column("point") == p ? column(c) : NaN
set style line 1 lc rgb "#1b6ca8" lw 1.6 pt 7 ps 0.8
set style line 2 lc rgb "#d1495b" lw 1.6 pt 5 ps 0.8
set style line 3 lc rgb "#2e933c" lw 1.6 pt 9 ps 0.9
set style line 4 lc rgb "#edae49" lw 1.6 pt 11 ps 0.9
set style line 5 lc rgb "#6a4c93" lw 1.6 pt 13 ps 0.9
set style line 6 lc rgb "#555555" lw 1.6 pt 3 ps 0.9
set style line 9 lc rgb "#888888" lw 1 dt 2
set style increment user
set grid lc rgb "#dddddd"
set key top right
