#!/usr/bin/env bash
# test_install - cmake --install into a temporary prefix, moved elsewhere afterwards (the
# install is relocatable), then from outside the source tree and without the build
# directory in sight: the island demo (a few hundred cycles) runs from the prefix's
# scripts with the prefix's programs; a C client builds against the types with
# pkg-config epi; the Python reader imports from the prefix and reads the demo's log.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
PY=${EPI_PYTHON:-/usr/bin/python3}
netns_available

cmake --install "$B" --prefix "$T/p1" >"$T/install.log" 2>&1; rc=$?
check "cmake --install exits 0" '[ $rc -eq 0 ]'
mv "$T/p1" "$T/prefix"
P=$T/prefix
for f in bin/sim_node bin/analysis_node bin/simctl bin/epi_loginfo bin/epi_export \
         share/epi/scripts/launch share/epi/scripts/demo.sh share/epi/config/island.yaml \
         share/epi/lcmtypes/state_t.lcm include/epi/epi_state_t.h lib/libepi_lcmtypes.a \
         lib/pkgconfig/epi.pc lib/python3/dist-packages/epi/state_t.py \
         lib/python3/dist-packages/epi/eventlog.py; do
  [ -e "$P/$f" ] || fail "$f not installed"
done
ok "programs, scripts, configs, .lcm files, headers, library, epi.pc and Python installed"
if [ -f "$B/epi_types.jar" ]; then
  check "the types jar is installed" '[ -s "$P/share/epi/java/epi_types.jar" ]'
fi

# the demo, from a directory outside the source tree, with nothing of the build in reach
mkdir -p "$T/work"
( cd "$T/work" && env -u EPI_BUILD_DIR -u EPI_SOURCE_DIR PATH=/usr/bin:/bin:/usr/sbin:/sbin \
    "$P/share/epi/scripts/demo.sh" --cycles 300 --from-cycle 100 --set scene.radius=3 \
    --run-id INST ) >"$T/demo.out" 2>&1; rc=$?
check "the installed demo exits 0" '[ $rc -eq 0 ]' || tail -20 "$T/demo.out"
D=$T/work/out/island
check "it wrote the log, profile.csv, summary.yaml and the picture under ./out/island" \
  '[ -s "$D/run.lcmlog" ] && [ -s "$D/profile.csv" ] && [ -s "$D/summary.yaml" ] && [ -s "$D/island.png" ]'
. "$D/launch.env"
check "the run used the prefix's programs ($EPI_LAUNCH_BUILD)" '[ "$EPI_LAUNCH_BUILD" = "$P/bin" ]'
check "the analysis saw the states from cycle 100 to 300" \
  '[ "$(key "$D" first_cycle)" = 100 ] && [ "$(key "$D" last_cycle)" = 300 ]'
"$P/bin/epi_loginfo" "$D/run.lcmlog" >"$T/info" 2>&1
check "the installed epi_loginfo reads the log" 'grep -q "^  \"INST\":" "$T/info" && grep -q "last_cycle: 300" "$T/info"'

# a C client of the types through pkg-config
cat >"$T/client.c" <<'C'
#include <stdio.h>
#include <string.h>
#include "epi_params_t.h"
int main(void)
{
  char *names[] = {"params.K"};
  double values[] = {0.3};
  epi_params_t p = {.run_id = "c", .instance = "0123456789abcdef", .n = 1, .name = names,
                    .value = values, .config_yaml = ""};
  unsigned char buf[256];
  int n = epi_params_t_encode(buf, 0, sizeof buf, &p);
  epi_params_t q;
  if (n <= 0 || epi_params_t_decode(buf, 0, n, &q) != n) return 1;
  int ok = q.n == 1 && !strcmp(q.name[0], "params.K") && q.value[0] == 0.3 &&
           !strcmp(q.instance, p.instance);
  epi_params_t_decode_cleanup(&q);
  printf("%s %d bytes\n", ok ? "round trip" : "mismatch", n);
  return !ok;
}
C
flags=$(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs epi 2>"$T/pc.err"); rc=$?
inc=""
for w in $flags; do case "$w" in -I*/epi) inc=${w#-I} ;; esac; done
check "pkg-config --cflags --libs epi points into the moved prefix ($inc)" \
  '[ $rc -eq 0 ] && [ -n "$inc" ] && [ "$(cd "$inc" && pwd -P)" = "$(cd "$P/include/epi" && pwd -P)" ]'
cc -o "$T/client" "$T/client.c" $flags 2>"$T/cc.err" && out=$("$T/client" 2>&1); rc=$?
check "a C client builds and links against the installed types ($out)" '[ $rc -eq 0 ] && [ "${out%% *}" = round ]' ||
  cat "$T/cc.err"

# Python from the prefix
out=$(cd "$T/work" && PYTHONPATH="$P/lib/python3/dist-packages" "$PY" -c "
import epi, sys
assert epi.__file__.startswith(sys.argv[1]), epi.__file__
s = epi.states(sys.argv[2])
print(len(s), s[-1].cycle)" "$P" "$D/run.lcmlog" 2>&1); rc=$?
check "the installed Python reader reads the demo's log ($out)" '[ $rc -eq 0 ] && [ "${out#* }" = 300 ]'
echo "test_install: $fails failed"
[ "$fails" = 0 ]
