#!/usr/bin/env bash
# Times two commands as whole processes, in alternating pairs (A, B, A, B, ...), and prints
# each run's wall time [s] and the medians; then each command's peak RSS, from one more run
# under /usr/bin/time -v. Output of the commands goes to /dev/null.
# Usage: tests/bench/time_process_pairs.sh RUNS 'COMMAND A' 'COMMAND B'
set -euo pipefail

if [[ $# -ne 3 || ! "$1" =~ ^[0-9]+$ || "$1" -lt 1 ]]; then
  echo "usage: $0 RUNS 'COMMAND A' 'COMMAND B'" >&2
  exit 2
fi
runs="$1"
commands=("$2" "$3")

# Wall time of one run [s], from the clock before and after; a failed run stops the script.
wall() {
  local start end
  start="$(date +%s.%N)"
  bash -c "exec $1" > /dev/null 2>&1 || { echo "failed: $1" >&2; exit 1; }
  end="$(date +%s.%N)"
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.6f\n", b - a }'
}

# Median of numbers on standard input.
median() {
  sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# The pairs.
echo "$(date -u +%FT%TZ) $(uptime)"
times_a=()
times_b=()
for ((r = 1; r <= runs; ++r)); do
  a="$(wall "${commands[0]}")"
  b="$(wall "${commands[1]}")"
  times_a+=("$a")
  times_b+=("$b")
  printf 'pair %2d: A %.4f s  B %.4f s\n' "$r" "$a" "$b"
done
median_a="$(printf '%s\n' "${times_a[@]}" | median)"
median_b="$(printf '%s\n' "${times_b[@]}" | median)"
printf 'A: %s\nB: %s\n' "${commands[0]}" "${commands[1]}"
printf 'median A %.4f s, median B %.4f s, A / B = %.2f (%d runs each)\n' \
  "$median_a" "$median_b" "$(awk -v a="$median_a" -v b="$median_b" 'BEGIN { print a / b }')" "$runs"

# Peak resident set size of each.
report="$(mktemp)"
for c in "${commands[@]}"; do
  /usr/bin/time -v -o "$report" bash -c "exec $c" > /dev/null 2>&1
  rss="$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$report")"
  printf 'peak RSS %s kB: %s\n' "$rss" "$c"
done
rm -f "$report"
echo "$(date -u +%FT%TZ) $(uptime)"
