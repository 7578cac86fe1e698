#!/usr/bin/env bash
# in-turn.sh: times whole commands as docs/performance.md quotes them. `bash scripts/in-turn.sh N 'A'` runs A N times
# (after one run not counted) and prints the wall and CPU (user + system) seconds' min, median and max;
# `bash scripts/in-turn.sh N 'A' 'B'` runs A and B in turn, A B A B …, and prints both and the medians of the pairs'
# ratios A/B, which survive a machine whose speed drifts between runs. Each command is one string run by bash, its
# output thrown away; the times are GNU time's (/usr/bin/time, Debian's `time` package).
set -euo pipefail
n=${1:?usage: in-turn.sh RUNS 'COMMAND_A' ['COMMAND_B']}
a=${2:?usage: in-turn.sh RUNS 'COMMAND_A' ['COMMAND_B']}
b=${3:-}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
# One run of a command: "wall cpu".
once() {
  /usr/bin/time -f '%e %U %S' -o "$out" bash -c "$1" > /dev/null 2>&1 || true
  awk '{ w = $1; c = $2 + $3 } END { print w, c }' "$out"
}
# min, median and max of column $1 of the lines read.
stats() { awk -v k="$1" '{ print $k }' | sort -g | awk '{ x[NR] = $1 } END { printf "min %.3f  median %.3f  max %.3f", x[1], x[int((NR + 1) / 2)], x[NR] }'; }
report() { printf '%s wall %s, cpu %s (%d runs)\n' "$1" "$(printf '%s\n' "${@:2}" | stats 1)" "$(printf '%s\n' "${@:2}" | stats 2)" $(($# - 1)); }
once "$a" > /dev/null
[ -n "$b" ] && once "$b" > /dev/null
ta=(); tb=(); ratios=()
for ((i = 0; i < n; i++)); do
  ta+=("$(once "$a")")
  if [ -n "$b" ]; then
    tb+=("$(once "$b")")
    ratios+=("$(echo "${ta[i]} ${tb[i]}" | awk '{ print $1 / $3, ($4 > 0 ? $2 / $4 : 0) }')")
  fi
done
report 'A:' "${ta[@]}"
if [ -n "$b" ]; then report 'B:' "${tb[@]}"; report 'A/B:' "${ratios[@]}"; fi
