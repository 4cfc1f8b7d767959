#!/bin/sh
# Checkpoints and restart through the command line (docs/cli.md, "Restart"; docs/results.md,
# "Checkpoints in runs"): the spall-1d sample with a checkpoint every 5e-7 s, run uninterrupted,
# and run stopped part-way (run.max_steps = 700) then restarted with the case as written; every
# output step of the two results is equal field for field (same thread count), and so are the
# sidecars and the diagnostics rows written every 5e-8 s between the output steps. Then what a restart refuses (a changed case, naming the difference; a shorter end
# time; no checkpoint), a later end time, "nothing to do", and the checks of the key.
# Usage: test_restart.sh SHARD SOURCE_DIR WORK_DIR
set -u
shard=$1
source_dir=$2
work=$3
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"
: "${OMP_NUM_THREADS:=2}"  # every run of the script with the same thread count
export OMP_NUM_THREADS
full="$work/full.toml"
sed -e 's/^name = "spall-1d"$/name = "spall"\ncheckpoint_interval = 5e-7\ndiagnostics_interval = 5e-8/' \
  "$source_dir/samples/spall-1d/spall-1d.toml" >"$full"
part="$work/part.toml"
sed -e 's/^dimension = 1$/dimension = 1\nmax_steps = 700/' "$full" >"$part"

"$shard" run "$full" -o "$work/whole" -q >"$work/whole.out" 2>&1
check "the uninterrupted run exits 0" test $? -eq 0
check "its summary counts the checkpoints, their size and the time writing" \
  grep -Eq "^  checkpoints  +[0-9]+ written to spall.checkpoint.h5 \([0-9.e+-]+ MB each\), [0-9.e+-]+ s writing$" \
  "$work/whole.out"
check "the checkpoint is beside the result" test -f "$work/whole/spall.checkpoint.h5"
check "no temporary checkpoint is left" test ! -e "$work/whole/spall.checkpoint.h5.tmp"

"$shard" run "$part" -o "$work/split" -q >"$work/part.out" 2>&1
check "the run stopped at step 700 exits 0" test $? -eq 0
"$shard" run "$full" --restart "$work/split/spall.h5" -q >"$work/restart.out" 2>&1
check "the restart with the case as written exits 0" test $? -eq 0
check "it ends where the uninterrupted run ends" \
  test "$(grep '^  steps' "$work/restart.out")" = "$(grep '^  steps' "$work/whole.out")"
steps=$("$shard" info "$work/whole/spall.h5" --quick | sed -n 's/^  output steps  \([0-9]*\),.*/\1/p')
check "both results have the same output steps" test "$steps" = \
  "$("$shard" info "$work/split/spall.h5" --quick | sed -n 's/^  output steps  \([0-9]*\),.*/\1/p')"
same=0
k=0
while [ "$k" -lt "$steps" ]; do
  "$shard" export "$work/whole/spall.h5" --step "$k" --csv "$work/whole-$k.csv" >/dev/null 2>&1
  "$shard" export "$work/split/spall.h5" --step "$k" --csv "$work/split-$k.csv" >/dev/null 2>&1
  cmp -s "$work/whole-$k.csv" "$work/split-$k.csv" && same=$((same + 1))
  k=$((k + 1))
done
check "every output step ($steps) of the restarted run equals the uninterrupted run's, field for field" \
  test "$same" -eq "$steps" -a "$steps" -gt 5
check "the sidecars are the same" cmp -s "$work/whole/spall.xdmf" "$work/split/spall.xdmf"
"$shard" export "$work/whole/spall.h5" --table diagnostics --csv "$work/whole-diagnostics.csv" \
  >/dev/null 2>&1
"$shard" export "$work/split/spall.h5" --table diagnostics --csv "$work/split-diagnostics.csv" \
  >/dev/null 2>&1
check "the diagnostics rows of the diagnostics interval are the same, row for row" \
  cmp -s "$work/whole-diagnostics.csv" "$work/split-diagnostics.csv"
check "and there are more of them than output steps (5e-8 s against 2.5e-7 s)" \
  test "$(wc -l <"$work/whole-diagnostics.csv")" -gt $((steps * 4))
"$shard" info "$work/split/spall.h5" >"$work/info.out" 2>&1
check "shard info reads the restarted result and checks every dataset" test $? -eq 0
check "it says the run completed" grep -q "^  completed     yes" "$work/info.out"
check "it lists the restart (from step 700)" grep -q "^  restart 1 .* from step 700 (t = " \
  "$work/info.out"

"$shard" run "$full" --restart "$work/split/spall.h5" >"$work/again.out" 2>&1
check "a restart of the completed run exits 0" test $? -eq 0
check "and says there is nothing to do" grep -q "nothing to do" "$work/again.out"

# A changed case is refused, naming each difference and its line; a shorter end time too.
sed -e 's/^spacing = 2.0e-5$/spacing = 2.5e-5/' -e 's/^velocity = \[100.0\]$/velocity = [120.0]/' \
  "$full" >"$work/changed.toml"
cp -r "$work/split" "$work/copy"
"$shard" run "$work/changed.toml" --restart "$work/copy/spall.h5" >"$work/changed.out" 2>&1
check "a changed case is refused with exit 1" test $? -eq 1
check "naming the spacing that changed" \
  grep -q "bodies\[0\].spacing (line [0-9]*): 2e-05 -> 2.5e-05" "$work/changed.out"
check "and the velocity" grep -q "bodies\[0\].velocity\[0\] (line [0-9]*): 100 -> 120" \
  "$work/changed.out"
check "the refused restart leaves the result alone" cmp -s "$work/copy/spall.h5" \
  "$work/split/spall.h5"
sed -e 's/^end_time = 2.5e-6$/end_time = 2.0e-6/' "$full" >"$work/shorter.toml"
"$shard" run "$work/shorter.toml" --restart "$work/copy/spall.h5" >"$work/shorter.out" 2>&1
check "a shorter end time is refused" sh -c "test $? -eq 1 && grep -q 'run.end_time (line [0-9]*): 2.5e-06 -> 2e-06' '$work/shorter.out'"

# A later end time: the run goes on from its last checkpoint to the new end.
sed -e 's/^end_time = 2.5e-6$/end_time = 3.0e-6/' "$full" >"$work/longer.toml"
"$shard" run "$work/longer.toml" --restart "$work/copy/spall.h5" -q >"$work/longer.out" 2>&1
check "a later end time continues the run (exit 0)" test $? -eq 0
check "to the new end time" grep -q "^  steps  .* to t = 3e-06 s" "$work/longer.out"
"$shard" info "$work/copy/spall.h5" --quick >"$work/longer-info.out" 2>&1
check "its result ends at 3e-06 s, one output step later, completed" \
  sh -c "grep -q '^  output steps  $((steps + 2)), t = 0 s to 3e-06 s' '$work/longer-info.out' && grep -q '^  completed     yes' '$work/longer-info.out'"

# No checkpoint: refused, saying why.
sed -e '/^checkpoint_interval/d' "$full" >"$work/plain.toml"
"$shard" run "$work/plain.toml" -o "$work/plain" -q >/dev/null 2>&1
"$shard" run "$work/plain.toml" --restart "$work/plain/spall.h5" >"$work/none.out" 2>&1
check "a result without a checkpoint is refused" \
  sh -c "test $? -eq 1 && grep -q 'has no checkpoint' '$work/none.out'"

# The key: simulated seconds, or wall clock with a unit; anything else refused at its line.
for value in '"30 min"' '"2 h"' '"90 s"' '1e-7'; do
  sed -e "s/^checkpoint_interval = .*/checkpoint_interval = $value/" "$full" >"$work/key.toml"
  "$shard" run "$work/key.toml" --dry-run >/dev/null 2>&1
  check "checkpoint_interval = $value is taken" test $? -eq 0
done
for value in '"30 parsecs"' '"fast"' '"0 min"' '0' '-1'; do
  sed -e "s/^checkpoint_interval = .*/checkpoint_interval = $value/" "$full" >"$work/key.toml"
  "$shard" run "$work/key.toml" --dry-run >"$work/key.out" 2>&1
  check "checkpoint_interval = $value is refused at its line" \
    sh -c "test $? -eq 2 && grep -q 'key.toml:[0-9]*:[0-9]*: output.checkpoint_interval: ' '$work/key.out'"
done
sed -e 's/^checkpoint_interval = .*/checkpoint_interval = "1 s"/' "$full" >"$work/wall.toml"
"$shard" run "$work/wall.toml" -o "$work/wall" -q >"$work/wall.out" 2>&1
check "a wall-clock interval writes the checkpoint at the end at least" \
  sh -c "test $? -eq 0 && test -f '$work/wall/spall.checkpoint.h5' && grep -Eq '^  checkpoints  +[1-9]' '$work/wall.out'"
finish_checks
