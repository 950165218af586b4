#!/usr/bin/env bash
# calibrate_island.sh - the sweeps behind docs/calibration.md (gamma, rho, chi on the island).
# usage: scripts/calibrate_island.sh [BUILD_DIR]   (default: build); ~2 minutes per sweep,
# ~25 s per run of the remodelled island at the end
# Prints one summary line per run (see bench/calib_island.c for the columns); the full per-row
# table of the defaults is printed first.
set -euo pipefail
B="${1:-build}/calib_island"
[ -x "$B" ] || { echo "calibrate_island.sh: $B not found (build the project first)" >&2; exit 1; }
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
echo "== the remodelled island (issue 10; docs/calibration.md): the protocol of config/island.yaml"
R="radius=8 anneal=20000 anneal_chi=0.07 chi=0.05 burn=30000 cycles=36000"
for a in "" gamma=0.3 rho=0.1; do
  echo "${a:-defaults} $("$B" $R $a | grep -E '^(summary|remodel)' | tr '\n' ' ')"
done
