#!/bin/sh
# `shard run --dry-run` and the memory check of `shard run` and `shard fill` (docs/cli.md): the
# dry run prints the estimate and writes nothing; a case or a fill far beyond the machine's memory
# is refused at once, naming the figures, before anything is allocated (under a 4 GB address-space
# limit, so that an attempt to allocate fails instead of taking the machine's memory).
# Usage: test_dry_run.sh SHARD SOURCE_DIR WORK_DIR
set -u
shard=$1
source_dir=$2
work=$3
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work/cwd"
sod="$source_dir/samples/shock-tube/sod.toml"

# The dry run, from an empty directory: the default run directory would be runs/sod there.
(cd "$work/cwd" && "$shard" run --dry-run "$sod" >"$work/dry.out" 2>"$work/dry.err")
check "shard run --dry-run exits 0" test $? -eq 0
check "it prints the particles of each body and in all" \
  sh -c "grep -Eq '^  body left +400 particles \(exact' '$work/dry.out' &&
         grep -Eq '^  particles +800$' '$work/dry.out'"
check "it prints the neighbours per particle" grep -Eq "^  neighbours +[0-9.]+ per particle" "$work/dry.out"
check "it prints the memory, with the bytes a particle and the memory available" \
  grep -Eq "^  memory +[0-9.]+ kB \([0-9.]+ bytes a particle: fields 232, .*available" "$work/dry.out"
check "it prints the steps to the end time" grep -Eq "^  steps +[0-9]+ to t = 0.2 s" "$work/dry.out"
check "it prints the output steps and size" grep -Eq "^  output +11 output steps, [0-9.]+ MB" "$work/dry.out"
check "it prints a wall time timed on steps of the model" \
  grep -Eq "^  wall time +about [0-9:]+ on .* timed on [0-9]+ steps of the model" "$work/dry.out"
check "it writes nothing (no run directory, no result)" test -z "$(ls -A "$work/cwd")"
"$shard" run --dry-run "$sod" -o "$work/dry-run-dir" >/dev/null 2>&1
check "nor into the -o directory" test ! -e "$work/dry-run-dir"

# 1e12 particles: a cubic metre of steel at 0.1 mm.
cat >"$work/huge.toml" <<'CASE'
[run]
dimension = 3
end_time = 1e-5

[[materials]]
name = "steel"
eos = "linear"
strength = "elastic"
parameters = { density = 7850, linear.bulk_modulus = 160e9, elastic.shear_modulus = 80e9 }

[[bodies]]
name = "block"
material = "steel"
shape = { type = "box", min = [0, 0, 0], max = [1, 1, 1] }
spacing = 1e-4
CASE
(ulimit -v 4000000 && "$shard" run "$work/huge.toml" -o "$work/huge" >"$work/huge.out" 2>"$work/huge.err")
check "a 1e12-particle case is refused with exit code 1" test $? -eq 1
check "the refusal names the particles, the memory needed and the memory available" \
  grep -Eq "the case huge.toml needs about [0-9.e+]+ TB of memory for 1e\+12 particles \([0-9]+ bytes a particle\), more than the [0-9.]+ [kMGT]?B available" "$work/huge.err"
check "the refusal names the override" grep -q -- "--no-memory-check" "$work/huge.err"
check "nothing was written for it" test ! -e "$work/huge"
(ulimit -v 4000000 && "$shard" run --dry-run "$work/huge.toml" >"$work/huge-dry.out" 2>&1)
check "its dry run exits 0 and says shard run would refuse it" \
  grep -q "shard run would refuse it" "$work/huge-dry.out"
check "its dry run times a coarser copy" \
  grep -Eq "timed on [0-9]+ steps of a coarser copy at [0-9.]+ times the spacing" "$work/huge-dry.out"
(ulimit -v 4000000 && "$shard" run --no-memory-check "$work/huge.toml" -o "$work/huge" >/dev/null 2>"$work/override.err")
check "--no-memory-check skips the check (the fill then fails on its own)" \
  sh -c "! grep -q 'needs about' '$work/override.err'"

# A 1 m cube as an STL, filled at 10 um: 1e15 particles.
cat >"$work/cube.stl" <<'STL'
solid cube
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 1 1 0
endloop
endfacet
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 1 1 0
vertex 1 0 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 1
vertex 1 0 1
vertex 1 1 1
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 1
vertex 1 1 1
vertex 0 1 1
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 1 0 1
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 1 0 1
vertex 0 0 1
endloop
endfacet
facet normal 0 1 0
outer loop
vertex 0 1 0
vertex 0 1 1
vertex 1 1 1
endloop
endfacet
facet normal 0 1 0
outer loop
vertex 0 1 0
vertex 1 1 1
vertex 1 1 0
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 0 1
vertex 0 1 1
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 1 1
vertex 0 1 0
endloop
endfacet
facet normal 1 0 0
outer loop
vertex 1 0 0
vertex 1 1 0
vertex 1 1 1
endloop
endfacet
facet normal 1 0 0
outer loop
vertex 1 0 0
vertex 1 1 1
vertex 1 0 1
endloop
endfacet
endsolid cube
STL
(ulimit -v 4000000 && "$shard" fill "$work/cube.stl" --spacing 1e-5 -o "$work/cube.h5" >"$work/fill.out" 2>"$work/fill.err")
check "a 1e15-particle fill is refused with exit code 1" test $? -eq 1
check "the refusal names the particles, the memory needed and the memory available" \
  grep -Eq "the fill of cube.stl needs about [0-9.e+]+ TB of memory for 1e\+15 particles .*available" "$work/fill.err"
check "no particle set was written" test ! -e "$work/cube.h5"
"$shard" fill "$work/cube.stl" --spacing 0.1 -o "$work/cube.h5" >"$work/fill-ok.out" 2>&1
check "a fill that fits is made as before (1000 particles)" grep -Eq "^  particles +1000$" "$work/fill-ok.out"

finish_checks
