#!/bin/sh
# End-to-end test of the `shard` command line on the Sod sample: run, refusal to overwrite,
# info, export, and the messages for bad input. Usage: test_cli.sh SHARD SOURCE_DIR WORK_DIR
set -u
shard=$1
source_dir=$2
work=$3
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"
sod="$source_dir/samples/shock-tube/sod.toml"

"$shard" run "$sod" -o "$work/run" >"$work/run.out" 2>"$work/run.err"
check "shard run exits 0" test $? -eq 0
check "the summary names the result file" grep -q "result .*sod.h5" "$work/run.out"
check "the summary says what set the time step" \
  grep -Eq "time step set by +courant [0-9]+ \([0-9.]+ %\)" "$work/run.out"
check "progress shows step, time, dt and particle-steps/s" \
  grep -Eq "step +[0-9]+ +t = .* dt = .*particle-steps/s" "$work/run.err"
check "the HDF5 result and the XDMF sidecar exist" test -s "$work/run/sod.h5" -a -s "$work/run/sod.xdmf"

before=$(cksum <"$work/run/sod.h5")
"$shard" run "$sod" -o "$work/run" >"$work/again.out" 2>"$work/again.err"
check "a second run into the same directory is refused" test $? -ne 0
check "the refusal names the existing file" grep -q "sod.h5 exists" "$work/again.err"
check "the existing result is untouched" test "$(cksum <"$work/run/sod.h5")" = "$before"

"$shard" info "$work/run/sod.h5" >"$work/info.out" 2>&1
check "shard info exits 0" test $? -eq 0
check "shard info lists density with its unit" grep -Eq "density +scalar +\[kg/m\^3\]" "$work/info.out"
check "shard info reports the particle count" grep -Eq "particles +800" "$work/info.out"
check "shard info reports the energy drift" grep -q "total energy" "$work/info.out"

"$shard" export "$work/run/sod.h5" --step last --csv "$work/last.csv" >/dev/null 2>&1
check "shard export exits 0" test $? -eq 0
check "the CSV header starts with x, vx, m, rho, p, e" \
  sh -c "head -1 '$work/last.csv' | grep -q '^x\[m\],vx\[m/s\],m\[kg/m^2\],rho\[kg/m^3\],p\[Pa\],e\[J/kg\]'"
check "the CSV has a header and one row per particle" test "$(wc -l <"$work/last.csv")" -eq 801
"$shard" export "$work/run/sod.h5" --step 99 --csv "$work/bad.csv" >/dev/null 2>"$work/step.err"
check "an output step out of range is refused" test $? -ne 0
check "the refusal gives the valid range" grep -q "0..10" "$work/step.err"

sed 's/^cfl = 0.3$/cfll = 0.3/' "$sod" >"$work/typo.toml"
"$shard" run "$work/typo.toml" -o "$work/typo" >/dev/null 2>"$work/typo.err"
check "a case with an unknown key exits 2" test $? -eq 2
check "the message names file, line and key, and suggests the known key" \
  grep -q "typo.toml:[0-9]*:[0-9]*: run.cfll: unknown key; did you mean 'cfl'?" "$work/typo.err"
check "nothing was written for the bad case" test ! -e "$work/typo"

"$shard" materials >"$work/materials.out" 2>&1
check "shard materials exits 0" test $? -eq 0
check "shard materials lists the presets with their models" \
  grep -Eq "^ofhc-copper +mie-gruneisen +johnson-cook +8960" "$work/materials.out"
check "shard materials lists the Tillotson and JWL presets" \
  grep -Eq "^aluminium-tillotson +tillotson +hydrodynamic +2700" "$work/materials.out"
check "shard materials lists TNT with the JWL EOS" \
  grep -Eq "^tnt +jwl +hydrodynamic +1630" "$work/materials.out"
check "shard materials lists the failure models' parameters with units" \
  grep -Eq "^    weibull_k += required +\[1/m\^3\] +> 0$" "$work/materials.out"
check "shard materials lists the reference strain rate Johnson-Cook failure takes from the strength" \
  grep -Eq "^    reference_strain_rate += johnson_cook.reference_strain_rate +\[1/s\] +> 0 +required without it$" \
  "$work/materials.out"
check "shard materials lists pair damage's keys with the choice they apply with" \
  grep -Eq "^    failure_time += required +\[s\] +> 0 +with evolution = linear-time$" "$work/materials.out"
check "shard materials lists a seed as an integer" \
  grep -Eq "^    seed += 1 +\[1\] +integer >= 0$" "$work/materials.out"
"$shard" materials tnt >"$work/tnt.out" 2>&1
check "shard materials NAME gives the JWL detonation energy per unit volume" \
  grep -Eq "jwl.E0 += 7e\+09 +\[J/m\^3\]" "$work/tnt.out"
"$shard" materials rubber >"$work/rubber.out" 2>&1
check "shard materials NAME lists parameters with units" \
  grep -Eq "elastic.shear_modulus += 1.61296e\+08 +\[Pa\]" "$work/rubber.out"
"$shard" materials rubbr >"$work/rubbr.out" 2>&1
check "an unknown preset exits non-zero" test $? -ne 0
check "an unknown preset is named with the nearest one" grep -q "did you mean 'rubber'" "$work/rubbr.out"

plate="$source_dir/samples/plate-impact-2d/plate-impact-2d.toml"
"$shard" run "$plate" -o "$work/plate" >"$work/plate.out" 2>"$work/plate.err"
check "the contact sample runs" test $? -eq 0
check "shard run prints the contact's resolved stiffness" \
  grep -Eq "contact left / right: stiffness K = 1.42[0-9]*e\+10 Pa \(rule" "$work/plate.err"
"$shard" info "$work/plate/plate-impact-2d.h5" >"$work/plate-info.out" 2>&1
check "shard info lists the contact fields" grep -Eq "contact_pressure +scalar +\[Pa\]" "$work/plate-info.out"
check "shard info reports the force between the bodies" \
  grep -Eq "contact\(left,right\) +\(.*\), largest \|F\| [0-9.]+e\+08" "$work/plate-info.out"

# A relaxed fill (docs/preprocessor.md, "Relaxed fill"): shard run prints what its relaxation
# measured before the run, as shard fill does.
{
  one_step_steel_case
  cat <<'CASE'
[[bodies]]
name = "ball"
material = "steel"
shape = { type = "sphere", centre = [0, 0, 0], radius = 0.004, fill = "relaxed" }
spacing = 0.001
CASE
} >"$work/relaxed.toml"
"$shard" run "$work/relaxed.toml" -o "$work/relaxed" -q >"$work/relaxed.out" 2>"$work/relaxed.err"
check "a relaxed sphere runs" test $? -eq 0
check "shard run prints its relaxation: iterations, residuals, surface and volume errors" \
  grep -Eq "^shard: body ball: relaxed fill, [0-9]+ iterations \(residual [0-9.e+-]+ -> [0-9.e+-]+\), outer layer's surface error RMS [0-9.e+-]+ -> [0-9.e+-]+ spacings \(max [0-9.e+-]+ -> [0-9.e+-]+\), kernel volume error [0-9.e+-]+ before scaling to the shape's volume" \
  "$work/relaxed.err"

finish_checks
