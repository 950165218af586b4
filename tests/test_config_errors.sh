#!/bin/bash
# sim_node's command line: exit status 2 and a located message for every usage or
# configuration error, 1 for runtime failures, 0 for a good run; --print-config round trip;
# progress lines; a signal stops the run with its last state published.
set -u
SIM="$EPI_BUILD_DIR/sim_node"
CFG="$EPI_SOURCE_DIR/config"
T=$(mktemp -d /tmp/epi_cfgerr_XXXXXX)
trap 'rm -rf "$T"' EXIT
fails=0 checks=0

# expect STATUS 'SUBSTRING' [SUBSTRING...] -- ARGS...
expect() {
  local want=$1; shift
  local subs=()
  while [ "$1" != "--" ]; do subs+=("$1"); shift; done
  shift
  checks=$((checks + 1))
  "$SIM" "$@" >"$T/out" 2>"$T/err"
  local rc=$?
  if [ "$rc" != "$want" ]; then
    echo "FAIL: sim_node $* exited $rc, want $want; stderr:"; cat "$T/err"
    fails=$((fails + 1)); return
  fi
  for s in "${subs[@]}"; do
    if ! grep -qF -- "$s" "$T/err"; then
      echo "FAIL: sim_node $*: stderr lacks '$s'; stderr:"; cat "$T/err"
      fails=$((fails + 1)); return
    fi
  done
}

# usage errors
expect 2 "missing CONFIG" "usage: sim_node" --
expect 2 "unknown option '--frobnicate'" -- "$CFG/island.yaml" --frobnicate
expect 2 "more than one CONFIG" -- "$CFG/island.yaml" "$CFG/stripe.yaml"
expect 2 "--set: missing value" -- "$CFG/island.yaml" --set
expect 0 -- --help
expect 0 -- --help-config

# configuration errors, located
expect 2 "/nonexistent.yaml: cannot open" -- /nonexistent.yaml
# issue 9, item 6: an empty file, a file of comments, a directory, a number out of a
# double's range - each named for what it is
: >"$T/empty.yaml"
printf '# only a comment\n\n' >"$T/comments.yaml"
expect 2 "$T/empty.yaml: the file holds no settings" -- "$T/empty.yaml"
expect 2 "$T/comments.yaml: the file holds no settings" -- "$T/comments.yaml"
expect 2 "$T: is a directory, not a configuration file" -- "$T"
expect 2 "key 'params.K': value '1e-400' underflows a double" -- "$CFG/island.yaml" --set params.K=1e-400
expect 2 "key 'params.K': value '1e400' overflows a double" -- "$CFG/island.yaml" --set params.K=1e400
printf 'scene:\n  type: island\nparams:\n  K: -1\n' >"$T/bad1.yaml"
expect 2 "$T/bad1.yaml:4:6: key 'params.K': value '-1' out of range, allowed [0, 10]" -- "$T/bad1.yaml"
printf 'params:\n  K: [0.1, 0.2]\n' >"$T/bad2.yaml"
expect 2 "$T/bad2.yaml:2:6: key 'params.K': expected a number, got a list" -- "$T/bad2.yaml"
printf 'run:\n  cycels: 10\n' >"$T/bad3.yaml"
expect 2 "$T/bad3.yaml:2:3: unknown key 'run.cycels'" -- "$T/bad3.yaml"
printf 'params:\n  K: 0.3\n  J: [\n' >"$T/bad4.yaml"
expect 2 "$T/bad4.yaml:4:" "YAML syntax error" -- "$T/bad4.yaml"
expect 2 "--set params.K=abc: key 'params.K': value 'abc' is not a number" -- "$CFG/island.yaml" --set params.K=abc
expect 2 "--set scene.radius=0: key 'scene.radius': value '0' out of range, allowed [1, 10000]" -- "$CFG/island.yaml" --set scene.radius=0
expect 2 "--cycles 1.5: key 'run.cycles': value '1.5' is not an integer" -- "$CFG/island.yaml" --cycles 1.5
expect 2 "--seed -1: key 'run.seed'" "out of range" -- "$CFG/island.yaml" --seed -1
expect 2 "--set params.gamma=3: key 'params.gamma'" "unstable" -- "$CFG/island.yaml" --set substrate.integrator=euler --set params.gamma=3
# an override naming a cell the scene does not have (known only once the scene is built)
expect 2 "sim_node: --set scene.overrides.0." "key 'scene.overrides.0.ids': cell 5000 does not exist" -- "$CFG/island.yaml" --set scene.overrides.0.ids=[5000] --set scene.overrides.0.K=1 --lcm-url "file://$T/x.lcmlog?mode=w"

# runtime failure: an LCM URL that cannot be opened
expect 1 "cannot open LCM URL" -- "$CFG/island.yaml" --cycles 1 --lcm-url "nosuchprovider://x"

# the effective configuration round-trips through --print-config; --get reads one key
# (scene.overrides is a list, not a key: grep finds its field)
checks=$((checks + 1))
"$SIM" "$CFG/island_hypercontractile.yaml" --set params.K=0.3 --set scene.radius=5 --print-config >"$T/a.yaml" &&
  "$SIM" "$T/a.yaml" --print-config >"$T/b.yaml" && cmp -s "$T/a.yaml" "$T/b.yaml" &&
  [ "$("$SIM" "$T/a.yaml" --get params.K)" = 0.3 ] && [ "$("$SIM" "$T/a.yaml" --get scene.radius)" = 5 ] &&
  grep -q "K_scale: 1.2" "$T/a.yaml" ||
  { echo "FAIL: --print-config round trip"; diff "$T/a.yaml" "$T/b.yaml"; fails=$((fails + 1)); }

expect 2 "--get params.nope: unknown key" -- "$CFG/island.yaml" --get params.nope
expect 0 -- "$CFG/island.yaml" --get scene.type
grep -qx island "$T/out" || { echo "FAIL: --get scene.type printed '$(cat "$T/out")'"; fails=$((fails + 1)); }

# a good run: log written, progress lines (every 1 ms of wall time here) with rates
expect 0 "cycles/s" "accepted: displace" "split" "collapse" "  E " "done: cycle 40/40" -- \
  "$CFG/island.yaml" --set scene.radius=4 --set run.progress_every=0.001 --cycles 40 \
  --lcm-url "file://$T/good.lcmlog?mode=w"
checks=$((checks + 1))
[ -s "$T/good.lcmlog" ] || { echo "FAIL: no log written"; fails=$((fails + 1)); }
# the report of the scheduled cache resyncs (epi_mesh_cache_resync, every 100 cycles): on a
# monolayer (no basal step to recompute the caches every cycle) the incremental updates
# drift by rounding, by more than 0 and far less than the 1e-12 the MC's oracle allows
expect 0 "cached cell measures resynced every 100 cycles, largest drift corrected" -- \
  "$CFG/confluent.yaml" --set scene.nx=8 --set scene.ny=8 --set run.anneal_cycles=0 \
  --set run.sample_from=0 --cycles 300 --lcm-url "file://$T/drift.lcmlog?mode=w"
checks=$((checks + 1))
drift=$(sed -n 's/.*largest drift corrected \([^ ]*\) (relative)$/\1/p' "$T/err")
awk -v d="$drift" 'BEGIN { exit !(d ~ /^[0-9.e+-]+$/ && d + 0 > 0 && d + 0 < 1e-12) }' ||
  { echo "FAIL: resync drift '$drift', want 0 < drift < 1e-12"; cat "$T/err"; fails=$((fails + 1)); }
# --quiet: nothing on stderr
expect 0 -- "$CFG/island.yaml" --set scene.radius=3 --cycles 5 --quiet --lcm-url "file://$T/q.lcmlog?mode=w"
checks=$((checks + 1))
[ ! -s "$T/err" ] || { echo "FAIL: --quiet printed:"; cat "$T/err"; fails=$((fails + 1)); }

# annealing: the keys are validated like any other, and progress lines show the current chi
# while the schedule runs (0.1 at cycle 0 falling to params.chi = 0.005 at cycle 1000)
expect 2 "key 'run.anneal_chi': value '0' out of range, allowed (0, 10]" -- \
  "$CFG/confluent.yaml" --set run.anneal_chi=0
expect 2 "key 'run.anneal_cycles'" "out of range" -- "$CFG/confluent.yaml" --set run.anneal_cycles=-5
expect 0 "annealing: chi" -- "$CFG/confluent.yaml" --set scene.nx=6 --set scene.ny=6 \
  --set run.anneal_cycles=1000 --set run.anneal_chi=0.1 --set run.progress_every=0.001 \
  --cycles 300 --lcm-url "file://$T/anneal.lcmlog?mode=w"
checks=$((checks + 1))
chis=$(grep -o "annealing: chi [0-9.e-]*" "$T/err" | awk '{print $3}')
echo "$chis" | awk 'NR == 1 { first = $1 } { last = $1; n++; if (NR > 1 && $1 > prev + 1e-12) up = 1; prev = $1 }
  END { exit !(n >= 2 && !up && first <= 0.1 && last < first && last > 0.005) }' ||
  { echo "FAIL: annealing chi on the progress lines does not fall from <= 0.1 towards 0.005:" $chis; fails=$((fails + 1)); }

# the order of attempts
expect 2 "key 'run.mc_order': value 'random'" "uniform|blocked" -- "$CFG/confluent.yaml" --set run.mc_order=random
expect 2 "key 'run.mc_block': value '0' out of range" -- "$CFG/confluent.yaml" --set run.mc_block=0

# SIGTERM: stops at a cycle boundary, publishes the last state, exits 1
checks=$((checks + 1))
"$SIM" "$CFG/confluent.yaml" --cycles 100000000 --quiet --lcm-url "file://$T/sig.lcmlog?mode=w" 2>"$T/sigerr" &
pid=$!
sleep 0.5
kill -TERM "$pid"
wait "$pid"
rc=$?
if [ "$rc" != 1 ] || ! grep -q "interrupted by signal 15 at cycle" "$T/sigerr"; then
  echo "FAIL: SIGTERM: exit $rc"; cat "$T/sigerr"; fails=$((fails + 1))
fi

echo "test_config_errors: $checks checks, $fails failed"
[ "$fails" = 0 ]
