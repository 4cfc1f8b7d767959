#!/bin/sh
# Runs a script in pvpython without a display. Exits 77 (the tests' SKIP_RETURN_CODE) when
# pvpython is not installed, so machines without ParaView skip the check instead of failing.
# Usage: run_pvpython.sh PVPYTHON SCRIPT [ARGS...]
pvpython="$1"
shift
if [ ! -x "$pvpython" ]; then
  echo "pvpython not found at $pvpython: skipping"
  exit 77
fi
exec "$pvpython" --force-offscreen-rendering "$@"
