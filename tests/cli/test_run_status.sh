#!/bin/sh
# How `shard run` ends, through the command line (docs/cli.md, "Exit codes"): a guard's stop
# (exit 3, the diagnosis on stderr, the last state written, status "stopped by a guard: ..."),
# SIGINT and SIGTERM (exit 130 and 143 after the step under way, status "interrupted: ..."), and
# that `shard info` (status first) and `shard export` read every such file.
# Usage: test_run_status.sh SHARD WORK_DIR
set -u
shard=$1
work=$2
. "$(dirname "$0")/checks.sh"
rm -rf "$work" && mkdir -p "$work"

# A rubber block thrown at 1e7 m/s onto its mirror image (a symmetry plane): it conserves energy
# to about 2e-3, beyond a max_energy_error of 1e-4.
cat >"$work/rubber.toml" <<'TOML'
title = "Rubber block thrown at 1e7 m/s onto a symmetry plane"
[run]
dimension = 2
end_time = 3e-9
[[materials]]
name = "rubber"
preset = "rubber"
[[bodies]]
name = "block"
material = "rubber"
shape = { type = "box", min = [-0.005, 0.0005], max = [0.005, 0.0105] }
spacing = 0.001
velocity = [0.0, -1e7]
[[boundaries]]
type = "symmetry-plane"
point = [0.0, 0.0]
normal = [0.0, 1.0]
[output]
interval = 1e-9
name = "rubber-run"
TOML
sed -e 's/^end_time = 3e-9/end_time = 3e-9\nmax_energy_error = 1e-4/' "$work/rubber.toml" >"$work/rubber-energy.toml"
"$shard" run "$work/rubber-energy.toml" -o "$work/energy" -q >"$work/energy.out" 2>"$work/energy.err"
check "a run stopped by the energy guard exits 3" test $? -eq 3
check "the guard names its criterion, the step and the time" \
  grep -Eq "stopped by a guard: total energy error: at step [0-9]+, t = .* above 0.0001 \(run.max_energy_error\)" \
  "$work/energy.err"
check "it says where the last state is" grep -q "the last state is output step 1 of .*rubber-run.h5" "$work/energy.err"
"$shard" info "$work/energy/rubber-run.h5" >"$work/energy-info.out" 2>&1
check "shard info reads the stopped run's file" test $? -eq 0
check "shard info prints the status first" \
  sh -c "sed -n 2p '$work/energy-info.out' | grep -q '^  status        stopped by a guard: total energy error'"
"$shard" export "$work/energy/rubber-run.h5" --csv "$work/energy.csv" >/dev/null 2>&1
check "shard export reads the stopped run's last state" test $? -eq 0 -a -s "$work/energy.csv"

# Its step shrinks as it compresses: a step below half the first stops it, naming the particle
# that set the step.
sed -e 's/name = "rubber-run"/name = "rubber-sym"/' \
  -e 's/^end_time = 3e-9/end_time = 3e-9\nmin_time_step_fraction = 0.5/' \
  "$work/rubber.toml" >"$work/rubber-sym.toml"
"$shard" run "$work/rubber-sym.toml" -o "$work/sym" -q >"$work/sym.out" 2>"$work/sym.err"
check "a collapsing time step exits 3" test $? -eq 3
check "the diagnosis names the criterion, the particle, its body, material, position, fields and neighbours" \
  grep -Eq "time step collapsed: at step [0-9]+, .*below 0.5 \(run.min_time_step_fraction\).*particle id [0-9]+ \(index [0-9]+\) of body 'block', material 'rubber', at x = \(.*\) m: v = .* rho = .* e = .* p = .* [0-9]+ neighbours" \
  "$work/sym.err"
"$shard" info --quick "$work/sym/rubber-sym.h5" >"$work/sym-info.out" 2>&1
check "the status records the guard's reason" grep -q "status        stopped by a guard: time step collapsed" "$work/sym-info.out"

# A completed run: exit 0, status completed.
sed -e 's/^end_time = 3e-9/end_time = 2e-11/' -e 's/name = "rubber-sym"/name = "rubber-short"/' \
  -e 's/^interval = 1e-9/interval = 1e-11/' "$work/rubber-sym.toml" >"$work/rubber-short.toml"
"$shard" run "$work/rubber-short.toml" -o "$work/short" -q >/dev/null 2>"$work/short.err"
check "a completed run exits 0" test $? -eq 0
"$shard" info --quick "$work/short/rubber-short.h5" >"$work/short-info.out" 2>&1
check "its status is completed" grep -q "^  status        completed$" "$work/short-info.out"

# A gas square of 10 000 particles that runs for long: interrupted once its first output step is
# written (the file exists) and a second has passed.
cat >"$work/gas.toml" <<'TOML'
title = "A long gas run to interrupt"
[run]
dimension = 2
end_time = 100.0
max_energy_error = 0
[[materials]]
name = "gas"
eos = "ideal-gas"
gamma = 1.4
[[bodies]]
name = "square"
material = "gas"
shape = { type = "box", min = [0.0, 0.0], max = [1.0, 1.0] }
spacing = 0.01
density = 1.0
pressure = 1.0e5
[output]
interval = 1.0
name = "gas"
TOML
interrupt() {  # interrupt SIGNAL DIRECTORY: runs the gas square and sends SIGNAL; the exit code
  "$shard" run "$work/gas.toml" -o "$work/$2" -q >"$work/$2.out" 2>"$work/$2.err" &
  pid=$!
  tries=0
  while [ ! -s "$work/$2/gas.xdmf" ] && [ $tries -lt 600 ]; do sleep 0.1; tries=$((tries + 1)); done
  sleep 1
  kill -s "$1" $pid
  wait $pid
}
interrupt INT int
check "SIGINT stops the run with exit code 130" test $? -eq 130
check "it says so on stderr" grep -Eq "^shard: interrupted by SIGINT after step [0-9]+ at t = " "$work/int.err"
"$shard" info "$work/int/gas.h5" >"$work/int-info.out" 2>&1
check "shard info reads the interrupted run's file" test $? -eq 0
check "its status is interrupted" grep -q "^  status        interrupted: SIGINT$" "$work/int-info.out"
check "the last state is its last output step" \
  sh -c "grep -q 'the last state is output step 1 of' '$work/int.err'"
"$shard" export "$work/int/gas.h5" --csv "$work/int.csv" >/dev/null 2>&1
check "shard export reads it" test $? -eq 0 -a -s "$work/int.csv"
interrupt TERM term
check "SIGTERM stops the run with exit code 143" test $? -eq 143
check "its status is interrupted by SIGTERM" sh -c "'$shard' info --quick '$work/term/gas.h5' | grep -q 'status        interrupted: SIGTERM'"

finish_checks
