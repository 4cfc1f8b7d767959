#!/bin/sh
# Final length and mushroom radius of a Taylor bar result, next to the expected values of
# case D1 (docs/validation.md) (default), D2, D4 or D5, with the error against the tolerance and PASS or
# FAIL (the script itself exits 0 whatever the verdict: it reports). Usage: measure.sh SHARD RESULT.h5
# SPACING [d1|d2|d4|d5] or, for an FE bar, measure.sh SHARD RESULT.h5 --fe-part NAME [d1|d2|d4|d5].
# The bar stands on the wall z = 0 along the z axis: its length is the highest particle centre
# plus half a spacing (the particle's extent), less any gap between the wall and the lowest
# particle's extent (a bar that springs back off the wall is measured from its own bottom), its
# mushroom radius the largest distance of a
# centre from the axis plus half a spacing (tests/verification/test_taylor_bar.cpp measures the
# same way). An FE part's nodes lie on the bar's surface: the highest node and the largest
# distance of a node from the axis, with no half spacing (tests/verification/test_taylor_bar_fe.cpp).
set -eu
shard=$1
result=$2
if [ "$3" = "--fe-part" ]; then
  part=$4
  spacing=0
  what=nodes
  case=${5:-d1}
else
  part=
  spacing=$3
  what=particles
  case=${4:-d1}
fi
case $case in d1 | d2 | d4 | d5) ;; *) echo "measure.sh: case must be d1, d2, d4 or d5, not '$case'" >&2; exit 2 ;; esac
csv=$(mktemp)
initial=$(mktemp)
trap 'rm -f "$csv" "$initial"' EXIT
if [ -n "$part" ]; then
  "$shard" export "$result" --step last --csv "$csv" --overwrite --fe-part "$part" >/dev/null
  "$shard" export "$result" --step 0 --csv "$initial" --overwrite --fe-part "$part" >/dev/null
else
  "$shard" export "$result" --step last --csv "$csv" --overwrite >/dev/null
  "$shard" export "$result" --step 0 --csv "$initial" --overwrite >/dev/null
fi
# The first file is the initial step (its lowest point: where the bar's first layer starts, on the
# wall's offset), the second the last step.
awk -F, -v s="$spacing" -v which="$case" -v what="$what" -v part="$part" '
  function described(count) {
    return what == "nodes" ? sprintf("%d nodes of FE part %s", count, part) : sprintf("%d particles, spacing %g mm", count, s * 1e3)
  }
  function verdict(error_percent, tolerance_percent) {
    return (error_percent <= tolerance_percent && error_percent >= -tolerance_percent) ? "PASS" : "FAIL"
  }
  FNR == 1 { for (k = 1; k <= NF; ++k) column[$k] = k; next }
  FILENAME == ARGV[1] { z = $column["z[m]"]; if (!started || z < bottom0) bottom0 = z; started = 1; next }
  {
    x = $column["x[m]"]; y = $column["y[m]"]; z = $column["z[m]"]
    r = sqrt(x * x + y * y)
    if (r > radius) radius = r
    if (n == 0 || z > top) top = z
    if (n == 0 || z < bottom) bottom = z
    zs[n] = z; rs[n] = r
    ++n
  }
  END {
    # The bar may have sprung back off the wall by the end (its elastic recoil): the length is
    # measured from its own bottom, the lowest particle centre less half a spacing, where that is
    # above the wall (FE nodes lie on the surface: no half spacing).
    lift = bottom - bottom0; if (lift < 0) lift = 0
    gap = bottom - s / 2; if (gap < 0) gap = 0
    length_mm = (top + s / 2 - gap) * 1e3; radius_mm = (radius + s / 2) * 1e3
    if (which == "d1") {
      e_length = 100 * (length_mm / 21.5 - 1); e_radius = 100 * (radius_mm / 7.1 - 1)
      printf "Taylor bar D1 (%s), docs/validation.md, case D1:\n", described(n)
      printf "  final length    %6.3f mm   reference 21.5 mm (21.4-21.7), tolerance 3 %%: error %+.1f %%  %s\n", length_mm, e_length, verdict(e_length, 3)
      printf "  mushroom radius %6.3f mm   reference 7.1 mm (7.0-7.2), tolerance 3 %%: error %+.1f %%  %s\n", radius_mm, e_radius, verdict(e_radius, 3)
      if (verdict(e_length, 3) == "FAIL" || verdict(e_radius, 3) == "FAIL") {
        printf "  The case that meets D1 within 3 %% for both figures is taylor-bar-quarter-tl.toml\n"
        printf "  (total-Lagrangian SPH with the bulk viscosity, 0.4 mm, 4212 particles): the main\n"
        printf "  job (scripts/bootstrap main) runs it; its figures are in samples/taylor-bar/README.md,\n"
        printf "  \"Results\".\n"
      }
    } else if (which == "d4" || which == "d5") {
      # The measured final length and impact-face diameter (docs/validation.md, cases D4 and D5);
      # accepted within 3 % and 5 % (the acceptance of issue 29 for published Taylor tests).
      if (which == "d4") { name = "D4, 4340 steel at 208 m/s"; L0 = 25.4; D0 = 7.62; Lm = 22.48; Dm = 11.10 }
      else { name = "D5, 6061-T6 aluminium at 200 m/s"; L0 = 32.1; D0 = 6.3; Lm = 28.99; Dm = 8.36 }
      e_length = 100 * (length_mm / Lm - 1); e_diameter = 100 * (2 * radius_mm / Dm - 1)
      printf "Taylor bar %s (%s), docs/validation.md, case %s (L0 = %g mm, D0 = %g mm):\n", name, described(n), toupper(which), L0, D0
      printf "  final length    %6.3f mm = %.3f L0   measured %.2f mm = %.3f L0, tolerance 3 %%: error %+.1f %%  %s\n", length_mm, length_mm / L0, Lm, Lm / L0, e_length, verdict(e_length, 3)
      printf "  impact-face diameter %6.3f mm = %.3f D0   measured %.2f mm = %.3f D0, tolerance 5 %%: error %+.1f %%  %s\n", 2 * radius_mm, 2 * radius_mm / D0, Dm, Dm / D0, e_diameter, verdict(e_diameter, 5)
    } else {
      printf "Taylor bar D2 (%s), docs/validation.md, case D2 (L0 = 25.4 mm, D0 = 7.62 mm):\n", described(n)
      ratio = length_mm / 25.4
      printf "  final length    %6.3f mm = %.3f L0   measured 0.638 L0 (%+.1f %%), JC 1983 computed 0.678 L0 (%+.1f %%), accepted 0.62-0.70 L0  %s\n", length_mm, ratio, 100 * (ratio / 0.638 - 1), 100 * (ratio / 0.678 - 1), (ratio >= 0.62 && ratio <= 0.70) ? "PASS" : "FAIL"
      printf "  impact-face diameter %6.3f mm = %.2f D0   measured 1.78 D0 (%+.1f %%), reported (no tolerance)\n", 2 * radius_mm, 2 * radius_mm / 7.62, 100 * (2 * radius_mm / 7.62 / 1.78 - 1)
    }
    # The same radius measure on the undeformed end (the top 2 mm): how far a lattice staircase
    # (its corner particles near the surface) or a ring fill reads above or below R0 there.
    for (k = 0; k < n; ++k) if (zs[k] > top - 0.002 && rs[k] > end_radius) end_radius = rs[k]
    printf "  the same measure on the undeformed top 2 mm: radius %.3f mm\n", (end_radius + s / 2) * 1e3
    if (lift > 0) printf "  the bar has sprung back %.3f mm off the wall by the end: the length is measured from its lowest layer\n", lift * 1e3
  }' "$initial" "$csv"
