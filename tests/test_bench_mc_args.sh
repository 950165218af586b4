# test_bench_mc_args.sh - build/bench_mc refuses a bad command line before any work: exit 2
# and a message that names the argument, its value and what is allowed (the benchmarks
# run for minutes, so a typo must not start one with a number atoi made up).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
bad() { # bad NAME EXPECTED-IN-MESSAGE ARGS...
  local name="$1" want="$2"
  shift 2
  timeout 20 "$B/bench_mc" "$@" >"$T/out" 2>"$T/err"
  local rc=$?
  check "$name: exit $rc, says '$want'" '[ "$rc" = 2 ] && grep -qF -- "$want" "$T/err" && [ ! -s "$T/out" ]'
}
bad "CYCLES with a suffix" "CYCLES '3x': an integer from 1 to" --profile mix 3x
bad "CYCLES zero" "CYCLES '0': an integer from 1 to" --profile displacement 0
bad "COPIES too large" "COPIES '40': an integer from 1 to 32" --profile mix 3 40
bad "unknown move set" "move set 'mux': displacement or mix is allowed" --profile mux 3
bad "too few --profile arguments" "usage: bench_mc" --profile mix
bad "max_cells not a number" "max_cells 'abc': an integer from 1 to" abc
bad "two sizes" "usage: bench_mc" 1024 2048
echo "test_bench_mc_args: $fails failed"
[ "$fails" = 0 ]
