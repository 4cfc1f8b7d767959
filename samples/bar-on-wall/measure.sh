#!/bin/sh
# The rebound velocity and the end of contact of a bar-on-wall result, next to the elementary
# solution (README.md). Usage: measure.sh SHARD RESULT.h5 SPACING
# The rebound velocity is the bar's centre-of-mass velocity at the last output step (sum m v_y /
# sum m). The contact is taken to last while the lowest particle centre touches the wall, i.e.
# sits at half a spacing above y = 0: it ends between the last output step where it does and the
# next one (tests/verification/test_bar_on_wall.cpp measures the exact contact time, from the wall
# force at every step).
set -eu
shard=$1
result=$2
spacing=$3
csv=$(mktemp)
trap 'rm -f "$csv"' EXIT
info=$("$shard" info "$result")
steps=$(printf '%s\n' "$info" | awk '/^  output steps/ { sub(",", "", $3); print $3 }')
interval=$(printf '%s\n' "$info" | awk '/^  output every/ { print $3 }')
end=$(printf '%s\n' "$info" | awk '/^  output steps/ { print $9 }')
touching_until=0
left_by=""
k=0
while [ "$k" -lt "$steps" ]; do
  "$shard" export "$result" --step "$k" --csv "$csv" --overwrite >/dev/null
  lowest=$(awk -F, 'NR == 1 { for (j = 1; j <= NF; ++j) column[$j] = j; next }
    { y = $column["y[m]"]; if (NR == 2 || y < low) low = y } END { printf "%.17g", low }' "$csv")
  t=$(awk -v k="$k" -v n="$steps" -v dt="$interval" -v end="$end" \
    'BEGIN { printf "%.17g", k == n - 1 ? end : k * dt }')
  if awk -v y="$lowest" -v s="$spacing" 'BEGIN { exit !(y <= 0.5 * s * (1 + 1e-6)) }'; then
    touching_until=$t
  elif [ -z "$left_by" ]; then
    left_by=$t
  fi
  k=$((k + 1))
done
awk -F, -v s="$spacing" -v until="$touching_until" -v left="$left_by" '
  NR == 1 { for (j = 1; j <= NF; ++j) column[$j] = j; next }
  { m = $column["m[kg/m]"]; mass += m; momentum += m * $column["vy[m/s]"]; ++n }
  END {
    # The elementary solution: c = sqrt(E / ((1 - nu^2) rho)) for K = 160 GPa, G = 80 GPa,
    # rho = 7850 kg/m^3 (the case files), L = 0.1 m, V = 10 m/s.
    K = 160e9; G = 80e9; rho = 7850; L = 0.1; V = 10
    c = sqrt(4 * G * (K + G / 3) / (K + 4 * G / 3) / rho); contact = 2 * L / c
    v = momentum / mass
    printf "Bar on a rigid wall (%d particles, spacing %g mm), docs/validation.md, case E2:\n", n, s * 1e3
    printf "  rebound velocity %7.4f m/s   expected %g m/s (+-5 %%: %+.2f %%)\n", v, V, 100 * (v / V - 1)
    if (left == "")
      printf "  contact          not ended by the last output step\n"
    else
      printf "  contact ended    between %.2f and %.2f us   2 L / c = %.2f us (c = %.1f m/s)\n", until * 1e6, left * 1e6, contact * 1e6, c
  }' "$csv"
