#!/bin/sh
# `shard fill --symmetry-plane` (docs/preprocessor.md, "Relaxed fill" and "shard fill"): a sphere
# STL relaxed on the plane x = 0 holds half the whole sphere's volume (the clipped volume: the
# mesh is symmetric about x = 0, so half of it to round-off; the summary prints 6 digits) and
# every particle lies on the kept side, more than a quarter spacing from the plane; on x = 0 and
# y = 0 a quarter. Bad values are refused naming the option, and nothing is written.
# Usage: test_fill_symmetry.sh SHARD WORK_DIR
set -u
shard=$1
work=$2
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"

# A UV sphere of radius 1 m: 16 meridians at multiples of 22.5 degrees (symmetric about x = 0
# and y = 0), 8 bands, the facets wound outwards.
awk 'BEGIN {
  R = 1; nlat = 8; nlon = 16; pi = atan2(0, -1)
  for (j = 1; j < nlat; ++j) for (k = 0; k < nlon; ++k) {
    t = pi * j / nlat; p = 2 * pi * k / nlon
    v[j, k] = sprintf("%.17g %.17g %.17g", R * sin(t) * cos(p), R * sin(t) * sin(p), R * cos(t))
  }
  north = "0 0 1"; south = "0 0 -1"
  print "solid sphere"
  for (k = 0; k < nlon; ++k) {
    k1 = (k + 1) % nlon
    facet(north, v[1, k], v[1, k1])
    facet(south, v[nlat - 1, k1], v[nlat - 1, k])
    for (j = 1; j < nlat - 1; ++j) {
      facet(v[j, k], v[j + 1, k], v[j + 1, k1])
      facet(v[j, k], v[j + 1, k1], v[j, k1])
    }
  }
  print "endsolid sphere"
}
function facet(a, b, c) {
  print " facet normal 0 0 0\n  outer loop\n   vertex " a "\n   vertex " b "\n   vertex " c \
        "\n  endloop\n endfacet"
}' >"$work/sphere.stl"

# The filled volume a summary prints.
filled_volume() {
  sed -n 's/^  filled volume *\([0-9.e+-]*\) m^3.*/\1/p' "$1"
}

"$shard" fill "$work/sphere.stl" --spacing 0.2 --method relaxed -o "$work/whole.h5" \
  >"$work/whole.out" 2>&1
check "the whole sphere is filled relaxed" test $? -eq 0
"$shard" fill "$work/sphere.stl" --spacing 0.2 --method relaxed --symmetry-plane 0,0,0,1,0,0 \
  -o "$work/half.h5" >"$work/half.out" 2>&1
check "the half on x = 0 is filled relaxed" test $? -eq 0
check "the summary names the plane" \
  grep -Eq "^  symmetry plane +point \(0 0 0\) m, normal \(1 0 0\): its modelled side only" \
  "$work/half.out"
check "the shape volume is the modelled side's" \
  grep -Eq "^  shape volume .*\(closed surface, the modelled side of the symmetry planes\)" "$work/half.out"
whole=$(filled_volume "$work/whole.out")
half=$(filled_volume "$work/half.out")
check "the half holds half the whole's volume ($half of $whole m^3)" \
  awk -v h="$half" -v w="$whole" 'BEGIN { e = h / (0.5 * w) - 1; exit !(w > 0 && e < 1e-5 && e > -1e-5) }'

"$shard" fill "$work/sphere.stl" --spacing 0.2 --method relaxed --symmetry-plane 0,0,0,1,0,0 \
  --symmetry-plane 0,0,0,0,1,0 -o "$work/quarter.h5" >"$work/quarter.out" 2>&1
check "the quarter on x = 0 and y = 0 is filled relaxed" test $? -eq 0
quarter=$(filled_volume "$work/quarter.out")
check "the quarter holds a quarter of the whole's volume ($quarter m^3)" \
  awk -v q="$quarter" -v w="$whole" 'BEGIN { e = q / (0.25 * w) - 1; exit !(w > 0 && e < 1e-5 && e > -1e-5) }'

# The half's particles, through a case that takes the set as a body (no planes: nothing is cut),
# exported at step 0: every x more than a quarter spacing (0.05 m) on the kept side.
{
  one_step_steel_case
  cat <<CASE
[[bodies]]
name = "half"
material = "steel"
shape = { type = "particles", path = "$work/half.h5" }
CASE
} >"$work/half.toml"
"$shard" run "$work/half.toml" -o "$work/half-run" -q >"$work/half-run.out" 2>&1
check "a case runs on the half's particle set" test $? -eq 0
"$shard" export "$(ls "$work"/half-run/*.h5)" --step 0 --csv "$work/half.csv" >/dev/null 2>&1
check "its particles are exported" test $? -eq 0
particles=$(sed -n 's/^  particles *\([0-9]*\)$/\1/p' "$work/half.out")
check "the export has the $particles particles the summary counts" \
  test "$(($(wc -l <"$work/half.csv") - 1))" -eq "$particles"
check "every particle lies more than a quarter spacing on the kept side of x = 0" \
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "x[m]") c = i; next }
           { n++; if (!($c > 0.05)) bad++ } END { exit !(c > 0 && n > 0 && bad == 0) }' "$work/half.csv"

# Refusals, each naming the option; no particle set is written.
refused() {  # refused WHAT MESSAGE ARGUMENTS...
  what=$1
  message=$2
  shift 2
  rm -f "$work/bad.h5"
  "$shard" fill "$work/sphere.stl" --spacing 0.2 -o "$work/bad.h5" "$@" >"$work/bad.out" 2>&1
  status=$?
  check "$what is refused" test "$status" -ne 0
  check "$what: the message names the option" grep -Fq -- "$message" "$work/bad.out"
  check "$what: nothing is written" test ! -e "$work/bad.h5"
}
refused "a zero normal" "--symmetry-plane '0,0,0,0,0,0': the normal is zero" \
  --method relaxed --symmetry-plane 0,0,0,0,0,0
refused "four numbers" "--symmetry-plane '0,0,1,0': expected 6 numbers" \
  --method relaxed --symmetry-plane 0,0,1,0
refused "a word" "--symmetry-plane 'x,0,0,1,0,0': 'x' is not a finite number" \
  --method relaxed --symmetry-plane x,0,0,1,0,0
refused "a plane beyond the sphere" "--symmetry-plane: the planes leave no part of sphere.stl" \
  --method relaxed --symmetry-plane 2,0,0,1,0,0
refused "planes that are not perpendicular" "--symmetry-plane: the planes '0,0,0,1,0,0' and '0,0,0,1,1,0' are not perpendicular" \
  --method relaxed --symmetry-plane 0,0,0,1,0,0 --symmetry-plane 0,0,0,1,1,0
refused "a plane for a lattice fill" "--symmetry-plane is for --method relaxed" \
  --method lattice --symmetry-plane 0,0,0,1,0,0

finish_checks
