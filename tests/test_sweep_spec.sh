#!/usr/bin/env bash
# test_sweep_spec - epi_sweep reads sweep specs like the configs: the grid is the cartesian
# product of the grid keys and the zip groups (last fastest, seeds innermost), ranges expand
# to clean values, and bad specs are refused before anything runs with SPEC:LINE:COLUMN,
# the value and what is allowed.  Every shipped spec in config/paper/ is valid.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
sw="$B/epi_sweep"
spec() { printf 'base: %s/config/island.yaml\n%s\n' "$S" "$1" >"$T/s.yaml"; }
refused() { # what, expected message (grep -E)
  "$sw" plan "$T/s.yaml" >"$T/out" 2>"$T/err"; rc=$?; pat="$2"
  check "$1 (rc $rc: $(head -c 160 "$T/err"))" '[ $rc -eq 2 ] && grep -Eq -- "$pat" "$T/err" && [ ! -s "$T/out" ]'
}

spec 'grid:
  params.K: {from: 0.1, to: 0.5, step: 0.1}
  scene.radius: [3, 4]
zip:
  - {params.h0: [0.01, 0.02], params.s: [0.001, 0.002]}
seeds: {from: 5, count: 2}'
"$sw" plan "$T/s.yaml" --out "$T/o" >"$T/plan"; rc=$?
check "plan exits 0" '[ $rc -eq 0 ]'
check "5 K x 2 radii x 2 zipped x 2 seeds = 40 runs" '[ "$(wc -l <"$T/plan")" -eq 40 ] && [ "$("$sw" plan "$T/s.yaml" --count)" = 40 ]'
check "the range gives clean values (0.3, not 0.30000000000000004)" 'cut -f2 "$T/plan" | grep -q "params.K=0.3 " && ! grep -q 0000000 "$T/plan"'
check "run 0: first values, first seed, its directory" '[ "$(sed -n 1p "$T/plan")" = "$(printf "0\tparams.K=0.1 scene.radius=3 params.h0=0.01 params.s=0.001\tseed=5\t$T/o/runs/0000")" ]'
check "run 3: the zip group moves with one index (last factor fastest)" 'sed -n 4p "$T/plan" | grep -q "params.K=0.1 scene.radius=3 params.h0=0.02 params.s=0.002	seed=6"'
check "run 39: last values, last seed" 'sed -n 40p "$T/plan" | grep -q "params.K=0.5 scene.radius=4 params.h0=0.02 params.s=0.002	seed=6"'
"$sw" plan "$T/s.yaml" --yaml --out "$T/o" >"$T/plan.yaml"
check "plan --yaml lists the runs with their settings" 'grep -q "dir: $T/o/runs/0039" "$T/plan.yaml" && grep -q "set: {params.K: 0.5, scene.radius: 4, params.h0: 0.02, params.s: 0.002}" "$T/plan.yaml"'

spec 'grid: {params.K: [0.2, -1]}'; refused "a value out of range" 's.yaml:2:24: key .params.K.: value .-1. out of range, allowed \[0, 10\]'
spec 'grid: {params.Kx: [0.2]}'; refused "an unknown key, with the known ones" 's.yaml:2:8: unknown key .params.Kx., known in params: J, K,'
spec 'grid: {params.K: {from: 0.3, to: 0.1, step: 0.1}}'; refused "a range that runs backwards" 's.yaml:2:18: key .params.K.: range to 0.1 is below from 0.3'
spec 'grid: {params.K: {from: 0.1, to: 0.3}}'; refused "a range without step or count" 'needs from, to and one of step, count'
spec 'zip: [{scene.nx: [8, 12], scene.ny: [8]}]'; refused "zipped keys of unequal length" 's.yaml:2:37: zip group: key .scene.ny. has 1 values but .scene.nx. has 2'
spec 'grid: {run.seed: [1, 2]}'; refused "run.seed in the grid" 'key .run.seed. is set by the sweep'
spec 'grid: {params.K: [0.2, 0.2]}'; refused "a grid value given twice" 'value .0.2. is listed twice'
spec 'grid: {params.K: [0.2]}
zip: [{params.K: [0.3]}]'; refused "a key varied twice" 's.yaml:3:8: key .params.K. is varied twice \(first at .*s.yaml:2:19\)'
spec 'grid: {params.K: 0.3}'; refused "a single value in the grid" 'expected a list .* or a range'
spec 'seeds: [1, -2]'; refused "a negative seed" 's.yaml:2:12: seeds: value .-2. is not an integer in \[0, 4294967295\]'
spec 'colour: red'; refused "an unknown top-level key, with the allowed ones" 's.yaml:2:1: unknown key .colour., allowed name, title, base, set, grid'
spec 'analysis: {from_cycle: 60000}'; refused "an analysis window past the runs" 'run 0: analysis.from_cycle 60000 is not below the run.s 54000 cycles'
# counted from the anneal: 1000 + 500 cycles, analysis from 1000 + 600 is past the end
spec 'set: {run.anneal_cycles: 1000}
cycles: {after_anneal: 500}
analysis: {from_cycle: {after_anneal: 600}}'; refused "cycles and window counted from run.anneal_cycles" 'analysis.from_cycle 1600 is not below the run.s 1500 cycles'
spec 'set: {run.anneal_cycles: 1000}
cycles: {after_anneal: 500}
analysis: {from_cycle: {after_anneal: 400}}'
"$sw" plan "$T/s.yaml" --yaml >"$T/p.yaml" 2>"$T/err"; rc=$?
check "a window inside the annealed run is accepted" '[ $rc -eq 0 ] && grep -q "from_cycle_after_anneal: 400" "$T/p.yaml"'
spec 'pictures: [{point: 3}]'; refused "a picture of a point the grid does not have" 'pictures: point 3, allowed 0 .. 0'
spec 'pictures: [{point: 0, color: blue}]'; refused "a bad picture colour" "color .blue. is not one of row, aspect, sides, tension"
spec 'set: {substrate.integrator: euler}
grid: {params.gamma: [0.1, 3]}'; refused "a point that breaks a constraint between keys names the run and the key" 'run 1 \(params.gamma=3\): .*s.yaml:3:28: key .params.gamma.: value .3. makes the euler substrate update unstable'
printf 'base: nope.yaml\n' >"$T/s.yaml"; refused "a missing base" 's.yaml:1:7: base: .*nope.yaml: cannot open'
printf 'grid: {params.K: [0.2]\n' >"$T/s.yaml"; refused "a YAML syntax error" 's.yaml:[0-9]+:[0-9]+: YAML syntax error'
"$sw" frobnicate "$T/s.yaml" 2>"$T/err"; rc=$?
check "an unknown command is refused" '[ $rc -eq 2 ] && grep -q "unknown command .frobnicate., allowed plan, run-one, prepare, run-dir, collect, get" "$T/err"'
spec 'grid: {params.K: [0.2]}'
"$sw" run-one "$T/s.yaml" 1 --out "$T/o" 2>"$T/err"; rc=$?
check "run-one of an index past the plan is refused" '[ $rc -eq 2 ] && grep -q "INDEX.*has 1 runs" "$T/err"'

bad=0
for f in "$S"/config/paper/*.yaml; do
  "$sw" plan "$f" --count >/dev/null 2>"$T/err" || { bad=1; echo "$f: $(cat "$T/err")"; }
  p="$("$sw" get "$f" plot)"; [ -z "$p" ] || [ -f "$p" ] || { bad=1; echo "$f: no plot script $p"; }
done
check "every spec in config/paper/ is valid and its plot script exists" '[ $bad = 0 ]'
echo "test_sweep_spec: $fails failed"
[ "$fails" = 0 ]
