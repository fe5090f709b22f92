#!/usr/bin/env bash
# A study past one workstation (benchmarks/README.md, "Studies across machines"): peak memory
# and output size against the number of samples, and crossings per second for 1 and 2 MPI
# ranks × 1 and 2 OpenMP threads. The seed plan: half car, ISO 8608 class A, 100 m approach,
# dt = 1 ms, the six damping levels of ensemble.damping_ratios (each sample one 6 025-step
# crossing).
# Usage:
#   benchmarks/study_scaling.sh memory N [build/release/vbi] [out/benchmarks]   # one size: N samples
#   benchmarks/study_scaling.sh throughput [build/release/vbi] [out/benchmarks] [baseline-vbi]
#   benchmarks/study_scaling.sh histories [build/release/vbi] [out/benchmarks] [baseline-vbi]
#     (CPU time of 240 crossings on 2 threads without and with ensemble.keep_histories, HDF5 and
#     CSV, and the baseline's, whose histories were a serial second run of every sample)
#     (a baseline binary, e.g. a build before the store, is run at 1 and 2 threads in the same
#     session: `vbi ensemble`, which both know)
# Appends one line per measurement to OUT/study_scaling.txt (the 10^6-sample size takes ~25 min
# on 2 cores and writes ~4 GB: run it alone, not in CI).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=$1
shift
if [[ $mode == memory ]]; then samples=$1; shift; fi
vbi=$(realpath "${1:-build/release/vbi}")
out=${2:-out/benchmarks}
mkdir -p "$out"
log="$out/study_scaling.txt"
# START=-5 (a 5 m approach instead of 100 m: 1 275 steps instead of 6 025, the same spectra, draws
# and indicators per sample, so the same memory and output per sample) makes the 10^6 size fit
# in an afternoon on a shared machine.
start_m=${START:--100}
plan=(--road.profile iso8608 --vehicle.start "$start_m" --vehicle.model half_car --solver.integrator wilson)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader OMPI_MCA_hwloc_base_binding_policy=none

# Peak RSS of the largest process (ru_maxrss of the children: the largest of them), wall time.
measure() {  # measure FOLDER COMMAND... -> "rss_mib wall_s"
  local folder=$1
  shift
  /usr/bin/python3 - "$@" <<'PY'
import resource, subprocess, sys, time
start = time.monotonic()
subprocess.run(sys.argv[1:], check=True, stderr=subprocess.DEVNULL)
wall = time.monotonic() - start
print(f"{resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024:.1f} {wall:.1f}")
PY
}

if [[ $mode == memory ]]; then
  profiles=$(( (samples + 5) / 6 ))
  folder="$out/study_$samples"
  rm -rf "$folder"
  read -r rss wall < <(measure "$folder" "$vbi" study "${plan[@]}" --ensemble.profiles "$profiles" \
    --threads 2 --out "$folder")
  n=$((6 * profiles))
  spectra=$(du -sb "$folder/spectra" | cut -f1)
  journal=$(du -cb "$folder"/journal*.jsonl | tail -1 | cut -f1)
  csv=$(du -b "$folder/samples.csv" | cut -f1)
  printf '%s memory start=%s samples=%d peak_rss_mib=%s wall_s=%s rate=%.0f spectra_bytes=%s journal_bytes=%s samples_csv_bytes=%s\n' \
    "$(date -u +%FT%TZ)" "$start_m" "$n" "$rss" "$wall" "$(echo "$n / $wall" | bc -l)" "$spectra" "$journal" "$csv" | tee -a "$log"
  rm -rf "$folder"
  exit 0
fi

if [[ $mode == histories ]]; then
  baseline=${3:-}
  cpu() {  # cpu VBI ARGS... -> "cpu_s histories_bytes": user + system CPU of the command
    local folder="$out/study_histories"
    rm -rf "$folder"
    local seconds
    seconds=$(/usr/bin/python3 - "$@" --out "$folder" <<'PY2'
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stderr=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(f"{r.ru_utime + r.ru_stime:.2f}")
PY2
)
    echo "$seconds $( (du -sb "$folder/histories" 2>/dev/null || echo 0) | cut -f1)"
    rm -rf "$folder"
  }
  run=(study "${plan[@]}" --ensemble.profiles 40 --threads 2)
  for config in "none" "hdf5" "csv" ${baseline:+"base_none" "base_csv"}; do
    bin=$vbi
    extra=()
    case $config in
      hdf5) extra=(--ensemble.keep_histories true) ;;
      csv) extra=(--ensemble.keep_histories true --ensemble.history_format csv) ;;
      base_none) bin=$baseline ;;
      base_csv) bin=$baseline; extra=(--ensemble.keep_histories true) ;;
    esac
    best=""
    for _ in 1 2 3; do
      read -r seconds bytes < <(cpu "$bin" "${run[@]}" "${extra[@]}")
      if [[ -z $best ]] || (( $(echo "$seconds < $best" | bc -l) )); then best=$seconds; fi
    done
    printf '%s histories config=%s crossings=240 cpu_s=%s histories_bytes=%s\n' \
      "$(date -u +%FT%TZ)" "$config" "$best" "${bytes:-0}" | tee -a "$log"
  done
  exit 0
fi

# Throughput: 1 200 crossings (200 roads × 6 levels), best of 3, for ranks × threads; the rate
# of the whole command (the summary and files included), wall clock.
baseline=${3:-}
configs=("1 1" "1 2" "2 1" "2 2")
[[ -n $baseline ]] && configs+=("base 1" "base 2")
for config in "${configs[@]}"; do
  read -r ranks threads <<<"$config"
  best=0
  for _ in 1 2 3; do
    folder="$out/study_rate"
    rm -rf "$folder"
    if [[ $ranks == base ]]; then
      cmd=("$baseline" ensemble "${plan[@]}" --ensemble.profiles 200 --threads "$threads" --out "$folder")
    elif [[ $ranks == 1 ]]; then
      cmd=("$vbi" study "${plan[@]}" --ensemble.profiles 200 --threads "$threads" --out "$folder")
    else
      cmd=(mpirun --oversubscribe -n "$ranks" "$vbi" study "${plan[@]}" --ensemble.profiles 200 \
           --threads "$threads" --out "$folder")
    fi
    start=$(date +%s.%N)
    "${cmd[@]}" 2>/dev/null
    end=$(date +%s.%N)
    rate=$(echo "1200 / ($end - $start)" | bc -l)
    best=$(echo "if ($rate > $best) $rate else $best" | bc -l)
  done
  rm -rf "$out/study_rate"
  printf '%s throughput ranks=%s threads=%s crossings_per_s=%.0f\n' "$(date -u +%FT%TZ)" \
    "$ranks" "$threads" "$best" | tee -a "$log"
done
