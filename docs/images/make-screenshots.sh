#!/usr/bin/env bash
# Remakes the screenshots of docs/images from a build in build/ (under xvfb-run: a real X
# server, so that the editor and ergon-visual render as on a desktop).
#   docs/images/make-screenshots.sh [BUILD_DIR]
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$top/build}"
out="$top/docs/images"
xvfb=(xvfb-run -a -s "-screen 0 1700x1100x24")

# The editor on the robot, run: the diagram (fitted; its notes mark nothing, so a good run
# leaves no red outline), the variables of the run's build, the outputs, Fig. 3a.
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
# An imported URDF arm in the 3D window (docs/urdf.md's example, docs/images/demo_arm.urdf):
# imported, run coupled to ergon-visual, the snapshot at t = 2 s.
if [[ -x "$build/bin/ergon-visual" ]]; then
  arm="$(mktemp -d)"
  "$build/bin/ergon" import-urdf "$out/demo_arm.urdf" -o "$arm" --tip tool0 \
    --motion 'j1=0.8*sin(0.5*t)' --motion 'j2=0.4+0.3*sin(t)' --motion 'j3=0.6*sin(0.7*t)'
  ERGON_LIBRARY_PATH="$top/models/library" "${xvfb[@]}" "$build/bin/ergon" run \
    "$arm/demo_arm.bgm" --visual --offscreen --speed max --snapshot "$out/urdf-arm-3d.png" \
    --snapshot-at 2 --t-end 3 --out "$arm/run.csv" --quiet
  rm -rf "$arm"
fi
echo "written: $(ls "$out"/*.png | xargs -n1 basename | tr '\n' ' ')"
