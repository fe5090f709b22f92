#!/usr/bin/env bash
# Study throughput: crossings per second at 1 and 2 threads and peak memory, for the seed plan
# (examples/seed_ensemble.ini: 6 damping levels x 50 roads x 2 vehicles = 600 crossings) and the
# damage example (examples/damage_study.ini: 4 levels x 3 speeds x 200 roads = 2 400 crossings,
# resampled noisy sensors, three indicators). Memory at two sizes of the damage plan shows what
# grows with the number of samples (the results kept). An optional second binary (an older
# build) is run on the seed plan in the same session as the baseline.
# Usage: benchmarks/study_throughput.sh [build/release/vbi] [out/benchmarks] [baseline-vbi]
set -euo pipefail
cd "$(dirname "$0")/.."
vbi=${1:-build/release/vbi}
out=${2:-out/benchmarks}
baseline=${3:-}
mkdir -p "$out"
report="$out/study_throughput.md"

# One run: prints "crossings/s of the crossing phase, total wall [s], peak RSS [MiB]".
measure() {
  local binary=$1 threads=$2
  shift 2
  /usr/bin/python3 - "$binary" "$threads" "$out/study_tmp" "$@" <<'PY'
import re, resource, subprocess, sys, time
binary, threads, folder, *args = sys.argv[1:]
start = time.monotonic()
r = subprocess.run([binary, "ensemble", *args, "--threads", threads, "--out", folder],
                   check=True, stderr=subprocess.PIPE, text=True)
wall = time.monotonic() - start
rate = re.search(r"\(([0-9.]+) samples/s\)", r.stderr.splitlines()[-1]).group(1)
rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
print(f"{float(rate):.0f} {wall:.2f} {rss:.1f}")
PY
}

# Best of 3 (a loaded machine only ever slows a run down): the highest rate, its wall and RSS.
best() {
  local line best_line="" best_rate=0
  for _ in 1 2 3; do
    line=$(measure "$@")
    local rate=${line%% *}
    if (( rate > best_rate )); then best_rate=$rate; best_line=$line; fi
  done
  echo "$best_line"
}

seed=(--config examples/seed_ensemble.ini)
damage=(--config examples/damage_study.ini)
{
  echo "Study throughput, $(date -u +%Y-%m-%d), $(nproc) cores ($(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1)), Release build, best of 3"
  echo
  echo "| plan | binary | threads | crossings/s (crossing phase) | total wall incl. summary [s] | peak RSS [MiB] |"
  echo "|---|---|---|---|---|---|"
  for t in 1 2; do
    read -r rate wall rss <<< "$(best "$vbi" "$t" "${seed[@]}")"
    echo "| seed, 600 crossings | this build | $t | $rate | $wall | $rss |"
    if [[ -n "$baseline" ]]; then
      read -r rate wall rss <<< "$(best "$baseline" "$t" "${seed[@]}")"
      echo "| seed, 600 crossings | baseline | $t | $rate | $wall | $rss |"
    fi
  done
  for t in 1 2; do
    read -r rate wall rss <<< "$(best "$vbi" "$t" "${damage[@]}")"
    echo "| damage, 2 400 crossings | this build | $t | $rate | $wall | $rss |"
  done
  echo
  echo "| damage plan size (2 threads) | peak RSS [MiB] |"
  echo "|---|---|"
  for r in 50 200 800; do
    read -r rate wall rss <<< "$(measure "$vbi" 2 "${damage[@]}" --study.replicates "$r")"
    echo "| $((12 * r)) crossings | $rss |"
  done
} | tee "$report"
rm -rf "$out/study_tmp"
