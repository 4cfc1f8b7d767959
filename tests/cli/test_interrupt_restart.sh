#!/bin/sh
# Ctrl-C, then resume (docs/cli.md, "Interrupts" and "Restart"): a run with checkpoints, sent
# SIGINT once its first checkpoint is written, stops after its step with exit code 130, marks its
# result interrupted and checkpoints that step; `shard resume` then completes the result so that it
# equals an uninterrupted run's: the same output steps, sidecar and last step, field for field.
# The case: spall-1d to 150 us (60 000 steps of 300 particles, several seconds).
# Usage: test_interrupt_restart.sh SHARD SOURCE_DIR WORK_DIR
set -u
shard=$1
source_dir=$2
work=$3
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"
case_file="$work/case.toml"
sed -e 's/^end_time = 2.5e-6$/end_time = 1.5e-4/' \
  -e 's/^interval = 2.5e-7$/interval = 2.5e-6\ncheckpoint_interval = 2.0e-5/' \
  "$source_dir/samples/spall-1d/spall-1d.toml" >"$case_file"
export OMP_NUM_THREADS=1
"$shard" run "$case_file" -o "$work/full" --quiet >/dev/null 2>&1
check "the uninterrupted run exits 0" test $? -eq 0

"$shard" run "$case_file" -o "$work/cut" --quiet >"$work/cut.out" 2>"$work/cut.err" &
pid=$!
waited=0
while [ ! -f "$work/cut/spall-1d.checkpoint.h5" ] && [ "$waited" -lt 600 ]; do
  sleep 0.05
  waited=$((waited + 1))
done
kill -INT "$pid"
wait "$pid"
code=$?
check "the interrupted run exits 130" test "$code" -eq 130
check "it says it was interrupted after a step" \
  grep -Eq "^shard: interrupted by SIGINT after step [0-9]+ at t = " "$work/cut.err"
"$shard" info "$work/cut/spall-1d.h5" --quick >"$work/cut.info" 2>&1
check "its result is marked interrupted" grep -q "^  status        interrupted: SIGINT$" \
  "$work/cut.info"
"$shard" resume "$work/cut/spall-1d.h5" >/dev/null 2>"$work/resume.err"
check "shard resume completes it (exit 0)" test $? -eq 0
"$shard" info "$work/cut/spall-1d.h5" --quick >"$work/resumed.info" 2>&1
check "the resumed result is completed" grep -q "^  status        completed$" "$work/resumed.info"
check "it restarted from the interrupted step" \
  grep -Eq "^  restart 1 .* from step [0-9]+ \(t = " "$work/resumed.info"
check "it has the uninterrupted run's output steps" test "$(grep '^  output steps' "$work/resumed.info")" = \
  "$("$shard" info "$work/full/spall-1d.h5" --quick | grep '^  output steps')"
check "its sidecar is the uninterrupted run's" cmp -s "$work/full/spall-1d.xdmf" \
  "$work/cut/spall-1d.xdmf"
"$shard" export "$work/full/spall-1d.h5" --csv "$work/full.csv" >/dev/null 2>&1
"$shard" export "$work/cut/spall-1d.h5" --csv "$work/cut.csv" >/dev/null 2>&1
check "its last step equals the uninterrupted run's, field for field" \
  cmp -s "$work/full.csv" "$work/cut.csv"
finish_checks
