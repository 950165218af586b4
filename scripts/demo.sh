#!/usr/bin/env bash
# demo.sh - the main job: set up (scripts/setup.sh), then run the island scene with the
# nodes together (scripts/launch: sim_node + analysis_node + lcm-logger, in a private
# network namespace), and draw the last state.
#
#   scripts/demo.sh [CONFIG] [--out DIR] [launch options...]   (default config/island.yaml, out/island)
#
# Installed (cmake --install), as PREFIX/share/epi/scripts/demo.sh: nothing is built, the
# default CONFIG is PREFIX/share/epi/config/island.yaml and the default DIR ./out/island.
#
# Outputs: DIR/run.lcmlog (the log; replay it with scripts/replay), DIR/profile.csv and
# DIR/summary.yaml (analysis_node), DIR/island.png (epi_render).  While it runs, steer it from
# another terminal with DIR/simctl (e.g. DIR/simctl set params.K 0.3); Ctrl-C stops all cleanly.
set -euo pipefail
scripts="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
here="$(cd "$scripts/.." && pwd)"
outbase="$here/out"
case "${1:-}" in
  -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --version) EPI_BUILD_DIR=${EPI_BUILD_DIR:-$here/build} . "$scripts/epi-paths.sh"; epi_script_version demo.sh; exit 0 ;;
esac
if [ -f "$scripts/epi-installed.sh" ]; then
  outbase="$PWD/out"
else
  "$here/scripts/setup.sh" "$here/build"
  export EPI_BUILD_DIR="$here/build"
fi
. "$scripts/epi-paths.sh"
config="$EPI_CONFIG/island.yaml"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then config="$1"; shift; fi
out="$outbase/$(basename "$config" .yaml)"
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
if [ -e "$out/run.lcmlog" ]; then
  old="$out.$(date +%Y%m%d-%H%M%S)"
  echo "demo: keeping the previous run in $old"
  mv "$out" "$old"
fi
rc=0
# The config's own length and window: the island anneals for 20000 cycles (basal layer
# waiting), spreads until 40000 and is averaged over 40000-54000 (run.sample_from, which
# analysis_node reads from PARAMS; docs/model.md, "Remodelled scenes"), ~25 s of one core.
"$scripts/launch" "$config" --out "$out" "${args[@]}" || rc=$?
if [ -s "$out/run.lcmlog" ] && [ -x "$EPI_BIN/epi_render" ]; then
  "$EPI_BIN/epi_render" "$out/run.lcmlog" "$out/island.png" && echo "demo: picture $out/island.png"
fi
if [ -s "$out/summary.yaml" ]; then
  echo "demo: summary ($out/summary.yaml):"
  grep -E '^(scene|cycles_analyzed|from_cycle|edge_traction|center_stress|center_tension|mean_tension|interior_hexagon_fraction|junction_removals_per_cell_per_1000|t1_per_cell_per_1000|dropped):' "$out/summary.yaml" | sed 's/^/  /'
fi
exit "$rc"
