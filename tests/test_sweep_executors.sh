#!/usr/bin/env bash
# test_sweep_executors - one small sweep spec (2 island sizes x 2 seeds) through the three
# executors of scripts/sweep-run: local GNU parallel, parallel over two "hosts" with a
# stand-in ssh (on shared storage, and with --transfer to hosts of their own directories),
# and a 4-task Slurm array on a one-node Slurm started here (in a private
# network namespace); collect's tables must be byte for byte the same.  Then: a rerun skips
# the complete runs and rewrites the same tables; a failed run is reported with its index
# and its log while the others complete, and a rerun completes only it.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
cat >"$T/small.yaml" <<EOS
name: small
base: $S/config/island.yaml
set: {run.publish_every: 10, run.anneal_cycles: 0, run.sample_from: 0}
grid:
  scene.radius: [2, 3]
seeds: [1, 2]
cycles: 300
analysis: {from_cycle: 100}
EOS
tables="runs.csv points.csv profiles.csv"
same() { for f in $tables; do cmp -s "$1/$f" "$2/$f" || return 1; done; }

"$S/scripts/sweep-run" "$T/small.yaml" --jobs 2 --out "$T/local" >"$T/local.out" 2>&1; rc=$?
check "local: exit 0" '[ $rc -eq 0 ]'
check "local: 4 runs done" '[ "$(grep -c "done:" "$T/local.out")" -eq 4 ]'
check "local: joblog has 4 jobs, all exit 0" '[ "$(awk -F"\t" "NR>1 && \$7==0" "$T/local/joblog" | wc -l)" -eq 4 ]'
check "local: runs.csv has a header and 4 rows" '[ "$(wc -l <"$T/local/runs.csv")" -eq 5 ]'
col() { awk -F, -v k="$2" 'NR==1{for(i=1;i<=NF;i++) if($i==k) c=i; next} {print $c}' "$1"; }
check "points.csv: 2 points of 2 seeds" '[ "$(col "$T/local/points.csv" n_seeds | tr "\n" " ")" = "2 2 " ]'
# the point's mean is the mean of its two runs (mean_tension of runs 0 and 1)
m=$(col "$T/local/runs.csv" mean_tension | head -2 | awk '{s+=$1} END{printf "%.8g", s/2}')
p=$(col "$T/local/points.csv" mean_tension | head -1)
check "points.csv: mean over seeds ($p = $m)" 'awk -v a="$m" -v b="$p" "BEGIN{exit !((a-b)^2 < 1e-16)}"'
check "profiles.csv: rows of both points" '[ "$(col "$T/local/profiles.csv" point | sort -u | wc -l)" -eq 2 ]'
check "every summary key and its _sem is a column" 'head -1 "$T/local/points.csv" | grep -q ",center_stress,center_stress_sem," && head -1 "$T/local/points.csv" | grep -q ",hexagon_fraction,hexagon_fraction_sem,"'

# The plot scripts run on these tables (gnuplot, no warning), PNG and PDF.
if command -v gnuplot >/dev/null; then
  for gp in fig5 fig6 suppl2bc fig4 fig4e; do
    for ext in png pdf; do
      gnuplot -e "plots='$S/plots'; dir='$T/local'; out='$T/local/$gp'; ext='$ext'; title='test'; key='scene.radius'" \
        "$S/plots/$gp.gp" >"$T/gp.err" 2>&1
      [ -s "$T/gp.err" ] && { echo "$gp.gp ($ext):"; cat "$T/gp.err"; }
      check "plots/$gp.gp makes a $ext without a warning" '[ ! -s "$T/gp.err" ] && [ -s "$T/local/$gp.$ext" ]'
    done
  done
  check "the PNG is a PNG, the PDF a PDF" '[ "$(head -c 4 "$T/local/fig5.png" | od -An -tx1 | tr -d " ")" = 89504e47 ] && [ "$(head -c 4 "$T/local/fig5.pdf")" = "%PDF" ]'
else
  fail "gnuplot is missing (scripts/setup.sh installs gnuplot-nox)"
fi

# scripts/reproduce on a spec of the same runs with a plot and pictures: the runs are
# complete, so it only draws (into --out/small).
{ cat "$T/small.yaml"; printf 'plot: %s/plots/fig5.gp\npictures:\n  - {point: 1, seed: 2, color: tension}\n  - {point: 0, cycle: 200}\n' "$S"; } >"$T/plotted.yaml"
mkdir -p "$T/rep" && cp -r "$T/local" "$T/rep/plotted"
"$S/scripts/reproduce" "$T/plotted.yaml" --out "$T/rep" --jobs 2 >"$T/rep.out" 2>&1; rc=$?
check "reproduce: exit 0, no run rerun" '[ $rc -eq 0 ] && [ "$(grep -c "already complete" "$T/rep.out")" -eq 4 ]'
check "reproduce: the plot as PNG and PDF" '[ -s "$T/rep/plotted/small.png" ] && [ -s "$T/rep/plotted/small.pdf" ]'
check "reproduce: the pictures, named by run, colour and cycle" '[ -s "$T/rep/plotted/small-run0003-tension.png" ] && [ -s "$T/rep/plotted/small-run0000-row-c200.png" ]'
# another figure of the same runs (its own name, the same configurations and window) copies
# them from the first instead of running them; a different window is run, not copied
sed 's/^name: .*/name: again/' "$T/small.yaml" >"$T/again.yaml"
"$S/scripts/reproduce" "$T/again.yaml" --out "$T/rep" --jobs 2 >"$T/again.out" 2>&1; rc=$?
check "reproduce: the runs another figure made are copied, not run ($(grep -c "copied from" "$T/again.out") copied)" '[ $rc -eq 0 ] && [ "$(grep -c "copied from $T/rep/plotted/runs/" "$T/again.out")" -eq 4 ] && [ "$(grep -c "already complete" "$T/again.out")" -eq 4 ]'
check "reproduce: the copies give the same tables" 'same "$T/rep/plotted" "$T/rep/again"'
sed 's/^name: .*/name: later/; s/^analysis: .*/analysis: {from_cycle: 150}/' "$T/small.yaml" >"$T/later.yaml"
"$S/scripts/reproduce" "$T/later.yaml" --out "$T/rep" --jobs 2 >"$T/later.out" 2>&1; rc=$?
check "reproduce: runs of another window are run, not copied" '[ $rc -eq 0 ] && ! grep -q "copied from" "$T/later.out" && [ "$(grep -c "done:" "$T/later.out")" -eq 4 ]'

printf '1/hostA\n1/hostB\n' >"$T/logins"
STAND_IN_SSH_LOG="$T/ssh.log" "$S/scripts/sweep-run" "$T/small.yaml" --executor ssh \
  --sshloginfile "$T/logins" --ssh "$S/tests/stand-in-ssh" --out "$T/ssh" >"$T/ssh.out" 2>&1; rc=$?
[ $rc -eq 0 ] || cat "$T/ssh.out"
check "ssh: exit 0" '[ $rc -eq 0 ]'
check "ssh: both hosts ran runs" '[ "$(sort -u "$T/ssh.log" | wc -l)" -eq 2 ]'
check "ssh: tables equal the local run's" 'same "$T/local" "$T/ssh"'

# No shared storage: each "host" has its own home (the stand-in's STAND_IN_SSH_ROOT), the runs'
# directories are copied there and back by rsync through the same stand-in.
STAND_IN_SSH_ROOT="$T/hosts" STAND_IN_SSH_LOG="$T/tr-ssh.log" "$S/scripts/sweep-run" "$T/small.yaml" \
  --executor ssh --transfer --sshloginfile "$T/logins" --ssh "$S/tests/stand-in-ssh" --out "$T/tr" \
  >"$T/tr.out" 2>&1; rc=$?
[ $rc -eq 0 ] || cat "$T/tr.out"
check "ssh --transfer: exit 0" '[ $rc -eq 0 ]'
check "ssh --transfer: the 4 runs ran as run-dir of a relative directory" '[ "$(grep -c "^epi_sweep: run runs/000[0-3] done" "$T/tr.out")" -eq 4 ]'
check "ssh --transfer: both hosts ran runs" '[ "$(sort -u "$T/tr-ssh.log" | wc -l)" -eq 2 ]'
check "ssh --transfer: the run directories came back (log, tables, marker; no pending)" \
  '[ "$(ls "$T"/tr/runs/000[0-3]/complete "$T"/tr/runs/000[0-3]/run.lcmlog | wc -l)" -eq 8 ] && ! ls "$T"/tr/runs/*/pending 2>/dev/null'
check "ssh --transfer: the hosts kept nothing (--cleanup)" '[ -z "$(find "$T/hosts" -type f)" ]'
check "ssh --transfer: tables equal the local run's" 'same "$T/local" "$T/tr"'
# the hosts' homes are apart from this directory: a run directory that is not copied there
# is not found (so the check above would fail without --transferfile)
STAND_IN_SSH_ROOT="$T/hosts" "$S/tests/stand-in-ssh" hostA "$B/epi_sweep" run-dir runs/0000 >"$T/tr-no.out" 2>&1; rc=$?
check "a host does not see the local run directory (rc $rc)" '[ $rc -ne 0 ] && grep -q "runs/0000/pending" "$T/tr-no.out"'
"$S/scripts/sweep-run" "$T/small.yaml" --executor ssh --transfer --sshloginfile "$T/logins" \
  --ssh "$S/tests/stand-in-ssh" --out "$T/tr" >"$T/tr-again.out" 2>&1; rc=$?
check "ssh --transfer: a rerun prepares nothing and ships nothing" '[ $rc -eq 0 ] && [ "$(grep -c "already complete" "$T/tr-again.out")" -eq 4 ] && ! grep -q "run-dir\|done$" "$T/tr-again.out"'
"$S/scripts/sweep-run" "$T/small.yaml" --transfer --out "$T/tr" >"$T/tr-bad.out" 2>&1; rc=$?
check "--transfer without --executor ssh is refused" '[ $rc -eq 2 ] && grep -q "transfer is for --executor ssh" "$T/tr-bad.out"'

netns_available
unshare -n bash -c '
  . "$EPI_SOURCE_DIR/tests/lib.sh"; . "$S/tests/slurm-one-node.sh"
  slurm_start "$T/slurmd" || { slurm_stop; exit 1; }
  timeout 60 "$S/scripts/sweep-run" "$T/small.yaml" --executor slurm --wait --out "$T/slurm" \
    >"$T/slurm.out" 2>&1; echo $? >"$T/slurm.rc"
  slurm_stop' >"$T/slurmctl.out" 2>&1
cat "$T/slurmctl.out"
check "slurm: sweep-run --wait exit 0 ($(cat "$T/slurm.rc" 2>/dev/null))" '[ "$(cat "$T/slurm.rc" 2>/dev/null)" = 0 ]'
check "slurm: 4 array tasks ran" '[ "$(ls "$T/slurm/slurm"/run-*.out 2>/dev/null | wc -l)" -eq 4 ]'
check "slurm: tables equal the local run's" 'same "$T/local" "$T/slurm"'
[ "$fails" = 0 ] || { cat "$T/slurm.out"; tail -n 5 "$T/slurm/slurm/"*.out; }

cp "$T/local/points.csv" "$T/points.before"
cp "$T/local/joblog" "$T/joblog.before"
"$S/scripts/sweep-run" "$T/small.yaml" --jobs 2 --out "$T/local" >"$T/again.out" 2>&1; rc=$?
check "rerun: every run skipped as complete" '[ $rc -eq 0 ] && [ "$(grep -c "already complete" "$T/again.out")" -eq 4 ]'
check "rerun: the same tables" 'cmp -s "$T/points.before" "$T/local/points.csv"'
check "rerun: the joblog keeps the first run's lines and adds 4 (one header)" \
  'cmp -s "$T/joblog.before" <(head -n "$(wc -l <"$T/joblog.before")" "$T/local/joblog") && [ "$(wc -l <"$T/local/joblog")" -eq 9 ] && [ "$(grep -c "^Seq" "$T/local/joblog")" -eq 1 ]'

# A sim_node that fails for seed 2: run 1 fails, the others complete.
mkdir -p "$T/bin"
cat >"$T/bin/sim_node" <<EOB
#!/bin/bash
grep -q "seed: 2" "\$1" && { echo "stand-in failure for seed 2"; exit 7; }
exec "$B/sim_node" "\$@"
EOB
chmod +x "$T/bin/sim_node"; ln -s "$B/analysis_node" "$T/bin/analysis_node"
for i in 0 1 2; do "$B/epi_sweep" run-one "$T/small.yaml" $i --out "$T/fail" --bin "$T/bin" >>"$T/fail.out" 2>&1; echo $? >>"$T/fail.rc"; done
check "a failed run exits 1, the others 0" '[ "$(tr "\n" " " <"$T/fail.rc")" = "0 1 0 " ]'
check "the failure names the run, the program and its log" 'grep -q "run 1 failed: sim_node exited with status 7; log .*/runs/0001/sim.log" "$T/fail.out"'
"$B/epi_sweep" collect "$T/small.yaml" --out "$T/fail" >"$T/collect.out" 2>&1; rc=$?
check "collect reports the failed and the missing run, exit 1" '[ $rc -eq 1 ] && grep -q "run 1 failed: sim_node exited with status 7" "$T/collect.out" && grep -q "run 3 is not complete" "$T/collect.out"'
check "collect: n_seeds 1 where a seed is missing" '[ "$(col "$T/fail/points.csv" n_seeds | tr "\n" " ")" = "1 1 " ]'
"$S/scripts/sweep-run" "$T/small.yaml" --jobs 2 --out "$T/fail" >"$T/resume.out" 2>&1; rc=$?
check "resume: only runs 1 and 3 run, tables equal the local run's" '[ $rc -eq 0 ] && [ "$(grep -c "already complete" "$T/resume.out")" -eq 2 ] && same "$T/local" "$T/fail"'
# An edited spec reruns: another cycle count invalidates every marker.
sed 's/cycles: 300/cycles: 320/' "$T/small.yaml" >"$T/edited.yaml"
"$B/epi_sweep" run-one "$T/edited.yaml" 0 --out "$T/local" >"$T/edit.out" 2>&1
check "a changed configuration reruns the run" 'grep -q "run 0 done" "$T/edit.out"'
echo "test_sweep_executors: $fails failed"
[ "$fails" = 0 ]
