#!/bin/sh
# The command line on damaged results (docs/results.md, "What the readers check") and the
# provenance of a result. A tiny run (the exploding-cylinder sample at 1 mm to 3 us: 452
# particles, four output steps with fragments) is damaged one way at a time (corrupt_result);
# `shard info`, `shard export` and `shard fragments` must each refuse it with exit code 1 (never
# 0, never a signal) and a message naming the file, the dataset and what is wrong.
# Usage: test_result_integrity.sh SHARD CORRUPT_RESULT SOURCE_DIR WORK_DIR
set -u
shard=$1
corrupt=$2
source_dir=$3
work=$4
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"
case_file="$work/tiny.toml"
sed -e 's/^spacing = 2.5e-4$/spacing = 1.0e-3/' -e 's/^end_time = 1.2e-5$/end_time = 3.0e-6/' \
  -e 's/^name = "exploding-cylinder"$/name = "tiny"/' \
  "$source_dir/samples/exploding-cylinder/exploding-cylinder.toml" >"$case_file"
"$shard" run "$case_file" -o "$work/run" --quiet >"$work/run.out" 2>"$work/run.err"
check "the tiny run exits 0" test $? -eq 0
intact="$work/run/tiny.h5"

# Provenance.
"$shard" --version >"$work/version.out" 2>&1
check "shard --version exits 0" test $? -eq 0
check "shard --version prints the version and the commit" \
  grep -Eq '^shard [0-9]+\.[0-9]+\.[0-9]+ \(commit [^ )]+\)$' "$work/version.out"
"$shard" info "$intact" >"$work/info.out" 2>&1
check "shard info on the intact result exits 0" test $? -eq 0
commit=$(sed -n 's/^shard .* (commit \(.*\))$/\1/p' "$work/version.out")
check "shard info gives the version and commit of the run" \
  grep -Fq "shard         $(sed -n 's/^shard \([^ ]*\) .*/\1/p' "$work/version.out"), commit $commit" "$work/info.out"
check "shard info gives the command line" \
  grep -Eq "^  command line  .*shard run .*tiny.toml -o .*/run --quiet$" "$work/info.out"
check "shard info gives the thread count" grep -Eq "^  threads       [1-9][0-9]*$" "$work/info.out"
check "shard info gives the start and end times (UTC, ISO 8601)" \
  sh -c "grep -Eq '^  started       [0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z$' '$work/info.out' &&
         grep -Eq '^  finished      [0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z$' '$work/info.out'"
check "shard info says every dataset was checked against its checksum" \
  grep -Eq "^  integrity     [0-9]+ datasets read and checked, all with Fletcher32 checksums$" "$work/info.out"
"$shard" info --case "$intact" >"$work/case.out" 2>&1
check "shard info --case prints the case file as it was run" cmp -s "$work/case.out" "$case_file"
"$shard" export "$intact" --csv "$work/intact.csv" >/dev/null 2>&1
check "shard export on the intact result exits 0" test $? -eq 0
"$shard" fragments "$intact" >"$work/fragments.out" 2>&1
check "shard fragments on the intact result exits 0" test $? -eq 0
"$shard" fragments "$intact" --body wall >"$work/fragments-wall.out" 2>&1
check "shard fragments --body takes a body's name" \
  grep -Eq "^  [0-9]+ of them of body 1 'wall', mass " "$work/fragments-wall.out"
"$shard" fragments "$intact" --body 1 >"$work/fragments-1.out" 2>&1
check "shard fragments --body takes the same body's index" \
  cmp -s "$work/fragments-wall.out" "$work/fragments-1.out"
"$shard" fragments "$intact" --body lid >/dev/null 2>"$work/fragments-lid.err"
check "shard fragments --body refuses an unknown body with exit code 1" test $? -eq 1
check "shard fragments --body lists the file's bodies when it refuses one" \
  grep -Fq "shard: error: --body lid: $intact has no such body (its bodies: 0 'charge', 1 'wall')" \
  "$work/fragments-lid.err"

# refused NAME DATASET TEXT FAULT...: a copy damaged by FAULT is refused by each command with
# exit code 1 and a message "shard: error: FILE: DATASET: ...TEXT...".
refused() {
  name=$1 dataset=$2 text=$3
  shift 3
  damaged="$work/$name.h5"
  "$corrupt" "$intact" "$damaged" "$@"
  check "$name: the fault is made" test $? -eq 0
  for command in info export fragments; do
    case $command in
      info) "$shard" info "$damaged" >"$work/$name.$command.out" 2>"$work/$name.$command.err" ;;
      export) "$shard" export "$damaged" --csv "$work/$name.csv" >"$work/$name.$command.out" \
        2>"$work/$name.$command.err" ;;
      fragments) "$shard" fragments "$damaged" >"$work/$name.$command.out" \
        2>"$work/$name.$command.err" ;;
    esac
    status=$?
    check "$name: shard $command exits 1 (got $status)" test $status -eq 1
    check "$name: shard $command names the file and $dataset and says '$text'" \
      grep -Fq "shard: error: $damaged: $dataset: " "$work/$name.$command.err"
    check "$name: shard $command says what is wrong" grep -Fq "$text" "$work/$name.$command.err"
    check "$name: shard $command prints nothing on stdout" test ! -s "$work/$name.$command.out"
  done
  check "$name: no CSV is written" test ! -e "$work/$name.csv"
}

refused flipped-mass /steps/000003/mass "the Fletcher32 checksum does not match" \
  flip /steps/000003/mass
refused flipped-fragments /steps/000003/fragments "the Fletcher32 checksum does not match" \
  flip /steps/000003/fragments
refused damaged-header /steps/000003/density "incorrect metadata checksum" \
  header /steps/000003/density
refused damaged-steps-group /steps/000000 "the metadata checksum does not match" \
  header /steps
refused unwritten-chunk /steps/000003/specific_internal_energy_rate \
  "the chunk at (0) is missing from the dataset's chunk index" \
  unwritten /steps/000003/specific_internal_energy_rate
refused truncated / "truncated file" truncate 0.6
refused short-density /steps/000003/density "448 values, the step has 452 particles" \
  shorten /steps/000003/density 4
refused body-out-of-range /steps/000003/body \
  "value 7 at particle index 12 is not a body index (the file names 2 bodies)" \
  set /steps/000003/body 12 7
refused nan-mass /steps/000003/mass \
  "value nan at particle index 5: masses must be finite and positive" \
  set /steps/000003/mass 5 nan
refused fragment-mass /steps/000003/fragments \
  "row 1, column mass: value -6.85e+143: fragment masses must be positive" \
  set /steps/000003/fragments 12 -6.85e143
refused missing-id /steps/000003/id "listed in the step's fields, but the step has no such dataset" \
  remove /steps/000003/id

# A file in the layout from before checksums is refused by every command before HDF5 reads it,
# saying where its case file is; the plugin does not claim it (tests/solver/io, docs/results.md).
legacy="$work/legacy.h5"
"$corrupt" "$intact" "$legacy" legacy
check "the copy without checksums is made" test $? -eq 0
for command in info export fragments; do
  if [ "$command" = export ]; then
    "$shard" export "$legacy" --csv "$work/legacy.csv" >"$work/legacy.out" 2>"$work/legacy.err"
  else
    "$shard" "$command" "$legacy" >"$work/legacy.out" 2>"$work/legacy.err"
  fi
  check "shard $command refuses the file without checksums (exit 1)" test $? -eq 1
  check "... saying why, at its superblock" grep -Fq \
    "$legacy: superblock: the file is in the HDF5 format without checksums" "$work/legacy.err"
  check "... and prints nothing on stdout" test ! -s "$work/legacy.out"
done
check "... and export writes no CSV" test ! -e "$work/legacy.csv"

finish_checks
