#!/usr/bin/env bash
# Style checks over the C++ files changed since the style baseline (the commit named in
# .style-baseline; files untouched since then are not held to it until they change):
#  - clang-format --dry-run -Werror with the repository's .clang-format;
#  - clang-tidy with the small check set of .clang-tidy, on the changed sources that the build
#    compiles (build/compile_commands.json), warnings as errors.
# Usage: scripts/check-style.sh [BUILD_DIR]   (default build)
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"
build="${1:-build}"

# The changed C++ files that still exist (in the work tree, so uncommitted changes count too).
baseline="$(tr -d '[:space:]' < .style-baseline)"
if ! git cat-file -e "${baseline}^{commit}" 2>/dev/null; then
  echo "check-style: the baseline commit ${baseline} is not in this clone's history" >&2
  exit 1
fi
mapfile -t files < <(git diff --name-only --diff-filter=d "$baseline" -- '*.cpp' '*.h' | sort -u)
mapfile -t untracked < <(git ls-files --others --exclude-standard -- '*.cpp' '*.h')
files+=("${untracked[@]}")
if [[ ${#files[@]} -eq 0 ]]; then
  echo "check-style: no C++ file changed since ${baseline:0:12}"
  exit 0
fi

# Formatting.
bad=()
for f in "${files[@]}"; do
  [[ -f "$f" ]] || continue
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "check-style: not formatted with .clang-format (run clang-format -i on them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi

# Static analysis of the changed sources the build compiles.
sources=()
for f in "${files[@]}"; do
  [[ "$f" == *.cpp && -f "$f" ]] || continue
  grep -q "\"file\": \"$top/$f\"" "$build/compile_commands.json" && sources+=("$f")
done
if [[ ${#sources[@]} -gt 0 ]]; then
  printf '%s\n' "${sources[@]}" | xargs -P "$(nproc 2>/dev/null || echo 2)" -n 4 \
    clang-tidy -p "$build" --quiet --warnings-as-errors='*' 2> >(grep -v "warnings generated" >&2)
fi
echo "check-style: ${#files[@]} changed files formatted, ${#sources[@]} sources clean under clang-tidy"
