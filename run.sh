#!/usr/bin/env bash
# Installs what is missing, builds into build/, then runs Ergon's main job.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$top/scripts/setup.sh"
cd "$top"
mkdir -p build/out
model=models/robot-rrp/robot.bgm
out=build/out/robot-rrp.csv
build/bin/ergon run "$model" --out "$out"
echo "run.sh: ran $model; results written to $out"

# The robot's 3D view: an offscreen snapshot (under a virtual display when there is none).
snapshot=build/out/robot-home.png
view=(build/bin/ergon-visual models/robot-rrp/robot.visual --mesh-root . --offscreen --snapshot "$snapshot")
if [[ -x build/bin/ergon-visual ]]; then
  if [[ -n "${DISPLAY:-}" ]]; then
    "${view[@]}" && echo "run.sh: 3D view of the robot written to $snapshot"
  elif command -v xvfb-run >/dev/null 2>&1; then
    xvfb-run -a -s "-screen 0 1280x1024x24" "${view[@]}" && echo "run.sh: 3D view of the robot written to $snapshot"
  fi
fi
