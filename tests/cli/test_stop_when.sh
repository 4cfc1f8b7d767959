#!/bin/sh
# A run that its stop criterion ends ([run].stop_when, docs/solver.md "How a run ends"), through
# the command line: the 1D copper spall of samples/spall-1d at 0.1 mm, whose bonds break within a
# microsecond, ends a window after the last break and long before its end time, exit 0, status
# "completed", its last state the last output step; the summary, stderr and the progress stream's
# finish event say why; a restart from its checkpoint has nothing to do and says so; the same case
# with a slow flyer breaks no bond and runs to its end time, saying that the criterion was not met.
# Usage: test_stop_when.sh SHARD WORK_DIR
set -u
shard=$1
work=$2
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"

write_case() {  # write_case FILE FLYER_SPEED: the shared case with the flyer at that speed
  sed -e "s/^velocity = \\[100.0\\]$/velocity = [$2]/" "$(dirname "$0")/../support/spall-stop-when.toml" >"$1"
}

write_case "$work/spall.toml" 100.0
"$shard" run "$work/spall.toml" -o "$work/run" --quiet >"$work/run.out" 2>"$work/run.err"
check "a run its criterion ends exits 0" test $? -eq 0
check "stderr says how it ended" grep -q \
  "^shard: ended: no new broken bonds for 5e-07 s at t = .* bonds broken, the last at t = .*; criterion \[run\].stop_when)$" \
  "$work/run.err"
check "the summary says how it ended" grep -q "^  ended  *no new broken bonds for 5e-07 s at t = " \
  "$work/run.out"
end=$(sed -n 's/^  steps  *[0-9]* to t = \([^ ]*\) s$/\1/p' "$work/run.out")
check "it ended long before its end time ($end s)" awk -v t="$end" 'BEGIN { exit !(t > 0 && t < 1e-5) }'
check "the result's status is completed" sh -c "'$shard' info '$work/run/spall.h5' | grep -q 'completed'"
check "its last state is the last output step" sh -c \
  "'$shard' fragments '$work/run/spall.h5' --step last | head -1 | grep -q '(t = $end s)'"

"$shard" run "$work/spall.toml" -o "$work/json" --progress json >"$work/json.out" 2>"$work/json.err"
check "with --progress json it exits 0" test $? -eq 0
check "the finish event is completed and says how it ended" sh -c \
  "tail -1 '$work/json.out' | grep -q '\"event\":\"finish\",\"status\":\"completed\",\"exit_code\":0,.*\"end\":\"no new broken bonds for 5e-07 s at t = '"

"$shard" run "$work/spall.toml" --restart "$work/run/spall.h5" >"$work/restart.out" 2>"$work/restart.err"
check "a restart of the ended run exits 0" test $? -eq 0
check "it has nothing to do and says why" sh -c \
  "grep -q 'nothing to do' '$work/restart.out' && grep -q '^shard: ended: no new broken bonds for 5e-07 s at t = $end s' '$work/restart.out'"

write_case "$work/slow.toml" 5.0
"$shard" run "$work/slow.toml" -o "$work/slow" --quiet >"$work/slow.out" 2>"$work/slow.err"
check "a run whose bonds never break exits 0" test $? -eq 0
check "it runs to its end time" grep -q "^  steps  *[0-9]* to t = 2e-05 s$" "$work/slow.out"
check "and says that the criterion was not met" grep -q \
  "^shard: ended: end time reached; the criterion \[run\].stop_when was not met: no bond broke$" \
  "$work/slow.err"
finish_checks
