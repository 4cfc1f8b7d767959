#!/bin/sh
# The plugin's FE Parts output (test_fe_parts.py): `shard run` of tests/cli/fe_bar_case.toml (an FE
# bar beside an SPH block), a copy damaged by corrupt_result (a node index of the bar's hexahedra
# out of range), then the checks in pvpython; the reader's error on the damaged copy must name
# the dataset.
#   test_fe_parts.sh PVPYTHON PLUGIN SHARD CORRUPT_RESULT SOURCE_DIR WORK_DIR
set -u
pvpython=$1 plugin=$2 shard=$3 corrupt=$4 source=$5 work=$6
rm -rf "$work" && mkdir -p "$work"
"$shard" run "$source/tests/cli/fe_bar_case.toml" -o "$work/run" --quiet >/dev/null 2>&1 || exit 1
"$corrupt" "$work/run/fe.h5" "$work/bad-index.h5" set /fe_parts/bar/hexahedra 13 459 || exit 1
"$pvpython" --force-offscreen-rendering "$source/tests/paraview-plugin/test_fe_parts.py" \
  "$plugin" "$work/run/fe.h5" "$work/run/fe.xdmf" "$work/bad-index.h5" >"$work/pvpython.out" 2>&1
status=$?
cat "$work/pvpython.out"
failures=0
[ "$status" -eq 0 ] || { echo "FAIL  pvpython exited with $status"; failures=$((failures + 1)); }
message="bad-index.h5: /fe_parts/bar/hexahedra: node index 459 of hexahedron 1 is not in [0, 459)"
if grep -Fq "$message" "$work/pvpython.out"; then echo "ok    the reader reported: $message"; else
  echo "FAIL  the reader did not report: $message"; failures=$((failures + 1)); fi
test "$failures" -eq 0
