#!/usr/bin/env bash
# tcpq_run.sh - one live run over LCM's TCP transport (docs/throughput.md, "Large tissues").
#
#   EPI_BUILD_DIR=build bench/tcpq_run.sh OUT [sim_node options...]
#
# In a private network namespace (as root: unshare -n): LCM's own relay (TCPService, from
# liblcm-java's lcm.jar) on 127.0.0.1:7700, analysis_node and sim_node on
# tcpq://127.0.0.1:7700, then the ordered stop of scripts/launch (sim_node ends, the analysis
# drains).  Prints the analysis's accounting (summary.yaml) and the two programs' last lines;
# OUT holds summary.yaml, profile.csv and the logs of the three.
set -u
[ $# -ge 1 ] || { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
out=$1; shift
B=${EPI_BUILD_DIR:-build}
B=$(cd "$B" && pwd)
jar=/usr/share/java/lcm.jar
[ -f "$jar" ] || { echo "tcpq_run: $jar missing (liblcm-java)" >&2; exit 2; }
mkdir -p "$out" && out=$(cd "$out" && pwd)
export B out jar
unshare -n bash -s "$@" <<'EOF'
set -u
ip link set lo up
url="tcpq://127.0.0.1:7700"
java -cp "$jar" lcm.lcm.TCPService 7700 >"$out/relay.log" 2>&1 &
relay=$!
for _ in $(seq 100); do grep -q ":1E14 " /proc/net/tcp 2>/dev/null && break; sleep 0.1; done
"$B/analysis_node" --lcm-url "$url" --out "$out" --drain-seconds 600 2>"$out/analysis_node.log" &
ana=$!
for _ in $(seq 100); do grep -q "listening on" "$out/analysis_node.log" && break; sleep 0.1; done
sleep 1 # its subscription reaches the relay
t0=$(date +%s.%N)
"$B/sim_node" "$@" --lcm-url "$url" 2>"$out/sim_node.log"
rc=$?; echo "tcpq_run: sim_node exit $rc, $(awk -v a="$t0" -v b="$(date +%s.%N)" "BEGIN { printf \"%.1f\", b - a }") s"
sleep 0.5
kill -TERM $ana; wait $ana
echo "tcpq_run: analysis_node exit $?"
kill $relay; wait $relay 2>/dev/null
grep -E "^states_" "$out/summary.yaml"
grep -E "^sim_node: (done|time)" "$out/sim_node.log"
EOF
