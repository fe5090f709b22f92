#!/usr/bin/env bash
# The whole process of a study as a user waits for it: CPU time (user + system) a crossing of
# `vbi study --threads 1` for examples/damage_study.ini (2 400 crossings) and
# examples/seed_ensemble.ini (600), from process start to the last output written (the crossings,
# reading the stores back, the statistics, the files).
#
#   benchmarks/study_process_cpu.sh VBI [BASELINE_VBI ...]
#
# With BASELINE_VBIs (other builds, e.g. of older commits) all are measured in the same run,
# interleaved. Targets: <= 1.5 ms a crossing for the damage study, <= 1.0 ms for the
# seed plan. CTest runs it as `study_process_cpu` (label benchmark): it prints the figures and
# fails only at more than twice a target, a regression no load of the shared machine explains
# (the statistics' former 5.2 ms would fail); the figures themselves are recorded in
# benchmarks/README.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vbi=$1
shift
baselines=("$@")
work=$(mktemp -d /tmp/vbi-study-cpu.XXXXXX)
trap 'rm -rf "$work"' EXIT

measure() {  # binary config -> prints cpu_ms_per_crossing
  local out="$work/run"
  rm -rf "$out"
  /usr/bin/time -f "%U %S" -o "$work/time" "$1" study --config "$2" --threads 1 --out "$out" \
    >/dev/null 2>"$work/log"
  local user system n
  read -r user system < "$work/time"
  n=$(($(wc -l < "$out/samples.csv") - 1))
  awk -v u="$user" -v s="$system" -v n="$n" 'BEGIN { printf "%.3f", (u + s) * 1000 / n }'
}

status=0
for plan in damage_study:1.5 seed_ensemble:1.0; do
  name=${plan%%:*}
  target=${plan##*:}
  config="$root/examples/$name.ini"
  line="$name: $(measure "$vbi" "$config") ms CPU a crossing (target <= $target)"
  current=$(echo "$line" | awk '{print $2}')
  for baseline in "${baselines[@]}"; do
    line="$line; baseline $(measure "$baseline" "$config") ms"
  done
  echo "$line"
  if awk -v c="$current" -v t="$target" 'BEGIN { exit !(c > 2 * t) }'; then
    echo "study_process_cpu: $name takes more than twice its target" >&2
    status=1
  fi
done
exit $status
