#!/bin/sh
# Renders the exploding-cylinder wall's 16 heaviest fragments and the cracks between them with
# tools/render.py and the plugin (under xvfb-run), then checks the picture is not empty.
#   test_render.sh PVPYTHON XVFB_RUN PLUGIN RESULT SOURCE_DIR OUTPUT_PNG
set -eu
pvpython=$1 xvfb_run=$2 plugin=$3 result=$4 source=$5 png=$6
rm -f "$png"
"$xvfb_run" -a -s "-screen 0 1280x1024x24" "$pvpython" --force-offscreen-rendering \
  "$source/tools/render.py" "$result" --plugin "$plugin" --bodies wall --fragments 16 \
  --cracks boundaries --size 560 520 --output "$png" --title "exploding cylinder, wall"
"$pvpython" "$source/tests/paraview-plugin/check_image.py" "$png" 0.01 8
