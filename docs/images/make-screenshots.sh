#!/usr/bin/env bash
# Remakes the screenshots of docs/images from a build in build/ (under xvfb-run: a real X
# server, so that the editor and ergon-visual render as on a desktop).
#   docs/images/make-screenshots.sh [BUILD_DIR]
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$top/build}"
out="$top/docs/images"
xvfb=(xvfb-run -a -s "-screen 0 1700x1100x24")

# The editor on the robot, run: the diagram, the variables of the run's build, Fig. 3a.
"${xvfb[@]}" "$build/bin/ergon-editor" --screenshot "$out/robot-editor.png" \
  "$top/models/robot-rrp/robot.bgm"
# The editor on the mass-spring-damper: three outputs in three units, one y axis each.
"${xvfb[@]}" "$build/bin/ergon-editor" --screenshot "$out/mass-spring-damper-editor.png" \
  "$top/models/examples/mass-spring-damper.bgm"
# The 3D window at the end of the robot's motion (800x600, as the snapshots are checked).
if [[ -x "$build/bin/ergon-visual" ]]; then
  csv="$(mktemp --suffix=.csv)"
  "${xvfb[@]}" "$build/bin/ergon" run "$top/models/robot-rrp/robot.bgm" --visual --offscreen \
    --speed max --snapshot "$out/robot-3d.png" --snapshot-at 20 --out "$csv" --quiet
  rm -f "$csv"
fi
echo "written: $(ls "$out"/*.png | xargs -n1 basename | tr '\n' ' ')"
