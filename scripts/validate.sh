#!/usr/bin/env bash
# validate.sh - the runs and numbers behind docs/validation.md, one section per claim of the
# paper (Coburn et al. 2016).
#
#   scripts/validate.sh SECTION... [--seeds "1 2 3 4"] [--jobs N] [--out DIR] [--img DIR]
#                                  [--run-only] [--print-only]
#
# SECTION: fig2b fig2c fig2d fig3b fig4c fig4d fig4e fig4f fig5 fig6a fig6b suppl2a suppl2b
#          suppl2c suppl2d movie1, or all.
# Every simulation a section needs that DIR/runs does not hold yet is run (niced, N at a time
# with GNU parallel, default 2) and analysed; then the section's numbers are printed: each is
# the mean over seeds with its standard error (sd / sqrt(n)), "(n=k)" the number of seeds.
# Its plot (gnuplot) and picture (epi_render, seed 1) go to IMG (default docs/img/validation).
# Runs are kept between calls (DIR default out/validate), so a second call only prints.
#
# Protocol: each run is the shipped configuration's own (docs/model.md, "Remodelled scenes"):
# its anneal of chi (run.anneal_cycles, run.anneal_chi), its basal-layer protocol
# (run.anneal_substrate), its sampling chi (params.chi) and its window (analysis_node's default,
# run.sample_from, to run.cycles).  Nothing of it is passed with --set, except for the frozen
# comparison runs of Fig. 5a (no anneal, chi = 0.005, as docs/figures.md ran them before) and
# when the environment shortens the protocol (tests): VALIDATE_ANNEAL (run.anneal_cycles),
# VALIDATE_FROM (run.sample_from), VALIDATE_CYCLES (run.cycles), VALIDATE_CHI (params.chi).
# Simulations run under `nice -n VALIDATE_NICE` (default 10: minutes-long runs on a shared
# host); the confluent sheets are seconds of CPU each and may run at 0.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${EPI_BUILD_DIR:-$here/build}"
usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

nice_n="${VALIDATE_NICE:-10}"
[[ "$nice_n" =~ ^-?[0-9]+$ ]] || { echo "validate.sh: VALIDATE_NICE '$nice_n': an integer (nice -n)" >&2; exit 2; }
protocol=()
[ -n "${VALIDATE_ANNEAL:-}" ] && protocol+=(--set "run.anneal_cycles=$VALIDATE_ANNEAL")
[ -n "${VALIDATE_FROM:-}" ] && protocol+=(--set "run.sample_from=$VALIDATE_FROM")
[ -n "${VALIDATE_CHI:-}" ] && protocol+=(--set "params.chi=$VALIDATE_CHI")
[ -n "${VALIDATE_CYCLES:-}" ] && protocol+=(--cycles "$VALIDATE_CYCLES")
# the frozen square-lattice glass of the old configuration (Fig. 5a's comparison)
frozen=(--set run.anneal_cycles=0 --set params.chi=0.005 --set run.sample_from=2000 --cycles 5000)

all_sections=(fig2b fig2c fig2d fig3b fig4c fig4d fig4e fig4f fig5 fig6a fig6b suppl2a suppl2b
  suppl2c suppl2d movie1)
sections=() seeds="1 2 3 4" jobs=2 out="out/validate" img="$here/docs/img/validation"
do_run=1 do_print=1
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --img) img="$2"; shift 2 ;;
    --run-only) do_print=0; shift ;;
    --print-only) do_run=0; shift ;;
    all) sections+=("${all_sections[@]}"); shift ;;
    -*) echo "validate.sh: unknown option '$1'" >&2; usage ;;
    *)
      [[ " ${all_sections[*]} " == *" $1 "* ]] || {
        echo "validate.sh: unknown section '$1' (allowed: ${all_sections[*]}, all)" >&2; exit 2; }
      sections+=("$1"); shift ;;
  esac
done
[ ${#sections[@]} -gt 0 ] || usage
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "validate.sh: --jobs '$jobs': a positive integer" >&2; exit 2; }
for s in $seeds; do
  [[ "$s" =~ ^[0-9]+$ ]] || { echo "validate.sh: --seeds: '$s' is not a seed (integer >= 0)" >&2; exit 2; }
done
for t in sim_node analysis_node epi_render; do
  [ -x "$build/$t" ] || { echo "validate.sh: $build/$t missing (scripts/setup.sh builds it)" >&2; exit 1; }
done
for t in parallel datamash gnuplot; do
  command -v "$t" >/dev/null || { echo "validate.sh: $t missing (scripts/setup.sh installs it)" >&2; exit 1; }
done
runs="$out/runs"
mkdir -p "$runs" "$img"

# ---- runs -----------------------------------------------------------------------------------
# want TAG CONFIG FROM [sim_node arguments...]: TAG-s<seed> for every seed, sampled from FROM
# ("-": the configuration's own window, run.sample_from).
jobfile="$(mktemp)"
trap 'rm -f "$jobfile"' EXIT
want() {
  local tag="$1" config="$2" fc="$3"; shift 3
  local s
  for s in $seeds; do
    [ -f "$runs/$tag-s$s/summary.yaml" ] && continue
    # sections share runs: each at most once in a call (two at once would share a directory)
    cut -f1 "$jobfile" | grep -qxF "$tag-s$s" && continue
    printf '%s\t%s\t%s\t%s\n' "$tag-s$s" "$config" "$fc" "$(printf '%q ' --seed "$s" "$@")" >>"$jobfile"
  done
}
# One run: the log is kept for seed 1 only (pictures); the others keep profile and summary.
run_one() { # name config from args
  local d="$runs/$1"
  mkdir -p "$d"
  eval "set -- \"\$1\" \"\$2\" \"\$3\" $4"
  local name="$1" config="$2" fc="$3"; shift 3
  nice -n "$nice_n" "$build/sim_node" "$here/$config" "$@" --set run.progress_every=60 \
    --lcm-url "file://$d/run.lcmlog?mode=w" 2>"$d/sim.log" || { tail -1 "$d/sim.log" >&2; return 1; }
  local window=()
  [ "$fc" = - ] || window=(--from-cycle "$fc")
  nice -n "$nice_n" "$build/analysis_node" --lcm-url "file://$d/run.lcmlog?mode=r&speed=0" \
    "${window[@]}" --out "$d" >"$d/analysis.log" 2>&1 || { tail -1 "$d/analysis.log" >&2; return 1; }
  if [[ "$name" != *-s1 ]]; then rm -f "$d/run.lcmlog"; fi
}
run_jobs() {
  [ -s "$jobfile" ] || return 0
  echo "validate.sh: $(wc -l <"$jobfile") runs to do, $jobs at a time" >&2
  export runs build here nice_n
  parallel --will-cite --halt now,fail=1 -j "$jobs" --colsep '\t' \
    "$(declare -f run_one); run_one {1} {2} {3} {4}" :::: "$jobfile"
  : >"$jobfile"
}

# ---- numbers over seeds ---------------------------------------------------------------------
# key FILE KEY: a top-level scalar of summary.yaml
key() { awk -v k="$2" -F': *' '$1 == k { print $2; exit }' "$1"; }
# col FILE NAME: "row value" lines of a profile.csv column, by its header name
col() {
  awk -F, -v n="$2" '/^#/ { next } !h { h = 1; for (i = 1; i <= NF; i++) if ($i == n) c = i; next }
    c && $c != "nan" { print $1, $c }' "$1"
}
# pm: "mean sd n" on stdin -> "mean +- se (n=k)"
pm() { awk '{ if ($3 > 1) printf "%.4g +- %.2g (n=%d)", $1, $2 / sqrt($3), $3; else printf "%.4g (n=1)", $1 }'; }
# over TAG KEY: a summary key over the seeds of TAG
over() {
  local s f
  for s in $seeds; do
    f="$runs/$1-s$s/summary.yaml"
    if [ -f "$f" ]; then key "$f" "$2"; fi
  done | { grep -v nan || true; } | datamash -W mean 1 sstdev 1 count 1 2>/dev/null | sed 's/nan/0/' | pm
  return 0
}
# rowstat TAG COLUMN: "row mean se n" per row over the seeds of TAG
rowstat() {
  local s f
  for s in $seeds; do
    f="$runs/$1-s$s/profile.csv"
    if [ -f "$f" ]; then col "$f" "$2"; fi
  done | datamash -W -s -g 1 mean 2 sstdev 2 count 2 2>/dev/null |
    awk '{ se = ($4 > 1 && $3 != "nan") ? $3 / sqrt($4) : 0; print $1, $2, se, $4 }' | sort -n
}
# rowtable TAG COLUMN...: a markdown table, one line per row, "mean +- se" per column
rowtable() {
  local tag="$1"; shift
  local c tmp
  tmp="$(mktemp -d)"
  for c in "$@"; do rowstat "$tag" "$c" >"$tmp/$c"; done
  printf '| row |'; printf ' %s |' "$@"; echo
  printf '|---|'; printf -- '---|%.0s' "$@"; echo
  local r
  for r in $(cut -d' ' -f1 "$tmp/$1"); do
    printf '| %s |' "$r"
    for c in "$@"; do
      awk -v r="$r" 'NR == 1 { n1 = $4 } $1 == r { printf " %.3g +- %.1g%s |", $2, $3, $4 < n1 ? " (n=" $4 ")" : ""; f = 1 }
        END { if (!f) printf " |" }' "$tmp/$c"
    done
    echo
  done
  rm -rf "$tmp"
}
# dat TAG COLUMN FILE: "row mean se" for gnuplot
dat() { rowstat "$1" "$2" | awk '{ print $1, $2, $3 }' >"$3"; }
# picture TAG FILE [epi_render options]: the last state of seed 1
picture() {
  local log="$runs/$1-s1/run.lcmlog" o="$2"; shift 2
  if [ -f "$log" ]; then nice -n "$nice_n" "$build/epi_render" "$log" "$img/$o" --size 300 "$@" >/dev/null; fi
}
# plot FILE.png TITLE XLABEL YLABEL "gnuplot plot arguments" ["gnuplot settings"]
plot() {
  gnuplot <<EOF
set terminal pngcairo size 560,400 font ",10" noenhanced
set output "$img/$1"
set title "$2"
set xlabel "$3"
set ylabel "$4"
set key top right
set grid
set offsets graph 0.03, graph 0.03, 0, 0
${6:-}
plot $5
EOF
}
hdr() { printf '\n== %s\n' "$*"; }
# rates TAG: how much the sampled window remodels (issue 10), over the seeds of TAG
rates() {
  echo "$1 window: junction removals $(over "$1" junction_removals_per_cell_per_1000), T1 $(over "$1" t1_per_cell_per_1000) per cell per 1000 cycles; interior hexagons $(over "$1" interior_hexagon_fraction)"
}
tmpd="$(mktemp -d)"
trap 'rm -f "$jobfile"; rm -rf "$tmpd"' EXIT

# ---- the scenes -----------------------------------------------------------------------------
island=(config/island.yaml - "${protocol[@]}")
stripe=(config/stripe.yaml - "${protocol[@]}")
confl=(config/confluent.yaml - "${protocol[@]}" --set scene.nx=12 --set scene.ny=12)
fig2d_K="0.2 0.25 0.3 0.35 0.4 0.45"
fig2c_J="0.075 0.225" fig2c_f="0.6 0.7 0.8 0.9" # K = f J around Eq. 24's 0.806 J; J = 0.375: Fig. 2d
fig5_R="2 3 4 5 6 8 10"
fig2c_K() { awk -v j="$1" -v f="$2" 'BEGIN { printf "%.4g", j * f }'; }
# the confluent sampling chi, K / 9 (docs/model.md, "The confluent sampling chi")
chi_of() { awk -v k="$1" 'BEGIN { printf "%.4g", k / 9 }'; }

need_fig2b() { for K in 0.2 0.3 0.4; do want "confl-K$K" "${confl[@]}" --set params.K=$K --set params.chi="$(chi_of $K)"; done; }
need_fig2d() {
  for K in $fig2d_K; do want "confl-K$K" "${confl[@]}" --set params.K=$K --set params.chi="$(chi_of $K)"; done
  # the basal layer on, twice the paper's default motility, half the stiffness; the first two
  # seeds only (each such run costs about one radius-8 island)
  local seeds="$(cut -d' ' -f1-2 <<<"$seeds")"
  for K in 0.25 0.3 0.35; do
    want "confl-sub-K$K" "${confl[@]}" --set params.K=$K --set params.chi="$(chi_of $K)" --set substrate.enabled=true \
      --set params.h0=0.02 --set params.s=0.0005
  done
}
need_fig2c() {
  local J f K
  for K in $fig2d_K; do want "confl-K$K" "${confl[@]}" --set params.K=$K --set params.chi="$(chi_of $K)"; done
  for J in $fig2c_J; do for f in $fig2c_f; do
    K="$(fig2c_K "$J" "$f")"
    want "confl-J$J-K$K" "${confl[@]}" --set params.J=$J --set params.K="$K" --set params.chi="$(chi_of "$K")"
  done; done
}
need_fig3b() {
  want confl-K0.2 "${confl[@]}" --set params.K=0.2 --set params.chi="$(chi_of 0.2)"
  want confl-K0.45 "${confl[@]}" --set params.K=0.45 --set params.chi="$(chi_of 0.45)"
  want confl-J0.075-K0.5 "${confl[@]}" --set params.J=0.075 --set params.K=0.5 --set params.chi="$(chi_of 0.5)"
  want confl-J0.075-K0.2 "${confl[@]}" --set params.J=0.075 --set params.K=0.2 --set params.chi="$(chi_of 0.2)"
}
need_island() { want island-R8 "${island[@]}"; want stripe "${stripe[@]}"; }
need_fig4c() { need_island; }
need_fig4d() { need_island; }
need_fig4e() { :; }
need_fig4f() { need_island; }
need_suppl2a() { want island-R8 "${island[@]}"; }
# largest first: the longest runs start first
need_fig5() {
  for R in $(tr ' ' '\n' <<<"$fig5_R" | sort -rn); do want "island-R$R" "${island[@]}" --set scene.radius=$R; done
  # the frozen state behind the old Fig. 5a numbers (docs/figures.md): no anneal, 5000 cycles
  for R in 10 8 6; do
    want "frozen-R$R" config/island.yaml 2000 "${frozen[@]}" --set scene.radius=$R
  done
}
need_fig6a() {
  want island-R8 "${island[@]}"
  for h in 0.005 0.02; do want "island-R8-h0$h" "${island[@]}" --set params.h0=$h; done
}
need_suppl2b() { need_fig6a; }
need_fig6b() {
  want island-R8 "${island[@]}"
  for K in 0.3 0.6; do want "island-R8-K$K" "${island[@]}" --set params.K=$K; done
}
need_suppl2c() {
  want island-R8 "${island[@]}"
  for s in 0.0005 0.002; do want "island-R8-stiff$s" "${island[@]}" --set params.s=$s; done
}
need_suppl2d() {
  want island-R8 "${island[@]}"
  want hyper-R8 config/island_hypercontractile.yaml - "${protocol[@]}"
}
# Suppl. Movie 1: config/expanding_island.yaml anneals while confined and releases at
# scene.release_cycle (R); one run to R + 3000, analysed over the 1000 cycles after the release
# (early) and over R+2000..R+3000 (late).
movie_protocol=("${protocol[@]}")
[ -n "${VALIDATE_ANNEAL:-}" ] && movie_protocol+=(--set "scene.release_cycle=$VALIDATE_ANNEAL")
release() { "$build/sim_node" "$here/config/expanding_island.yaml" "${movie_protocol[@]}" --get scene.release_cycle; }
movie_runs() {
  local s d R
  R="$(release)"
  for s in $seeds; do
    d="$runs/expand-s$s"
    [ -f "$d/late/summary.yaml" ] && continue
    mkdir -p "$d/early" "$d/late"
    nice -n "$nice_n" "$build/sim_node" "$here/config/expanding_island.yaml" --seed "$s" \
      "${movie_protocol[@]}" --cycles $((R + 3000)) --set run.progress_every=60 \
      --lcm-url "file://$d/run.lcmlog?mode=w" 2>"$d/sim.log"
    nice -n "$nice_n" "$build/analysis_node" --lcm-url "file://$d/run.lcmlog?mode=r&speed=0" \
      --from-cycle "$R" --to-cycle $((R + 1000)) --out "$d/early" >"$d/early/analysis.log" 2>&1
    nice -n "$nice_n" "$build/analysis_node" --lcm-url "file://$d/run.lcmlog?mode=r&speed=0" \
      --from-cycle $((R + 2000)) --to-cycle $((R + 3000)) --out "$d/late" >"$d/late/analysis.log" 2>&1
    if [ "$s" != 1 ]; then rm -f "$d/run.lcmlog"; fi
  done
}
need_movie1() { :; }

# ---- what each section prints ---------------------------------------------------------------
print_fig2b() {
  hdr "Fig. 2b: order against K (confluent 12x12, J = 0.375)"
  local K
  for K in 0.2 0.3 0.4; do
    echo "K=$K hexagon_fraction $(over confl-K$K hexagon_fraction)  shape_index $(over confl-K$K shape_index)  shape_index_sd $(over confl-K$K shape_index_sd)"
    picture "confl-K$K" "fig2b_K$K.png" --color sides
  done
}
# zero crossing of the seed-mean of KEY against the x of "x tag" lines on stdin
crossing() {
  local k="$1" x t
  while read -r x t; do
    echo "$x $(over "$t" "$k" | awk '{ print $1 }')"
  done | awk 'NF < 2 { next } n++ && p * $2 <= 0 && $2 != p { printf "%.4g", px + (0 - p) * ($1 - px) / ($2 - p); f = 1; exit }
    { px = $1; p = $2 } END { if (!f) printf "none" }'
}
print_fig2d() {
  hdr "Fig. 2d: junctional tension against K (confluent 12x12, J = 0.375)"
  local K
  : >"$tmpd/fig2d.dat"
  for K in $fig2d_K; do
    echo "K=$K mean_tension $(over confl-K$K mean_tension)  tension_positive_fraction $(over confl-K$K tension_positive_fraction)"
    rates "confl-K$K"
    echo "$K $(over confl-K$K mean_tension | awk '{ print $1, $3 }')" >>"$tmpd/fig2d.dat"
  done
  echo "T = 0 at K = $(for K in $fig2d_K; do echo "$K confl-K$K"; done | crossing mean_tension) (Eq. 24, hexagons: 0.302)"
  : >"$tmpd/fig2d_sub.dat"
  for K in 0.25 0.3 0.35; do
    echo "basal layer on (h0 0.02, s 0.0005): K=$K mean_tension $(over confl-sub-K$K mean_tension)  tension_positive_fraction $(over confl-sub-K$K tension_positive_fraction)"
    echo "$K $(over confl-sub-K$K mean_tension | awk '{ print $1, $3 }')" >>"$tmpd/fig2d_sub.dat"
  done
  echo "basal layer on: T = 0 at K = $(for K in 0.25 0.3 0.35; do echo "$K confl-sub-K$K"; done | crossing mean_tension)"
  plot fig2d.png "Fig. 2d: mean junctional tension, J = 0.375" "K" "mean tension" \
    "'$tmpd/fig2d.dat' u 1:2:3 w yerrorlines t 'no basal layer', '$tmpd/fig2d_sub.dat' u 1:2:3 w yerrorlines t 'basal layer, h0 0.02, s 0.0005', 0 lc 0 notitle"
}
print_fig2c() {
  hdr "Fig. 2c: where the mean tension changes sign, K against J (confluent 12x12)"
  local J f K
  : >"$tmpd/fig2c.dat"
  for J in $fig2c_J; do
    for f in $fig2c_f; do
      K="$(fig2c_K "$J" "$f")"
      echo "J=$J K=$K mean_tension $(over "confl-J$J-K$K" mean_tension)  shape_index $(over "confl-J$J-K$K" shape_index)  hexagon_fraction $(over "confl-J$J-K$K" hexagon_fraction)"
    done
    K="$(for f in $fig2c_f; do K="$(fig2c_K "$J" "$f")"; echo "$K confl-J$J-K$K"; done | crossing mean_tension)"
    echo "J=$J: T = 0 at K = $K, K/J = $(awk -v k="$K" -v j="$J" 'BEGIN { printf "%.3f", k / j }') (hexagons 0.806, pentagons 0.656)"
    echo "$J $K" >>"$tmpd/fig2c.dat"
  done
  K="$(for K in $fig2d_K; do echo "$K confl-K$K"; done | crossing mean_tension)"
  echo "J=0.375 (the runs of Fig. 2d): T = 0 at K = $K, K/J = $(awk -v k="$K" 'BEGIN { printf "%.3f", k / 0.375 }')"
  echo "0.375 $K" >>"$tmpd/fig2c.dat"
  plot fig2c.png "Fig. 2c: the T = 0 boundary" "J" "K" \
    "[0:0.4] '$tmpd/fig2c.dat' u 1:2 w lp pt 7 t 'measured T = 0', 0.806*x t 'Eq. 24, hexagons', 0.656*x t 'Eq. 24, pentagons'"
}
print_fig3b() {
  hdr "Fig. 3b: <a_n>/<a> against n (confluent 12x12)"
  local t s
  for t in "I confl-K0.2" "II confl-K0.45" "III confl-J0.075-K0.5" "IV confl-J0.075-K0.2"; do
    set -- $t
    echo "case $1: lewis_slope $(over "$2" lewis_slope)  hexagon_fraction $(over "$2" hexagon_fraction)"
    rates "$2"
    for s in $seeds; do
      if [ -f "$runs/$2-s$s/summary.yaml" ]; then
        awk '/^area_ratio:/ { a = 1; next } a && /^  [0-9]+:/ { sub(":", "", $1); print $1, $2; next } a { exit }' \
          "$runs/$2-s$s/summary.yaml"
      fi
    done | datamash -W -s -g 1 mean 2 sstdev 2 count 2 |
      awk '$4 >= 2 { print $1, $2, $3 / sqrt($4) }' >"$tmpd/fig3b_$1.dat"
    awk '{ printf "  n=%s <a_n>/<a> %.3f +- %.3f\n", $1, $2, $3 }' "$tmpd/fig3b_$1.dat"
  done
  plot fig3b.png "Fig. 3b: <a_n>/<a> against n" "polygon class n" "<a_n>/<a>" \
    "for [c in 'I II III IV'] '$tmpd/fig3b_'.c.'.dat' u 1:2:3 w yerrorlines t 'case '.c"
}
# profile_plot FILE TITLE YLABEL COLUMN "tag:title"...: a column against row, over seeds
profile_plot() {
  local f="$1" title="$2" yl="$3" c="$4" spec="" i=0 tt
  shift 4
  for tt in "$@"; do
    dat "${tt%%:*}" "$c" "$tmpd/$f.$i.dat"
    spec+="${spec:+, }'$tmpd/$f.$i.dat' u 1:2:3 w yerrorlines t '${tt#*:}'"
    i=$((i + 1))
  done
  plot "$f" "$title" "row (1 = free edge)" "$yl" "$spec, 0 lc 0 notitle"
}
print_fig4c() {
  hdr "Fig. 4c: traction Tr (Eq. 25) and monolayer stress (Eq. 26) per row"
  echo "island, radius 8:"; rowtable island-R8 traction stress n_cells
  echo "stripe, 24 x 10:"; rowtable stripe traction stress n_cells
  echo "centre stress: island $(over island-R8 center_stress), stripe $(over stripe center_stress); edge traction: island $(over island-R8 edge_traction), stripe $(over stripe edge_traction)"
  rates island-R8; rates stripe
  profile_plot fig4c_traction.png "Fig. 4c: traction per row" "Tr = <F_p . r_hat>" traction island-R8:island stripe:stripe
  profile_plot fig4c_stress.png "Fig. 4c: monolayer stress, Eq. 26" "sigma" stress island-R8:island stripe:stripe
  picture island-R8 fig4_island.png --color row
  picture stripe fig4_stripe.png --color row
}
print_fig4d() {
  hdr "Fig. 4d: apical-basal offset |dr| per row"
  echo "island, radius 8:"; rowtable island-R8 offset offset_normal offset_parallel
  echo "stripe, 24 x 10:"; rowtable stripe offset offset_normal offset_parallel
  profile_plot fig4d_offset.png "Fig. 4d: offset |r_a - r_b| per row" "|dr|" offset island-R8:island stripe:stripe
}
print_fig4e() {
  hdr "Fig. 4e: orientation (H2's measurement; the rows as analysis_node gives them)"
  echo "island, radius 8:"; rowtable island-R8 abscos cos2theta
}
print_fig4f() {
  hdr "Fig. 4f: junctional tension per row (junction in its inner cell's row)"
  echo "island, radius 8:"; rowtable island-R8 tension n_junctions
  echo "stripe, 24 x 10:"; rowtable stripe tension n_junctions
  echo "centre tension: island $(over island-R8 center_tension), stripe $(over stripe center_tension); bulk tension island $(over island-R8 bulk_tension)"
  profile_plot fig4f_tension.png "Fig. 4f: junctional tension per row" "T" tension island-R8:island stripe:stripe
}
print_suppl2a() {
  hdr "Suppl. Fig. 2a: offset normal and parallel to the edge (island, radius 8)"
  rowtable island-R8 offset offset_normal offset_parallel
  local c spec="" i=0
  for c in offset offset_normal offset_parallel; do
    dat island-R8 "$c" "$tmpd/s2a.$i.dat"
    spec+="${spec:+, }'$tmpd/s2a.$i.dat' u 1:2:3 w yerrorlines t '$c'"; i=$((i + 1))
  done
  plot suppl2a.png "Suppl. Fig. 2a: offset components (island, radius 8)" "row" "|dr| component" "$spec"
}
# crosstalk FIG TITLE "tag:label"...: headline numbers, profiles and plots of Fig. 6a or 6b
crosstalk() {
  local f="$1" tt
  hdr "$2"
  shift 2
  for tt in "$@"; do
    local t="${tt%%:*}"
    echo "$t: edge_traction $(over $t edge_traction)  center_stress $(over $t center_stress)  center_tension $(over $t center_tension)  bulk_tension $(over $t bulk_tension)  mean_tension $(over $t mean_tension)"
    rates "$t"
    rowtable "$t" traction offset tension
  done
  profile_plot "${f}_traction.png" "Fig. ${f#fig} i: traction" "Tr" traction "$@"
  profile_plot "${f}_offset.png" "Fig. ${f#fig} ii: offset" "|dr|" offset "$@"
  profile_plot "${f}_tension.png" "Fig. ${f#fig} iii: junctional tension" "T" tension "$@"
}
print_fig6a() {
  crosstalk fig6a "Fig. 6a: h0 = 0.005, 0.01, 0.02 (island, radius 8)" \
    island-R8-h00.005:"h0 0.005" island-R8:"h0 0.01" island-R8-h00.02:"h0 0.02"
}
print_fig6b() {
  crosstalk fig6b "Fig. 6b: K = 0.3, 0.45, 0.6 (island, radius 8)" \
    island-R8-K0.3:"K 0.3" island-R8:"K 0.45" island-R8-K0.6:"K 0.6"
}
# offsets FILE TITLE "tag:label"...: offset profiles against one parameter (Suppl. Fig. 2b, c)
offsets() {
  local f="$1" title="$2" tt
  hdr "$title"
  shift 2
  for tt in "$@"; do echo "${tt%%:*}:"; rowtable "${tt%%:*}" offset offset_normal; done
  profile_plot "$f" "$title" "|dr|" offset "$@"
}
print_suppl2b() {
  offsets suppl2b.png "Suppl. Fig. 2b: offset against motility h0 (island, radius 8)" \
    island-R8-h00.005:"h0 0.005" island-R8:"h0 0.01" island-R8-h00.02:"h0 0.02"
}
print_suppl2c() {
  offsets suppl2c.png "Suppl. Fig. 2c: offset against stiffness s (island, radius 8)" \
    island-R8-stiff0.0005:"s 0.0005" island-R8:"s 0.001" island-R8-stiff0.002:"s 0.002"
}
print_suppl2d() {
  hdr "Suppl. Fig. 2d: four central cells at K = 0.54 (island, radius 8)"
  echo "uniform K = 0.45:"; rowtable island-R8 tension
  echo "four central cells at 1.2 K:"; rowtable hyper-R8 tension
  rates island-R8; rates hyper-R8
  # the difference per row, seed by seed (same seeds, same protocol)
  local s
  for s in $seeds; do
    [ -f "$runs/hyper-R8-s$s/profile.csv" ] && [ -f "$runs/island-R8-s$s/profile.csv" ] || continue
    join <(col "$runs/island-R8-s$s/profile.csv" tension | sort -k1,1) \
      <(col "$runs/hyper-R8-s$s/profile.csv" tension | sort -k1,1) | awk '{ print $1, $3 - $2 }'
  done | datamash -W -s -g 1 mean 2 sstdev 2 count 2 |
    awk '{ se = $4 > 1 ? $3 / sqrt($4) : 0; print $1, $2, se }' | sort -n >"$tmpd/s2d.dat"
  echo "difference hyper - uniform per row (mean +- se over seeds):"
  awk '{ printf "  row %s: %+.4f +- %.4f\n", $1, $2, $3 }' "$tmpd/s2d.dat"
  profile_plot suppl2d.png "Suppl. Fig. 2d: junctional tension" "T" tension island-R8:"uniform K 0.45" hyper-R8:"4 central cells 1.2 K"
  plot suppl2d_diff.png "Suppl. Fig. 2d: tension change per row" "row" "T(hyper) - T(uniform)" \
    "'$tmpd/s2d.dat' u 1:2:3 w yerrorlines t 'change', 0 lc 0 notitle"
}
print_movie1() {
  local R
  R="$(release)"
  hdr "Suppl. Movie 1: expanding island (10 x 10 at zeta 0.7, annealed while confined, released at cycle $R)"
  local w s
  for w in early late; do
    echo "$w window:"
    # rowtable over expand-s*/$w
    local t="expand-$w"
    for s in $seeds; do
      mkdir -p "$runs/$t-s$s"
      for f in profile.csv summary.yaml; do
        if [ -f "$runs/expand-s$s/$w/$f" ]; then cp "$runs/expand-s$s/$w/$f" "$runs/$t-s$s/$f"; fi
      done
    done
    rowtable "$t" cos2theta abscos offset
    echo "hexagon_fraction $(over "$t" hexagon_fraction)"
    rates "$t"
  done
  local c log="$runs/expand-s1/run.lcmlog"
  for c in 0 200 1000 3000; do
    if [ -f "$log" ]; then
      nice -n "$nice_n" "$build/epi_render" "$log" "$img/movie1_$c.png" --cycle $((R + c)) --size 300 \
        --color aspect >/dev/null
    fi
  done
  profile_plot movie1_cos2.png "Suppl. Movie 1: <cos 2 theta> per row" "<cos 2 theta>" cos2theta \
    expand-early:"cycles 0-1000 after release" expand-late:"cycles 2000-3000 after release"
}
# per_seed TAG AWK: one number per seed from its profile.csv (awk program over the CSV lines
# after the header, with the columns row, n_cells, traction, ...) -> "mean +- se (n=k)"
per_seed() {
  local s f
  for s in $seeds; do
    f="$runs/$1-s$s/profile.csv"
    if [ -f "$f" ]; then grep -v '^#' "$f" | awk -F, "NR > 1 { $2 }"; fi
  done | { grep -v nan || true; } | datamash -W mean 1 sstdev 1 count 1 2>/dev/null | sed 's/nan/0/' | pm
  return 0
}
# Why the centre stress rises or levels off (issue 10, item 4).
print_fig5_why() {
  local R t z
  for t in island-R10 frozen-R10; do
    echo "per-row traction at radius 10, $t: each seed (+- its blocked error), then over seeds"
    local s
    for s in $seeds; do
      [ -f "$runs/$t-s$s/profile.csv" ] || continue
      printf '  seed %s:' "$s"
      grep -v '^#' "$runs/$t-s$s/profile.csv" | awk -F, 'NR > 1 { printf " %d:%.2e(%.0e)", $1, $3, $4 }'; echo
    done
    rowtable "$t" traction stress n_cells
  done
  profile_plot fig5_r10_traction.png "Traction per row at radius 10" "Tr" traction \
    island-R10:"remodelled" frozen-R10:"frozen (no anneal)"
  echo "Tests (per seed, then mean +- se over seeds):"
  echo "  z = first row whose over-seed mean traction is within 2 se of 0; tail = sum of Tr from row z in;"
  echo "  trunc = Eq. 26 summed to row z-1; diameter = sum_r N_r Tr(r) / N_1 (force balance across a"
  echo "  diameter, averaged over its direction, per edge cell)"
  : >"$tmpd/fig5_alt.dat"
  : >"$tmpd/fig5_frozen.dat"
  for t in $(for R in $fig5_R; do echo "island-R$R"; done) frozen-R6 frozen-R8 frozen-R10; do
    z="$(rowstat "$t" traction | awk '$4 > 1 && $2 < 2 * $3 { print $1; exit }')"
    [ -n "$z" ] || z=999
    local tail trunc diam
    tail="$(per_seed "$t" "if (\$1 >= $z) s += \$3 } END { print s + 0")"
    trunc="$(per_seed "$t" "if (\$1 < $z) s += \$3 } END { print s + 0")"
    diam="$(per_seed "$t" "if (\$1 == 1) n1 = \$2; s += \$2 * \$3 } END { print s / n1")"
    echo "  $t: Eq.26 $(over "$t" center_stress)  z=$z  tail $tail  trunc $trunc  diameter $diam"
    R="${t##*-R}"
    if [[ "$t" == island-* ]]; then
      echo "$R $(awk '{ print $1, $3 }' <<<"$trunc") $(awk '{ print $1, $3 }' <<<"$diam")" >>"$tmpd/fig5_alt.dat"
    else
      echo "$R $(over "$t" center_stress | awk '{ print $1, $3 }')" >>"$tmpd/fig5_frozen.dat"
    fi
  done
  sort -n -o "$tmpd/fig5_frozen.dat" "$tmpd/fig5_frozen.dat"
}
print_fig5() {
  hdr "Fig. 5a,b: centre stress and centre tension against island radius"
  local R
  : >"$tmpd/fig5.dat"
  echo "| radius | rows | cells | centre stress (Eq. 26) | centre tension | edge traction | removals / cell / 1000 |"
  echo "|---|---|---|---|---|---|---|"
  for R in $fig5_R; do
    local t="island-R$R"
    echo "| $R | $(over $t rows | awk '{ print $1 }') | $(rowstat $t n_cells | awk '{ n += $2 } END { printf "%.0f", n }') | $(over $t center_stress) | $(over $t center_tension) | $(over $t edge_traction) | $(over $t junction_removals_per_cell_per_1000) |"
    echo "$R $(over $t center_stress | awk '{ print $1, $3 }') $(over $t center_tension | awk '{ print $1, $3 }')" >>"$tmpd/fig5.dat"
  done
  print_fig5_why
  plot fig5a.png "Fig. 5a: centre stress" "island radius (rows)" "sigma at the centre" \
    "'$tmpd/fig5.dat' u 1:2:3 w yerrorlines t 'Eq. 26, remodelled', '$tmpd/fig5_frozen.dat' u 1:2:3 w yerrorlines t 'Eq. 26, frozen (no anneal)', '$tmpd/fig5_alt.dat' u 1:2:3 w yerrorlines t 'Eq. 26 to the last row with traction', '$tmpd/fig5_alt.dat' u 1:4:5 w yerrorlines t 'force balance on a diameter'" "set key bottom right; set yrange [0:*]"
  plot fig5b.png "Fig. 5b: centre junctional tension" "island radius (rows)" "T at the centre" \
    "'$tmpd/fig5.dat' u 1:4:5 w yerrorlines t 'centre tension'" "set key bottom right; set yrange [0:*]"
}

# ---- main -----------------------------------------------------------------------------------
if ((do_run)); then
  for s in "${sections[@]}"; do "need_$s"; done
  run_jobs
  if [[ " ${sections[*]} " == *" movie1 "* ]]; then movie_runs; fi
fi
if ((do_print)); then
  echo "protocol: the configurations' own (docs/model.md, \"Remodelled scenes\")${protocol[*]:+, with ${protocol[*]}}; seeds: $seeds"
  for s in "${sections[@]}"; do "print_$s"; done
fi
