# The checks of the CLI test scripts (sourced by test_cli.sh and test_result_integrity.sh):
# `check DESCRIPTION COMMAND...` counts a check and records a failure when the command fails;
# `finish_checks` prints the tally and fails when any check failed; `one_step_steel_case` prints
# the head of a 3D case of one step with an elastic steel named "steel" (its bodies follow).
failures=0
checks=0
check() {  # check DESCRIPTION COMMAND...: the command must succeed
  description=$1
  shift
  checks=$((checks + 1))
  if "$@"; then echo "ok: $description"; else echo "FAILED: $description"; failures=$((failures + 1)); fi
}
finish_checks() {
  echo "$((checks - failures)) of $checks checks passed"
  test "$failures" -eq 0
}
one_step_steel_case() {
  cat <<'CASE'
[run]
dimension = 3
end_time = 1e-6
max_steps = 1
[[materials]]
name = "steel"
eos = "linear"
strength = "elastic"
parameters = { density = 7850, linear.bulk_modulus = 1.6e11, elastic.shear_modulus = 8e10 }
CASE
}
