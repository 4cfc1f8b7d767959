#!/bin/sh
# The plugin on damaged results: a tiny run (the exploding-cylinder sample at 1 mm to 3 us),
# damaged three ways by corrupt_result (bytes flipped in the first step's masses, its densities
# four values short, its group header damaged); test_damaged_file.py loads each in pvpython, which
# must survive, and the reader's errors must name the dataset.
#   test_damaged_file.sh PVPYTHON PLUGIN SHARD CORRUPT_RESULT SOURCE_DIR WORK_DIR
set -u
pvpython=$1 plugin=$2 shard=$3 corrupt=$4 source=$5 work=$6
rm -rf "$work" && mkdir -p "$work"
sed -e 's/^spacing = 2.5e-4$/spacing = 1.0e-3/' -e 's/^end_time = 1.2e-5$/end_time = 3.0e-6/' \
  -e 's/^name = "exploding-cylinder"$/name = "tiny"/' \
  "$source/samples/exploding-cylinder/exploding-cylinder.toml" >"$work/tiny.toml"
"$shard" run "$work/tiny.toml" -o "$work/run" --quiet >/dev/null 2>&1 || exit 1
intact="$work/run/tiny.h5"
"$corrupt" "$intact" "$work/flipped-mass.h5" flip /steps/000000/mass || exit 1
"$corrupt" "$intact" "$work/short-density.h5" shorten /steps/000000/density 4 || exit 1
"$corrupt" "$intact" "$work/damaged-group.h5" header /steps/000000 || exit 1
"$pvpython" --force-offscreen-rendering "$source/tests/paraview-plugin/test_damaged_file.py" \
  "$plugin" "$intact" "$work/flipped-mass.h5" "$work/short-density.h5" "$work/damaged-group.h5" \
  >"$work/pvpython.out" 2>&1
status=$?
cat "$work/pvpython.out"
failures=0
expect() {  # expect TEXT: the output contains TEXT
  if grep -Fq "$1" "$work/pvpython.out"; then echo "ok    the reader reported: $1"; else
    echo "FAIL  the reader did not report: $1"; failures=$((failures + 1)); fi
}
[ "$status" -eq 0 ] || { echo "FAIL  pvpython exited with $status"; failures=$((failures + 1)); }
expect "survived"
expect "flipped-mass.h5: /steps/000000/mass: the Fletcher32 checksum does not match"
expect "short-density.h5: /steps/000000/density: 448 values, the step has 452 particles"
expect "damaged-group.h5: /steps/000000: the metadata checksum does not match"
test "$failures" -eq 0
