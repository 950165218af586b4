#!/usr/bin/env bash
# test_checkpoint_rng - a checkpoint written before run.rng existed (tests/data/
# island_r3_e12e28a.ckpt, by the sim_node of commit e12e28a, tests/data/README.md: its stored
# configuration has no run.rng, its generator is an mt19937) resumes with that generator:
# sim_node --resume exits 0, the resumed run's PARAMS say `rng: mt19937` (not the default
# taus2), the checkpoint it writes stores an mt19937 and `rng: mt19937`, and two resumes give
# the same log bit for bit (test_determinism's comparison).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C
CK=$S/tests/data/island_r3_e12e28a.ckpt
check "the data file stores an mt19937 and a configuration without run.rng" \
  'strings "$CK" | grep -qx mt19937 && ! strings "$CK" | grep -q "^ *rng:"'
for k in 1 2; do
  "$B/sim_node" --resume "$CK" --cycles 40 --quiet --no-control \
    --lcm-url "file://$T/r$k.lcmlog?mode=w" --checkpoint-out "$T/r$k.ckpt" 2>"$T/r$k.err"
  rc=$?
  check "resume $k: exit 0 (got $rc: $(head -c 300 "$T/r$k.err"))" '[ "$rc" = 0 ]'
done
check "the resumed run's PARAMS say rng: mt19937" \
  'strings "$T/r1.lcmlog" | grep -qx "  rng: mt19937" && ! strings "$T/r1.lcmlog" | grep -q "rng: taus2"'
check "the checkpoint it writes stores an mt19937 and rng: mt19937" \
  'strings "$T/r1.ckpt" | grep -qx mt19937 && strings "$T/r1.ckpt" | grep -qx "  rng: mt19937"'
"$B/test_determinism" "$T/r1.lcmlog" "$T/r2.lcmlog" >"$T/cmp.out" 2>&1
rc=$?
check "two resumes: the same log ($(cat "$T/cmp.out"))" '[ "$rc" = 0 ]'
echo "test_checkpoint_rng: $fails failed"
[ "$fails" = 0 ]
