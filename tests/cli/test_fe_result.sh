#!/bin/sh
# An FE body in a result (docs/results.md, "FE parts"): `shard run` of a case with an FE bar and
# an SPH block warns that they do not interact, `shard info` names the FE part with its mesh and
# checks every dataset (the FE fields' checksums included), `shard export --fe-part` writes its
# nodes and elements as CSV, and stock ParaView reads the sidecar
# with the bar as Hexahedron cells beside the particles (skipped without pvpython).
# Usage: test_fe_result.sh SHARD SOURCE_DIR WORK_DIR PVPYTHON
set -eu
shard="$1"; source="$2"; work="$3"; pvpython="$4"
rm -rf "$work"; mkdir -p "$work"
cp "$source/tests/cli/fe_bar_case.toml" "$work/fe.toml"
cd "$work"
"$shard" run fe.toml --output out > run.log 2> run.err
grep -q "meets no SPH body" run.err || { echo "no FE-SPH warning"; cat run.err; exit 1; }
"$shard" info out/fe.h5 > info.txt
grep -q "FE part       bar: 459 nodes, 200 hexahedra" info.txt || { cat info.txt; exit 1; }
grep -q "all with Fletcher32 checksums" info.txt || { cat info.txt; exit 1; }
grep -q 'TopologyType="Hexahedron" NumberOfElements="200"' out/fe.xdmf || exit 1
# `shard export --fe-part`: a row per node (position, velocity, displacement first, units in the
# header), or per hexahedron with --elements (its nodes, then the element fields); an unknown part
# is refused naming the parts.
"$shard" export out/fe.h5 --fe-part bar --csv nodes.csv > /dev/null
head -1 nodes.csv | grep -q '^x\[m\],y\[m\],z\[m\],vx\[m/s\],vy\[m/s\],vz\[m/s\],ux\[m\],uy\[m\],uz\[m\],' ||
  { head -1 nodes.csv; exit 1; }
[ "$(wc -l < nodes.csv)" -eq 460 ] || { echo "nodes.csv: $(wc -l < nodes.csv) lines"; exit 1; }
"$shard" export out/fe.h5 --fe-part bar --elements --csv elements.csv > /dev/null
head -1 elements.csv | grep -q '^element,n0,n1,n2,n3,n4,n5,n6,n7,.*von_mises_stress\[Pa\]' ||
  { head -1 elements.csv; exit 1; }
[ "$(wc -l < elements.csv)" -eq 201 ] || { echo "elements.csv: $(wc -l < elements.csv)"; exit 1; }
if "$shard" export out/fe.h5 --fe-part rod --csv rod.csv 2> rod.err; then exit 1; fi
grep -q "has no FE part rod; it has: bar" rod.err || { cat rod.err; exit 1; }
[ ! -e rod.csv ] || { echo "rod.csv written"; exit 1; }
if [ -x "$pvpython" ]; then
  "$pvpython" --force-offscreen-rendering "$source/tests/cli/check_fe_xdmf.py" out/fe.xdmf 459 200
else
  echo "pvpython not found: the ParaView check is skipped"
fi
echo "FE result: ok"
