# The checks of the CLI test scripts (sourced by test_cli.sh and test_result_integrity.sh):
# `check DESCRIPTION COMMAND...` counts a check and records a failure when the command fails;
# `finish_checks` prints the tally and fails when any check failed.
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
