#!/usr/bin/env bash
# Vehicle–bridge crossing benchmarks: the Google Benchmark time loops (fast vs naive, 40 to 10^5
# DOFs) and the whole-process time of one `vbi run` quarter-car crossing, with the machine, the
# build type and a baseline (`vbi --version`: process start-up alone) measured in the same run.
#
# Usage: benchmarks/run_crossing_benchmarks.sh [OUTPUT_FOLDER]   (default out/benchmarks)
#   BUILD=build/release (default) selects the build tree; RUNS=30 the whole-process repeats.
# Writes OUTPUT_FOLDER/{crossing_machine.txt, crossing_benchmark.json, crossing_process.json,
# crossing_summary.md}. Takes a few minutes (the naive solve at 10^5 DOFs is most of it).
set -euo pipefail

cd "$(dirname "$0")/.."
build=${BUILD:-build/release}
out=${1:-out/benchmarks}
runs=${RUNS:-30}
mkdir -p "$out"

if [[ ! -x "$build/crossing_benchmark" || ! -x "$build/vbi" ]]; then
  cmake --build "$build" --target crossing_benchmark vbi -j2
fi

build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt")
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (dirty tree)')"
  echo "nproc: $(nproc)"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p')"
  echo "memory: $(free -g | awk '/^Mem:/ {print $2 " GiB"}')"
  echo "os: $(. /etc/os-release && echo "$PRETTY_NAME")"
  echo "compiler: $(c++ --version | head -1)"
  echo "build type: $build_type"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/crossing_machine.txt"
cat "$out/crossing_machine.txt"

# 1. The time loops.
"$build/crossing_benchmark" --benchmark_out="$out/crossing_benchmark.json" \
  --benchmark_out_format=json

# 2. Whole process: `vbi run` (parse, build the bridge and its modes, factorise, 750 steps, write
# history.csv and run.json) against `vbi --version` (start-up and dynamic linking only).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run_cmd="$build/vbi run --vehicle.model quarter_car --solver.integrator newmark --out $tmp/run"
version_cmd="$build/vbi --version"
if command -v hyperfine > /dev/null; then
  hyperfine --warmup 3 --runs "$runs" --export-json "$out/crossing_process.json" \
    -n "vbi run quarter_car newmark" "$run_cmd" -n "vbi --version (baseline)" "$version_cmd"
else
  # Fallback: a shell loop, wall time per run in seconds, same JSON shape as hyperfine's.
  measure() {
    local name=$1 cmd=$2 times=() i t0 t1
    for i in 1 2 3; do $cmd > /dev/null 2>&1; done
    for ((i = 0; i < runs; i++)); do
      t0=$(date +%s%N); $cmd > /dev/null 2>&1; t1=$(date +%s%N)
      times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.9f", (b - a) / 1e9}')")
    done
    printf '{"command": "%s", "times": [%s]}' "$name" "$(IFS=,; echo "${times[*]}")"
  }
  printf '{"results": [%s, %s]}\n' "$(measure "vbi run quarter_car newmark" "$run_cmd")" \
    "$(measure "vbi --version (baseline)" "$version_cmd")" > "$out/crossing_process.json"
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/crossing_machine.txt"

# 3. Summary table (per-step CPU time, naive/fast ratio, cost per DOF; process medians).
/usr/bin/python3 - "$out" << 'EOF'
import json, statistics, sys
from pathlib import Path

out = Path(sys.argv[1])
bench = json.loads((out / "crossing_benchmark.json").read_text())
median = {b["run_name"].split("/repeats:")[0]: b for b in bench["benchmarks"]
          if b.get("aggregate_name") == "median"}

def t(s):
    return f"{s*1e6:.2f} µs" if s < 1e-4 else (f"{s*1e3:.3g} ms" if s < 1 else f"{s:.3g} s")

lines = ["# Crossing benchmarks", "", (out / "crossing_machine.txt").read_text().strip(), "",
         "## Time loop (Google Benchmark, median of 5 repetitions, CPU time)", "",
         "| case | DOFs | steps | fast: per step | naive: per step | naive / fast | fast per step per DOF |",
         "|---|---|---|---|---|---|---|"]
f = median["seed_crossing_fast"]; n = median["seed_crossing_naive"]
lines.append(f"| seed crossing | {int(f['dofs'])} | {int(f['steps'])} | {f['s_per_step']*1e6:.2f} µs "
             f"({f['cpu_time']:.3g} {f['time_unit']} a crossing) | {n['s_per_step']*1e6:.1f} µs "
             f"({n['cpu_time']:.3g} {n['time_unit']}) | {n['s_per_step']/f['s_per_step']:.1f} | "
             f"{f['s_per_step']/f['dofs']*1e9:.1f} ns |")
windows = sorted({int(b["dofs"]) for k, b in median.items() if k.startswith("window_fast/")})
for d in windows:
    f = median[f"window_fast/dofs:{d}"]; n = median[f"window_naive/dofs:{d}"]
    lines.append(f"| first {int(f['steps'])} steps | {d} | {int(f['steps'])} | {t(f['s_per_step'])} | "
                 f"{t(n['s_per_step'])} | {n['s_per_step']/f['s_per_step']:.1f} | "
                 f"{f['s_per_step']/d*1e9:.1f} ns |")
big = [d for d in windows if d >= 1000]
if len(big) >= 2:
    import math
    lo, hi = big[0], big[-1]
    def slope(kind):
        a = median[f"window_{kind}/dofs:{lo}"]["s_per_step"]
        b = median[f"window_{kind}/dofs:{hi}"]["s_per_step"]
        return math.log(b / a) / math.log(hi / lo)
    lines += ["", f"Growth of the per-step time from {lo} to {hi} DOFs, d log t / d log n: "
              f"fast {slope('fast'):.2f}, naive {slope('naive'):.2f} (1 = linear)."]
lines += ["", "## Whole process (wall time)", "", "| command | median | mean ± sd | runs |", "|---|---|---|---|"]
for r in json.loads((out / "crossing_process.json").read_text())["results"]:
    ts = r["times"]
    lines.append(f"| `{r['command']}` | {statistics.median(ts)*1e3:.1f} ms | "
                 f"{statistics.mean(ts)*1e3:.1f} ± {statistics.stdev(ts)*1e3:.1f} ms | {len(ts)} |")
text = "\n".join(lines) + "\n"
(out / "crossing_summary.md").write_text(text)
print(text)
EOF
