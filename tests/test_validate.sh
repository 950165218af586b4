#!/usr/bin/env bash
# test_validate - scripts/validate.sh (docs/validation.md): bad arguments are refused with the
# value and what is allowed; numbers over seeds are the mean +- sd/sqrt(n) of the runs'
# summaries and profiles; a short real run goes through sim_node and analysis_node.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export EPI_BUILD_DIR="$B"
V="$S/scripts/validate.sh"

"$V" fig9z >"$T/err" 2>&1; rc=$?
check "an unknown section is refused (rc $rc)" '[ $rc -eq 2 ] && grep -q "unknown section .fig9z." "$T/err" && grep -q "fig5" "$T/err"'
"$V" fig5 --seeds "1 x" >"$T/err" 2>&1; rc=$?
check "a bad seed is refused (rc $rc)" '[ $rc -eq 2 ] && grep -q "x. is not a seed" "$T/err"'
"$V" fig5 --jobs 0 >"$T/err" 2>&1; rc=$?
check "--jobs 0 is refused (rc $rc)" '[ $rc -eq 2 ] && grep -q "jobs" "$T/err"'

# Three made-up runs with known numbers: centre stress 1, 2, 4 (x 10^-3) -> mean 2.333,
# sd 1.528, se 0.8819; row 2 traction 0.1, 0.2, 0.3 -> 0.2 +- 0.05774.
for s in 1 2 3; do
  d="$T/v/runs/island-R8-s$s"
  mkdir -p "$d" "$T/v/runs/stripe-s$s"
  cs=$(awk -v s=$s 'BEGIN { print (s == 3 ? 4 : s) * 1e-3 }')
  printf 'scene: island\ncenter_stress: %s\nedge_traction: 0.001\ncenter_tension: 0.5\n' "$cs" >"$d/summary.yaml"
  {
    echo "row,n_cells,traction,traction_sem,stress,stress_sem,offset"
    echo "1,50,0.001,1e-05,0.001,1e-05,1.0"
    echo "2,40,$(awk -v s=$s 'BEGIN { print s / 10 }'),1e-05,0.0012,1e-05,0.5"
  } >"$d/profile.csv"
  cp "$d/summary.yaml" "$d/profile.csv" "$T/v/runs/stripe-s$s/"
done
"$V" fig4c --print-only --seeds "1 2 3" --out "$T/v" --img "$T/img" >"$T/out" 2>&1; rc=$?
check "print-only on made-up runs exits 0 (rc $rc)" '[ $rc -eq 0 ]'
check "centre stress over 3 seeds is 2.333e-3 +- 8.8e-4" 'grep -q "centre stress: island 0.002333 +- 0.00088 (n=3)" "$T/out"'
check "row-2 traction over 3 seeds is 0.2 +- 0.06" 'grep -q "^| 2 | 0.2 +- 0.06 |" "$T/out"'
check "the traction plot is written" '[ -s "$T/img/fig4c_traction.png" ]'
"$V" fig4c --print-only --seeds "1 2" --out "$T/v" --img "$T/img" >"$T/out2" 2>&1
check "--seeds chooses the runs (1, 2: 1.5e-3 +- 5e-4)" 'grep -q "centre stress: island 0.0015 +- 0.0005 (n=2)" "$T/out2"'

# A real, short run (protocol shortened through the environment): island and stripe, seed 1.
VALIDATE_ANNEAL=50 VALIDATE_FROM=100 VALIDATE_CYCLES=160 \
  "$V" fig4d --seeds 1 --out "$T/r" --img "$T/rimg" >"$T/rout" 2>&1; rc=$?
check "a short real run exits 0 (rc $rc)" '[ $rc -eq 0 ]'
check "both scenes were analysed" '[ -s "$T/r/runs/island-R8-s1/summary.yaml" ] && [ -s "$T/r/runs/stripe-s1/summary.yaml" ]'
check "the log of seed 1 is kept for pictures" '[ -s "$T/r/runs/island-R8-s1/run.lcmlog" ]'
first=$(key "$T/r/runs/island-R8-s1" first_cycle)
last=$(key "$T/r/runs/island-R8-s1" last_cycle)
check "sampled from VALIDATE_FROM to VALIDATE_CYCLES ($first-$last)" '[ "$first" -ge 100 ] && [ "$last" -eq 160 ]'
edge=$(awk -F'[ |+-]+' '/^\| 1 \|/ { print $3; exit }' "$T/rout")
check "the offset table has an edge row with a positive offset ($edge)" 'awk -v e="$edge" "BEGIN { exit !(e > 0.01) }"'
"$V" fig4d --seeds 1 --out "$T/r" --img "$T/rimg" >"$T/rout2" 2>&1
check "a second call runs nothing" '! grep -q "runs to do" "$T/rout2"'
echo "test_validate: $fails failed"
[ "$fails" = 0 ]
