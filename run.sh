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
