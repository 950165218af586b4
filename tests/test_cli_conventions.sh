#!/usr/bin/env bash
# test_cli_conventions - every program and script answers --help (exit 0, a usage text
# naming it on stdout) and --version (exit 0, "NAME (epi-cil) VERSION" with the version
# that the build wrote from git describe), and the C programs refuse an unknown option
# with exit 2 and "unknown option".
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export EPI_BUILD_DIR="$B"
want=$(sed -n 's/.*return "\(.*\)"; }$/\1/p' "$B/version/epi_version.c")
check "the build wrote a version ($want)" '[ -n "$want" ]'
for p in sim_node analysis_node simctl epi_loginfo epi_export epi_render view_node \
         "$S/scripts/launch" "$S/scripts/replay" "$S/scripts/lcm-spy" "$S/scripts/sweep" "$S/scripts/demo.sh"; do
  case "$p" in /*) cmd=$p ;; *) cmd=$B/$p ;; esac
  name=$(basename "$p")
  out=$("$cmd" --help 2>"$T/err"); rc=$?
  check "$name --help: exit 0, a usage naming it" \
    '[ $rc -eq 0 ] && printf "%s" "$out" | grep -qi "usage\|^ *scripts/$name\|^ *$name" && printf "%s" "$out" | grep -q "$name" && [ "$(printf "%s\n" "$out" | wc -l)" -ge 3 ]'
  out=$("$cmd" --version 2>"$T/err"); rc=$?
  check "$name --version: '$out'" '[ $rc -eq 0 ] && [ "$out" = "$name (epi-cil) $want" ]'
done
for p in sim_node analysis_node simctl epi_loginfo epi_export epi_render view_node; do
  "$B/$p" --no-such-option >/dev/null 2>"$T/err"; rc=$?
  check "$p --no-such-option: exit 2, unknown option" '[ $rc -eq 2 ] && grep -q "unknown option .--no-such-option." "$T/err"'
done
# getopt_long forms: --opt=value and options after the positional arguments
check "sim_node --set=k=v CONFIG --get=K" '[ "$("$B/sim_node" --set=params.K=0.2 "$S/config/island.yaml" --get=params.K)" = 0.2 ]'
"$B/sim_node" "$S/config/island.yaml" --set >/dev/null 2>"$T/err"; rc=$?
check "sim_node --set without a value: exit 2, missing value" '[ $rc -eq 2 ] && grep -q -- "--set: missing value" "$T/err"'
"$B/simctl" --timeout 0.1 --lcm-url memq:// set params.K -1 >/dev/null 2>"$T/err"; rc=$?
check "simctl takes a negative value as a value (no run: exit 3, not a usage error)" '[ $rc -eq 3 ]'
"$B/analysis_node" --out >/dev/null 2>"$T/err"; rc=$?
check "analysis_node --out without a value: exit 2, missing value" '[ $rc -eq 2 ] && grep -q -- "--out: missing value" "$T/err"'
"$B/analysis_node" stray >/dev/null 2>"$T/err"; rc=$?
check "analysis_node with a positional argument: exit 2, named" '[ $rc -eq 2 ] && grep -q "unexpected argument .stray." "$T/err"'
echo "test_cli_conventions: $fails failed"
[ "$fails" = 0 ]
