# test_udpm_warning.sh - issue 15, item 3: sim_node warns before the run when a STATE would
# not fit in the receive buffer of a udpm subscriber (the URL's recv_buf_size, capped by
# net.core.rmem_max), with the sizes and what to do instead; a STATE that fits, or a log
# URL, gets no warning.  A tissue's states grow as it remodels (a confluent 8 x 8 sheet:
# 6507 bytes at cycle 0, 7851 at cycle 10): with a buffer between the first state's size
# and the largest, the warning comes once, at the first state larger than the buffer, and
# names its cycle and size (it used to be said only of the first state, which fitted).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private
sim() { "$B/sim_node" "$S/config/confluent.yaml" --set scene.nx=32 --set scene.ny=32 --cycles 1 \
  --set run.id=W --quiet "$@"; }
sim --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536" 2>"$T/small.err"
grep -q "sim_node: warning: a STATE message is [0-9.]* kB ([0-9]* bytes), more than the 64.0 kB receive buffer .*asked: 65536 bytes (recv_buf_size), net.core.rmem_max [0-9]*.*--with-analysis DIR.*file://PATH?mode=w" "$T/small.err" &&
  ok "warned: $(cut -c1-140 "$T/small.err" | head -1)..." || { fail "no warning for a 64 kB buffer"; cat "$T/small.err"; }
sim --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304" 2>"$T/big.err"
! grep -q "warning: a STATE" "$T/big.err" && ok "no warning when the STATE fits in 4 MB" || fail "warned: $(cat "$T/big.err")"
sim --lcm-url "file://$T/w.lcmlog?mode=w" 2>"$T/log.err"
! grep -q "warning: a STATE" "$T/log.err" && ok "no warning for a log" || fail "warned for a log"
sim --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536" --with-analysis "$T/wa" 2>"$T/wa.err"
! grep -q "warning: a STATE" "$T/wa.err" && [ -s "$T/wa/summary.yaml" ] &&
  ok "no warning with --with-analysis (STATE stays off the bus)" || { fail "--with-analysis: warned, or no summary"; cat "$T/wa.err"; }
# the states grow: their sizes and cycles from a log of the same run (same seed)
grow() { "$B/sim_node" "$S/config/confluent.yaml" --set scene.nx=8 --set scene.ny=8 --set run.anneal_cycles=0 \
  --set run.sample_from=0 --cycles 100 --set run.publish_every=5 --seed 4 --set run.id=G --quiet --no-control "$@"; }
grow --lcm-url "file://$T/grow.lcmlog?mode=w" 2>"$T/grow-log.err"
PYTHONPATH="$B/python" "${EPI_PYTHON:-/usr/bin/python3}" - "$T/grow.lcmlog" >"$T/grow.sizes" 2>&1 <<"PY"
import sys
import epi
s = [(epi.decode(e.data)[2].cycle, len(e.data)) for e in epi.read_events(sys.argv[1]) if e.channel.endswith("STATE")]
buf = (s[0][1] + max(n for _, n in s)) // 2          # between the first and the largest
cross = next((c, n) for c, n in s if n > buf)
print(s[0][1], max(n for _, n in s), buf, cross[0], cross[1])
PY
read -r first big buf ccyc cbytes <"$T/grow.sizes"
if [ -n "${cbytes:-}" ] && [ "$big" -gt "$first" ]; then ok "the states grow: first $first bytes, largest $big"
else fail "the states do not grow: $(head -c 300 "$T/grow.sizes")"; fi
grow --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=$buf" 2>"$T/grow.err"
nw=$(grep -c "warning: .*STATE" "$T/grow.err")
if [ "$nw" = 1 ]; then ok "a buffer of $buf bytes: one warning"
else fail "a buffer of $buf bytes: $nw warnings"; cat "$T/grow.err"; fi
if grep -q "^sim_node: warning: cycle $ccyc: the STATE grew past the buffer (the run.s first was $first bytes): a STATE message is [0-9.]* kB ($cbytes bytes), more than the [0-9.]* kB receive buffer .*asked: $buf bytes (recv_buf_size)" "$T/grow.err"; then
  ok "... at cycle $ccyc, the first state larger ($cbytes bytes), naming the first ($first): $(grep warning "$T/grow.err" | cut -c1-160)..."
else fail "no warning naming cycle $ccyc and $cbytes bytes"; cat "$T/grow.err"; fi
echo "test_udpm_warning: $fails failed"
[ $fails = 0 ]
