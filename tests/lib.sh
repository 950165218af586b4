# lib.sh - sourced by the shell tests: the build and source trees, a scratch directory,
# pass/fail counting, and the private network namespace that multi-process LCM tests must
# run in (docs/contributing.md: networking rules).
#
#   . "$EPI_SOURCE_DIR/tests/lib.sh"          # in the test; again inside `unshare -n bash -c`
#   netns_available                            # before entering a namespace
#   netns_lo                                   # first thing inside it
#   wait_for FILE TEXT                         # up to 5 s for TEXT to appear in FILE
#   ok "what held"; fail "what did not"        # counted in $fails
#   check "what must hold" 'shell condition'   # ok or fail by the condition
#   key DIR NAME                               # a top-level value of DIR/summary.yaml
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
netns_available() {
  unshare -n true 2>/dev/null || { echo "FAIL: cannot create a network namespace (unshare -n)"; exit 1; }
}
netns_lo() {
  ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo
  export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
}
wait_for() {
  for _ in $(seq 100); do grep -q "$2" "$1" 2>/dev/null && return 0; sleep 0.05; done
  return 1
}
