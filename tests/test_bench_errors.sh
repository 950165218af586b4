# test_bench_errors.sh - build/bench_errors (docs/numerics.md, "How long must I run?") on
# synthetic series whose answers are known: 8 seeds, a state every 20 cycles over 0..20000;
#  - `flat`: AR(1) noise (phi 0.9, tau_int 9.5 states, sd 0.01) around 1 with a transient of +5 over cycles < 2000;
#  - `ramp`: the same noise around 1 + 2e-5 x cycle (no stationary part: the halves of a
#    4000-cycle window differ by 0.04, 4 noise standard deviations).
# Checks: the transient's cut is detected at or after cycle 2000; --start latest / each / CYCLE /
# --longest place the windows where they say; the drift over the seeds is significant for
# `ramp` and not for `flat`; a bad --start is a usage error naming the value.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
for s in 1 2 3 4 5 6 7 8; do
  awk -v seed=$s 'BEGIN { srand(seed); print "cycle,flat,ramp"; a = 0; b = 0
    for (c = 0; c <= 20000; c += 20) {
      # Gaussian noise by Box-Muller, AR(1) with phi = 0.9, stationary sd 0.00436 / sqrt(0.19)
      g1 = sqrt(-2 * log(1 - rand())) * cos(6.283185307 * rand())
      g2 = sqrt(-2 * log(1 - rand())) * cos(6.283185307 * rand())
      a = 0.9 * a + 0.00436 * g1; b = 0.9 * b + 0.00436 * g2
      printf "%d,%.9g,%.9g\n", c, 1 + a + (c < 2000 ? 5 : 0), 1 + 2e-5 * c + b } }' \
    >"$T/s$s.csv"
done
be() { "$B/bench_errors" --label synth "$@" "$T"/s[1-8].csv; }
be --start latest >"$T/latest.md" 2>"$T/latest.err"
rc=$?
check "--start latest: exit $rc" '[ "$rc" = 0 ] && grep -q "^Burn-in used: " "$T/latest.md"'
cut=$(awk -F'|' '$2 ~ /^ flat / && $3 ~ / of 8 / { gsub(/ /, "", $5); print $5 }' "$T/latest.md")
# MSER-5 cuts at the transient's end or, in a correlated series, at a later excursion (here
# 1500 cycles = 8 tau_int later with these seeds; 5000 leaves room for other awks), never
# before the end
check "the transient's latest cut ($cut) is at cycle 2000..5000" 'num "$cut" ">=" 2000 && num "$cut" "<=" 5000'
check "ramp: MSER finds no stationary part in some seed" \
  'awk -F"|" "\$2 ~ /^ ramp / { split(\$4, n, \" \"); exit !(n[1] > 0) }" "$T/latest.md"'
be --start each >"$T/each.md"
fl=$(awk -F'|' '$2 ~ /^ flat / && $4 ~ /^ [0-9]+ $/ { gsub(/ /, "", $3); print $3; exit }' "$T/each.md")
check "--start each: flat's windows start at its own cut ($fl)" '[ "$fl" = "$cut" ]'
be --start 5000 --longest 4000 >"$T/fixed.md"
check "--start 5000 --longest 4000: the longest window is [5000, 9000]" \
  'grep -q "^| flat | 5000 | 4000 |" "$T/fixed.md" && ! grep -q "^| flat | 5000 | 8000 |" "$T/fixed.md"'
zr=$(awk -F'|' '$2 ~ /^ ramp / && $4 ~ /^ 4000 $/ { gsub(/ /, "", $12); print $12 }' "$T/fixed.md")
zf=$(awk -F'|' '$2 ~ /^ flat / && $4 ~ /^ 4000 $/ { gsub(/ /, "", $12); print $12 }' "$T/fixed.md")
dr=$(awk -F'|' '$2 ~ /^ ramp / && $4 ~ /^ 4000 $/ { gsub(/[ %+]/, "", $11); print $11 }' "$T/fixed.md")
check "ramp: drift over the seeds $dr% (expected 2e-5 x 2000 / 1.14 = 3.5%)" 'num "$dr" ">" 2.8 && num "$dr" "<" 4.2'
check "ramp: drift z $zr > 4" 'num "$zr" ">" 4'
check "flat after its burn-in: drift z $zf within +-6 (t, 7 degrees of freedom: 0.05% false alarms)" 'num "$zf" ">" -6 && num "$zf" "<" 6'
"$B/bench_errors" --start soon "$T"/s[1-8].csv >/dev/null 2>"$T/bad.err"
rc=$?
check "--start soon: usage error (exit $rc) naming the value" '[ "$rc" = 2 ] && grep -q "start .soon." "$T/bad.err"'
"$B/bench_errors" --start 30000 "$T"/s[1-8].csv >/dev/null 2>"$T/out.err"
rc=$?
check "--start 30000 beyond the series: exit $rc, says so" '[ "$rc" = 2 ] && grep -q "outside the series" "$T/out.err"'
[ "$fails" = 0 ] || { cat "$T/fixed.md" "$T"/*.err; }
echo "test_bench_errors: $fails failed"
[ "$fails" = 0 ]
