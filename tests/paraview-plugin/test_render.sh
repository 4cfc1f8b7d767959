#!/bin/sh
# Renders the exploding-cylinder wall's 16 heaviest fragments and the cracks between them with
# tools/render.py and the plugin (under xvfb-run), then checks the picture is not empty.
#   test_render.sh PVPYTHON XVFB_RUN PLUGIN RESULT SOURCE_DIR OUTPUT_PNG
set -eu
pvpython=$1 xvfb_run=$2 plugin=$3 result=$4 source=$5 png=$6
rm -f "$png"
# The X server can fail to come up (seen twice in CI: "bad X server connection. DISPLAY=:99",
# pvpython aborting before it renders anything), so up to three tries, each searching for a free
# display from a different start; the picture itself is checked below.
try=1
while :; do
  if "$xvfb_run" -n $((100 + ($$ + 37 * try) % 800)) -a -s "-screen 0 1280x1024x24" \
    "$pvpython" --force-offscreen-rendering \
    "$source/tools/render.py" "$result" --plugin "$plugin" --bodies wall --fragments 16 \
    --cracks boundaries --size 560 520 --output "$png" --title "exploding cylinder, wall"; then
    break
  fi
  if [ "$try" -ge 3 ] || [ -f "$png" ]; then
    echo "test_render.sh: render.py failed (try $try)" >&2
    exit 1
  fi
  echo "test_render.sh: render.py failed before drawing (try $try); trying another display" >&2
  try=$((try + 1))
done
"$pvpython" "$source/tests/paraview-plugin/check_image.py" "$png" 0.01 8
