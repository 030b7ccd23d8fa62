#!/usr/bin/env bash
# Installs what is missing, builds into build/, then runs Ergon's main job.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$top/scripts/setup.sh"
cd "$top"
mkdir -p build/out
model=models/examples/mass-spring-damper.bgm
out=build/out/mass-spring-damper.csv
build/bin/ergon run "$model" --out "$out"
echo "run.sh: ran $model; results written to $out"
