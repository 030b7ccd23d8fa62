#!/usr/bin/env bash
# Installs what is missing, builds into build/, then runs Ergon's main job: the paper's RRP
# robot coupled to its 3D visual model, with the paper's Fig. 3a-c.
#  - with a display: the robot animates in ergon-visual's window while it runs, then the
#    editor opens on the robot model (Run with 3D view, plots Fig. 3a-c);
#  - without one: the same coupled run offscreen (under xvfb-run), a snapshot of the robot,
#    and the Fig. 3a-c plots as PNG files drawn offscreen by the editor's plotting code.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$top/scripts/setup.sh"
cd "$top"
mkdir -p build/out
model=models/robot-rrp/robot.bgm
out=build/out/robot-rrp.csv
snapshot=build/out/robot-t5.png

# The coupled run: joint values to ergon-visual, its tip back as pxv, pyv, pzv.
if [[ -n "${DISPLAY:-}" ]]; then
  build/bin/ergon run "$model" --visual --trail --out "$out"
  echo "run.sh: ran $model coupled to ergon-visual (its window stays open); results in $out"
else
  build/bin/ergon run "$model" --visual --offscreen --trail --snapshot "$snapshot" --snapshot-at 5 --out "$out"
  echo "run.sh: ran $model coupled to ergon-visual offscreen; results in $out, the robot at t = 5 s (with the path of its tip) in $snapshot"
fi

# Fig. 3a-c, drawn by the editor's plotting code.
if [[ -x build/bin/ergon-editor ]]; then
  figures=build/out/figures
  QT_QPA_PLATFORM=offscreen build/bin/ergon-editor --figures "$figures" "$model" --visual
  echo "run.sh: Fig. 3a-c of the paper written to $figures/fig3a.png, fig3b.png, fig3c.png"
  if [[ -n "${DISPLAY:-}" ]]; then
    echo "run.sh: opening the editor on $model"
    build/bin/ergon-editor "$model"
  fi
fi
