# test_udpm_warning.sh - issue 15, item 3: sim_node warns before the run when a STATE would
# not fit in the receive buffer of a udpm subscriber (the URL's recv_buf_size, capped by
# net.core.rmem_max), with the sizes and what to do instead; a STATE that fits, or a log
# URL, gets no warning.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_available
unshare -n bash -c '
  set -u
  . "$S/tests/lib.sh"
  netns_lo
  sim() { "$B/sim_node" "$S/config/confluent.yaml" --set scene.nx=32 --set scene.ny=32 --cycles 1 \
    --set run.id=W --quiet "$@"; }
  sim --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536" 2>"$T/small.err"
  grep -q "sim_node: warning: a STATE message is [0-9.]* MB, more than the 0.1 MB receive buffer .*asked: 65536 bytes (recv_buf_size), net.core.rmem_max [0-9]*.*--with-analysis DIR.*file://PATH?mode=w" "$T/small.err" &&
    ok "warned: $(cut -c1-140 "$T/small.err" | head -1)..." || { fail "no warning for a 64 kB buffer"; cat "$T/small.err"; }
  sim --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304" 2>"$T/big.err"
  ! grep -q "warning: a STATE" "$T/big.err" && ok "no warning when the STATE fits in 4 MB" || fail "warned: $(cat "$T/big.err")"
  sim --lcm-url "file://$T/w.lcmlog?mode=w" 2>"$T/log.err"
  ! grep -q "warning: a STATE" "$T/log.err" && ok "no warning for a log" || fail "warned for a log"
  sim --lcm-url "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536" --with-analysis "$T/wa" 2>"$T/wa.err"
  ! grep -q "warning: a STATE" "$T/wa.err" && [ -s "$T/wa/summary.yaml" ] &&
    ok "no warning with --with-analysis (STATE stays off the bus)" || { fail "--with-analysis: warned, or no summary"; cat "$T/wa.err"; }
  echo "test_udpm_warning: $fails failed"
  [ $fails = 0 ]
'
