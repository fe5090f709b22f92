#!/usr/bin/env bash
# Ensemble throughput: crossings per second at 1 and 2 threads, parallel efficiency, and peak
# memory for two ensemble sizes (the memory per thread must not grow with the ensemble).
# Half car, ISO 8608 class A, 100 m approach, dt = 1 ms, six damping levels (issue: ensembles).
# Usage: benchmarks/ensemble_throughput.sh [build/release/vbi] [out/benchmarks]
set -euo pipefail
cd "$(dirname "$0")/.."
vbi=${1:-build/release/vbi}
out=${2:-out/benchmarks}
mkdir -p "$out"
plan=(--road.profile iso8608 --vehicle.start -100 --vehicle.model half_car --solver.integrator wilson)
report="$out/ensemble_throughput.md"

# Best of 3 wall times (a loaded machine only ever slows a run down).
best_rate() {
  local threads=$1 profiles=$2 best=0
  for _ in 1 2 3; do
    local start end rate
    start=$(date +%s.%N)
    "$vbi" ensemble "${plan[@]}" --ensemble.profiles "$profiles" --threads "$threads" --overwrite --out "$out/ens_tmp" 2>/dev/null
    end=$(date +%s.%N)
    rate=$(echo "6 * $profiles / ($end - $start)" | bc -l)
    best=$(echo "if ($rate > $best) $rate else $best" | bc -l)
  done
  printf '%.0f' "$best"
}

peak_rss_mib() {  # peak resident memory of one run [MiB]
  local threads=$1 profiles=$2
  /usr/bin/python3 - "$vbi" "$threads" "$profiles" "$out/ens_tmp" "${plan[@]}" <<'PY'
import resource, subprocess, sys
vbi, threads, profiles, folder, *plan = sys.argv[1:]
subprocess.run([vbi, "ensemble", *plan, "--ensemble.profiles", profiles, "--threads", threads, "--overwrite", "--out", folder],
               check=True, stderr=subprocess.DEVNULL)
print(f"{resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024:.1f}")
PY
}

# The machine's own scaling limit: two independent single-thread processes at once (their
# aggregate rate is what two perfectly independent threads could reach on these two vCPUs).
independent_pair_rate() {
  local profiles=$1 start end
  start=$(date +%s.%N)
  "$vbi" ensemble "${plan[@]}" --ensemble.profiles "$profiles" --threads 1 --out "$out/ens_a" 2>/dev/null &
  "$vbi" ensemble "${plan[@]}" --ensemble.profiles "$profiles" --threads 1 --out "$out/ens_b" 2>/dev/null
  wait
  end=$(date +%s.%N)
  rm -rf "$out/ens_a" "$out/ens_b"
  printf '%.0f' "$(echo "2 * 6 * $profiles / ($end - $start)" | bc -l)"
}

one=$(best_rate 1 200)
two=$(best_rate 2 200)
pair=$(independent_pair_rate 200)
efficiency=$(echo "100 * $two / (2 * $one)" | bc -l)
relative=$(echo "100 * $two / $pair" | bc -l)
rss_small=$(peak_rss_mib 2 50)
rss_large=$(peak_rss_mib 2 200)
rm -rf "$out/ens_tmp"
{
  echo "Ensemble throughput, $(date -u +%Y-%m-%d), $(nproc) cores ($(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1)), Release build"
  echo
  echo "| threads | crossings/s (best of 3, 1 200 crossings) |"
  echo "|---|---|"
  echo "| 1 | $one |"
  echo "| 2 | $two |"
  echo "| two independent 1-thread processes at once (aggregate) | $pair |"
  echo
  printf 'parallel efficiency at 2 threads: %.0f %% of twice the 1-thread rate; %.0f %% of two independent processes\n\n' "$efficiency" "$relative"
  echo "| ensemble size | peak RSS, 2 threads |"
  echo "|---|---|"
  echo "| 300 crossings | $rss_small MiB |"
  echo "| 1 200 crossings | $rss_large MiB |"
} | tee "$report"
