#!/bin/sh
# A run killed with SIGKILL (docs/results.md, "Checkpoints in runs"): the spall-1d sample at
# 6 um (1000 particles, about 3300 steps, some seconds) with an output step every 1.25e-7 s and a
# checkpoint every three, killed five times at a random moment after its first checkpoint. Each
# time `shard info` reads the result and checks every dataset, every complete output step equals
# the uninterrupted run's field for field, and the restart from the last checkpoint (`shard run
# --restart`, or `shard resume` every other time) completes with every output step equal to the
# uninterrupted run's. The random moments are printed; SHARD_SIGKILL_SEED repeats them.
# Usage: test_sigkill.sh SHARD SOURCE_DIR WORK_DIR
set -u
shard=$1
source_dir=$2
work=$3
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"
: "${OMP_NUM_THREADS:=2}"  # every run of the script with the same thread count
export OMP_NUM_THREADS
case_file="$work/spall.toml"
sed -e 's/^name = "spall-1d"$/name = "spall"\ncheckpoint_interval = 3.75e-7/' \
  -e 's/^interval = 2.5e-7$/interval = 1.25e-7/' -e 's/^spacing = 2.0e-5$/spacing = 6.0e-6/' \
  "$source_dir/samples/spall-1d/spall-1d.toml" >"$case_file"

# The uninterrupted run, its wall time (the kills fall within it) and its output steps.
start=$(date +%s.%N)
"$shard" run "$case_file" -o "$work/whole" -q >"$work/whole.out" 2>&1
check "the uninterrupted run exits 0" test $? -eq 0
wall=$(echo "$start $(date +%s.%N)" | awk '{print $2 - $1}')
steps=$("$shard" info "$work/whole/spall.h5" --quick | sed -n 's/^  output steps  \([0-9]*\),.*/\1/p')
echo "uninterrupted: $wall s, $steps output steps"
k=0
while [ "$k" -lt "$steps" ]; do
  "$shard" export "$work/whole/spall.h5" --step "$k" --csv "$work/whole-$k.csv" >/dev/null 2>&1
  k=$((k + 1))
done

# same_steps RESULT FROM TO: output steps FROM to TO - 1 of RESULT are the uninterrupted run's.
same_steps() {
  j=$2
  while [ "$j" -lt "$3" ]; do
    "$shard" export "$1" --step "$j" --csv "$work/step.csv" --overwrite >/dev/null 2>&1 || return 1
    cmp -s "$work/step.csv" "$work/whole-$j.csv" || return 1
    j=$((j + 1))
  done
}

seed=${SHARD_SIGKILL_SEED:-$$}
echo "random seed $seed (SHARD_SIGKILL_SEED=$seed repeats the kills)"
for kill in 1 2 3 4 5; do
  dir="$work/kill-$kill"
  # Wait for the first checkpoint, then a random part of the rest of the run (again with half
  # the pause, up to three times, when a loaded machine let the run finish first).
  pause=$(awk -v s="$seed" -v k="$kill" -v w="$wall" 'BEGIN { srand(s * 7 + k); print 0.7 * w * rand() }')
  tries=0
  killed=no
  while [ "$killed" = no ] && [ "$tries" -lt 3 ]; do
    rm -rf "$dir"
    "$shard" run "$case_file" -o "$dir" -q >"$dir.out" 2>&1 &
    pid=$!
    waited=0
    while [ ! -f "$dir/spall.checkpoint.h5" ] && [ "$waited" -lt 600 ] && kill -0 "$pid" 2>/dev/null; do
      sleep 0.05
      waited=$((waited + 1))
    done
    sleep "$pause"
    kill -KILL "$pid" 2>/dev/null && killed=yes
    wait "$pid" 2>/dev/null
    [ "$killed" = no ] && pause=$(awk -v p="$pause" 'BEGIN { print p / 2 }')
    tries=$((tries + 1))
  done
  check "kill $kill: the run was killed while running" test "$killed" = yes
  "$shard" info "$dir/spall.h5" >"$dir-info.out" 2>&1
  info=$?
  written=$(sed -n 's/^  output steps  \([0-9]*\),.*/\1/p' "$dir-info.out")
  echo "kill $kill after $pause s more: $written output steps in the result"
  check "kill $kill: shard info reads the killed result and checks it" test "$info" -eq 0
  check "kill $kill: shard export reads its last step" \
    "$shard" export "$dir/spall.h5" --csv "$dir-last.csv" >/dev/null 2>&1
  check "kill $kill: each of its $written complete output steps is the uninterrupted run's" \
    same_steps "$dir/spall.h5" 0 "${written:-0}"
  if [ $((kill % 2)) -eq 1 ]; then
    "$shard" run "$case_file" --restart "$dir/spall.h5" -q >"$dir-restart.out" 2>&1
  else
    "$shard" resume "$dir/spall.h5" -q >"$dir-restart.out" 2>&1
  fi
  check "kill $kill: the restart from the last checkpoint exits 0" test $? -eq 0
  # The steps before the kill's last one were checked above; the restart leaves them alone.
  from=$((${written:-1} - 1))
  check "kill $kill: the restarted result's steps $from to $((steps - 1)) are the uninterrupted run's" \
    same_steps "$dir/spall.h5" "$from" "$steps"
  check "kill $kill: and no more" test "$("$shard" info "$dir/spall.h5" --quick |
    sed -n 's/^  output steps  \([0-9]*\),.*/\1/p')" = "$steps"
  check "kill $kill: its sidecar is the uninterrupted run's" \
    cmp -s "$dir/spall.xdmf" "$work/whole/spall.xdmf"
done
finish_checks
