# lib.sh - sourced by the shell tests: the build and source trees, a scratch directory,
# pass/fail counting, and the private network namespace that multi-process LCM tests must
# run in (docs/contributing.md: networking rules).
#
#   . "$EPI_SOURCE_DIR/tests/lib.sh"          # in the test; again inside `unshare -n bash -c`
#   netns_private                              # the rest of the script in a private
#                                              # network namespace of its own, lo up
#   netns_available                            # before entering a namespace otherwise
#   netns_lo                                   # first thing inside it
#   wait_for FILE TEXT                         # up to 5 s for TEXT to appear in FILE
#   ok "what held"; fail "what did not"        # counted in $fails
#   check "what must hold" 'shell condition'   # ok or fail by the condition
#   key DIR NAME                               # a top-level value of DIR/summary.yaml
#   num X OP Y                                 # X is a number and X OP Y (OP: < <= > >=),
#                                              # e.g. check "rate" 'num "$r" ">" 0'
#   classes DIR MAP le|ge N                    # sum of MAP's entries n <= N (or >= N), e.g.
#                                              # classes D interior_polygon_fraction le 4
B=${EPI_BUILD_DIR:?set EPI_BUILD_DIR}
S=${EPI_SOURCE_DIR:?set EPI_SOURCE_DIR}
if [ -z "${T:-}" ]; then
  T=$(mktemp -d)
  trap 'rm -rf "$T"' EXIT
fi
export B S T
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }
check() { if eval "$2"; then ok "$1"; else fail "$1"; fi; }
key() { sed -n "s/^$2: *//p" "$1/summary.yaml" | tr -d '"'; }
num() {
  awk -v x="$1" -v op="$2" -v y="$3" 'BEGIN {
    if (x !~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) exit 1
    x += 0; y += 0
    exit !((op == "<" && x < y) || (op == "<=" && x <= y) || (op == ">" && x > y) || (op == ">=" && x >= y))
  }'
}
classes() {
  awk -v map="$2:" -v op="$3" -v n="$4" '
    $1 == map { on = 1; next }
    on && /^  [0-9]+:/ { k = $1 + 0; if ((op == "le" && k <= n) || (op == "ge" && k >= n)) s += $2; next }
    on { on = 0 }
    END { printf "%.4f\n", s + 0 }' "$1/summary.yaml"
}
netns_available() {
  unshare -n true 2>/dev/null || { echo "FAIL: cannot create a network namespace (unshare -n)"; exit 1; }
}
netns_lo() {
  ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo
  export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
}
# netns_private: right after sourcing this file, runs the calling script in a private network
# namespace of its own.  The first call re-executes "$0" under `unshare -n` and exits with
# its status (not exec: this shell's trap removes $T, which the child shares, exported
# above); in the child (EPI_TEST_NETNS set) it brings up lo with the multicast route.
netns_private() {
  if [ -z "${EPI_TEST_NETNS:-}" ]; then
    netns_available
    EPI_TEST_NETNS=1 unshare -n bash "$0"
    exit $?
  fi
  unset EPI_TEST_NETNS # a test this one starts makes its own
  netns_lo
}
# netns_udp_drops: the datagrams this network namespace's kernel has dropped so far for a full
# receive buffer (/proc/net/snmp Udp RcvbufErrors); a test inside its own namespace bounds the
# states its subscribers miss by the difference
netns_udp_drops() { awk '/^Udp:/ { if (!h) { for (i = 1; i <= NF; i++) c[$i] = i; h = 1 } else print $c["RcvbufErrors"] }' /proc/net/snmp; }
# wait_for FILE TEXT: until FILE holds TEXT, at most 60 s (a loaded host is slow to start a node)
wait_for() {
  for _ in $(seq 1200); do grep -q "$2" "$1" 2>/dev/null && return 0; sleep 0.05; done
  return 1
}
