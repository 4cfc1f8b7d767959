#!/bin/sh
# Ensembles of flaw draws through the command line (docs/cli.md, "Ensembles"): `shard run --seeds`
# runs each draw as its own result, draw k is the run with the seed offset k, the draws differ,
# `shard fragments` over the draws reports the ensemble, and what must be refused is refused
# before any draw starts. The case: the expanding-ring sample at 0.5 mm to 20 us (about 400
# particles, a few seconds a draw; its stop criterion taken out, so that each draw ends at 20 us).
# Usage: test_ensemble.sh SHARD SOURCE_DIR WORK_DIR
set -u
shard=$1
source_dir=$2
work=$3
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"
case_file="$work/ring.toml"
sed -e 's/^spacing = 2.5e-4$/spacing = 5.0e-4/' -e 's/^end_time = 1.0e-4$/end_time = 2.0e-5/' \
  -e '/^stop_when = /d' \
  -e 's/^name = "expanding-ring"$/name = "ring"/' \
  "$source_dir/samples/expanding-ring/expanding-ring.toml" >"$case_file"

"$shard" run "$case_file" --seeds 3 --jobs 2 -o "$work/ensemble" >"$work/ensemble.out" \
  2>"$work/ensemble.err"
check "the ensemble of 3 draws exits 0" test $? -eq 0
check "each draw has its own result" \
  test -f "$work/ensemble/draw-000/ring.h5" -a -f "$work/ensemble/draw-001/ring.h5" \
  -a -f "$work/ensemble/draw-002/ring.h5"
check "each draw has its log" test -f "$work/ensemble/draw-002/run.log"
check "the driver says each draw completed" \
  test "$(grep -c '^shard: draw [0-2] (seed offset [0-2]) completed in ' "$work/ensemble.err")" -eq 3
check "the summary counts the completed draws" grep -q "^  draws  *3 of 3 completed$" \
  "$work/ensemble.out"
threads=$(sed -n 's/.* at a time, \([0-9]*\) thread(s) each.*/\1/p' "$work/ensemble.err")
check "the driver says how many threads each draw has" test -n "$threads"

# Draw k is the plain run with --seed-offset k (same thread count: bit-identical results).
for k in 0 1; do
  OMP_NUM_THREADS=$threads "$shard" run "$case_file" --seed-offset "$k" -o "$work/plain-$k" \
    --quiet >/dev/null 2>&1
  "$shard" export "$work/plain-$k/ring.h5" --csv "$work/plain-$k.csv" >/dev/null 2>&1
  "$shard" export "$work/ensemble/draw-00$k/ring.h5" --csv "$work/draw-$k.csv" >/dev/null 2>&1
  check "draw $k is the run with --seed-offset $k, field for field" \
    cmp -s "$work/plain-$k.csv" "$work/draw-$k.csv"
done
check "the draws differ (other flaws, another final state)" \
  sh -c "! cmp -s '$work/draw-0.csv' '$work/draw-1.csv'"
"$shard" run "$case_file" --seed-offset 0 -o "$work/plain-0b" --quiet >/dev/null 2>&1
"$shard" export "$work/plain-0b/ring.h5" --csv "$work/plain-0b.csv" >/dev/null 2>&1
"$shard" run "$case_file" -o "$work/plain-none" --quiet >/dev/null 2>&1
"$shard" export "$work/plain-none/ring.h5" --csv "$work/plain-none.csv" >/dev/null 2>&1
check "seed offset 0 is the case as written" cmp -s "$work/plain-0b.csv" "$work/plain-none.csv"

# The ensemble's fragment report.
"$shard" fragments "$work"/ensemble/draw-*/ring.h5 >"$work/fragments.out" 2>&1
check "shard fragments over the draws exits 0" test $? -eq 0
check "it reports an ensemble of 3 runs" grep -q "^fragments of an ensemble of 3 runs" \
  "$work/fragments.out"
check "it gives the fragment count's mean and spread" \
  grep -Eq "^  fragment count: mean [0-9.]+, standard deviation [0-9.e+-]+ \(standard error of the mean [0-9.e+-]+\), min [0-9]+, max [0-9]+$" \
  "$work/fragments.out"
check "it gives the pooled Mott fit with the jackknife over the runs" \
  grep -Eq "^  Mott fit N.* over the [0-9]+ fragments of 3 runs: m0 = .* \+- .* \(jackknife over the runs\), N0 = .* per run" \
  "$work/fragments.out"
# The count per run is each draw's own count.
for k in 0 1 2; do
  own=$("$shard" fragments "$work/ensemble/draw-00$k/ring.h5" | sed -n 's/^  \([0-9]*\) fragments, mass.*/\1/p')
  listed=$(awk -v k="$k" '$1 == k && NF == 5 { print $3 }' "$work/fragments.out")
  check "run $k's count in the ensemble is its own report's ($own)" test "$own" = "$listed"
done

# Refusals, before any draw starts.
stamp=$(ls -l --time-style=+%s.%N "$work/ensemble/draw-000/ring.h5")
"$shard" run "$case_file" --seeds 3 -o "$work/ensemble" >/dev/null 2>"$work/exists.err"
check "an ensemble whose results exist is refused (exit 1)" test $? -eq 1
check "the refusal names the result and --overwrite" \
  grep -Fq "$work/ensemble/draw-000/ring.h5 exists: give --overwrite" "$work/exists.err"
check "the refused ensemble left the results alone" \
  test "$stamp" = "$(ls -l --time-style=+%s.%N "$work/ensemble/draw-000/ring.h5")"
"$shard" run "$case_file" --seeds 1 -o "$work/one" >/dev/null 2>"$work/one.err"
check "an ensemble of one draw is refused" grep -q "at least 2 draws" "$work/one.err"
check "and starts nothing" test ! -e "$work/one"
"$shard" run "$source_dir/samples/shock-tube/sod.toml" --seeds 2 -o "$work/sod" >/dev/null \
  2>"$work/sod.err"
check "a case without a random draw is refused for --seeds (exit 1)" test $? -eq 1
check "the refusal says the case has no random draw" grep -q "has no random draw" "$work/sod.err"
check "and starts nothing" test ! -e "$work/sod"
"$shard" run "$source_dir/samples/shock-tube/sod.toml" --seed-offset 2 -o "$work/sod2" \
  >/dev/null 2>"$work/sod2.err"
check "--seed-offset on a case without a random draw is refused" \
  grep -q "\-\-seed-offset: .*has no random draw" "$work/sod2.err"
"$shard" run "$case_file" --jobs 2 -o "$work/jobs" >/dev/null 2>"$work/jobs.err"
check "--jobs without --seeds is refused (exit 2)" test $? -eq 2
finish_checks
