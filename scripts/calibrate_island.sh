#!/usr/bin/env bash
# calibrate_island.sh - the sweeps behind docs/calibration.md (gamma, rho, chi, c on the island).
# usage: scripts/calibrate_island.sh [BUILD_DIR] [remodelled|summarise]   (default: build)
#   ~2 minutes per sweep on the frozen lattice; then the remodelled island (the protocol of
#   config/island.yaml), every point at seeds $SEEDS (default "1 2 3 4"), ~25 s CPU per run
#   (8 points x 4 seeds: ~13 CPU minutes); "remodelled" runs only that last part.  POINTS
#   (default: all of them, below) picks which of its points to run, e.g. POINTS="defaults
#   gamma=0.3".  "summarise" reads such per-run lines (of an interrupted run's output, or of
#   runs split over several processes) on stdin and prints only the table over the seeds.
# Prints one summary line per run (see bench/calib_island.c for the columns); the full per-row
# table of the defaults is printed first; the remodelled part ends with a table of the mean
# and standard error over the seeds of each point.
set -euo pipefail
B="${1:-build}/calib_island"
[ -x "$B" ] || { echo "calibrate_island.sh: $B not found (build the project first)" >&2; exit 1; }
summarise() { # the per-run lines on stdin -> mean +- standard error over the seeds per point
  echo "== mean +- standard error over the seeds (n = number of seeds)"
  # fields: $5 Tr1, $7 Tr4/Tr1, $9 off1, $11 off4/off1, $13 cos2_1, $15 T_centre/T_edge,
  # $18 interior hexagons, $20 interior quads, $22 removals, $24 t1, $33 CPU seconds
  awk 'NF { k = $1; if (!(k in n)) order[++np] = k; n[k]++
            for (f = 1; f <= 11; f++) { v = $(col[f]); s1[k, f] += v; s2[k, f] += v * v } }
       BEGIN { split("5 7 9 11 13 15 18 20 22 24 33", col, " ")
               split("Tr1 Tr4/Tr1 off1 off4/off1 cos2_1 Tc/Te int_hex int_quads removals t1 cpu_s", name, " ") }
       END { printf "%-10s %2s", "point", "n"; for (f = 1; f <= 11; f++) printf " %20s", name[f]; print ""
             for (i = 1; i <= np; i++) { k = order[i]; printf "%-10s %2d", k, n[k]
               for (f = 1; f <= 11; f++) { m = s1[k, f] / n[k]; v = n[k] > 1 ? (s2[k, f] - n[k] * m * m) / (n[k] - 1) : 0
                 printf " %11.4g +- %-6.2g", m, sqrt((v > 0 ? v : 0) / n[k]) }
               print "" } }'
}
if [ "${2:-}" = summarise ]; then
  grep -E '^[^ ]+ seed=[0-9]+ summary ' | summarise
  exit 0
fi
if [ "${2:-}" != remodelled ]; then
  echo "== defaults, radius 7 and 8, seed 1 (full tables)"
  "$B"
  "$B" radius=8 cycles=8000
  echo "== one-at-a-time sweep around the defaults (radius 7, seed 1)"
  for g in 0.02 0.05 0.1 0.3 1.0; do echo "gamma=$g $("$B" gamma=$g | grep summary)"; done
  for r in 0.0 0.02 0.1 0.2; do echo "rho=$r $("$B" rho=$r | grep summary)"; done
  for c in 0.001 0.002 0.01 0.02; do echo "chi=$c $("$B" chi=$c | grep summary)"; done
  echo "== seed scatter (radius 7), row-4 traction and its SEM at the end"
  for c in 0.002 0.005 0.02; do for r in 0.05 0.1; do for s in 1 2 3; do
    out=$("$B" chi=$c rho=$r seed=$s)
    echo "chi=$c rho=$r seed=$s $(grep summary <<<"$out") row4 $(awk '$1==4{print $2, $3}' <<<"$out")"
  done; done; done
  echo "== apical spring scale c (not calibrated here; for comparison)"
  for c in 40 4; do echo "c=$c $("$B" c=$c | grep summary)"; done
  echo "== euler integrator at the defaults"
  "$B" integrator=euler | grep summary
fi
echo "== the remodelled island (issue 10; docs/calibration.md): the protocol of config/island.yaml"
R="radius=8 anneal=20000 anneal_chi=0.07 chi=0.05 burn=40000 cycles=54000"
SEEDS="${SEEDS:-1 2 3 4}"
POINTS="${POINTS:-defaults gamma=0.3 rho=0.1 c=40 c=4 chi=0.06 gamma=0.03 rho=0.02}"
TIMEFORMAT='%U %S'
lines=""
for a in $POINTS; do
  for s in $SEEDS; do
    # calib_island's chi is the sampling chi: the anneal ends at it (chi=0.06: 0.07 -> 0.06)
    arg=${a#defaults}
    out=$( { time "$B" $R $arg seed=$s; } 2>&1 )
    cpu=$(tail -n 1 <<<"$out" | awk '{ printf "%.1f", $1 + $2 }')
    line="$a seed=$s $(grep -E '^(summary|remodel)' <<<"$out" | tr '\n' ' ')cpu $cpu"
    echo "$line"
    lines+="$line"$'\n'
  done
done
summarise <<<"$lines"
