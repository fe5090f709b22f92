#!/usr/bin/env python3
"""Regression guard: measure the current figures and compare them with those recorded in
benchmarks/README.md ("Regression guard" table), printing current / recorded for each.

    benchmarks/regression_guard.py [BUILD_DIR]      # default build/release; ~1 min

Not a timed test: it never fails on a slow figure. It prints the ratios and flags those above
1.25 (instruction counts) or 1.5 (CPU times, which the shared machine moves by 10-40 %), so a
change that costs more than the noise shows up. Instruction counts need valgrind (callgrind);
without it those rows are skipped. Exit status 0 unless a measurement itself fails.
"""
import json
import os
import pathlib
import re
import resource
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
README = HERE / "README.md"
SEED_RUN = ["run", "--vehicle.model", "quarter_car", "--solver.integrator", "newmark"]
SEED_ENSEMBLE = ["ensemble", "--road.profile", "iso8608", "--vehicle.start", "-100",
                 "--vehicle.model", "half_car", "--solver.integrator", "wilson",
                 "--ensemble.profiles", "2", "--threads", "1", "--part", "1/1"]


def recorded_figures():
    """{name: (value, unit)} from the README rows `| guard.NAME | VALUE | UNIT | ... |`."""
    figures = {}
    for line in README.read_text(encoding="utf-8").splitlines():
        m = re.match(r"\|\s*`guard\.([a-z0-9_]+)`\s*\|\s*([0-9.eE+-]+)\s*\|\s*([^|]+)\|", line)
        if m:
            figures[m.group(1)] = (float(m.group(2)), m.group(3).strip())
    return figures


def instructions(command):
    """Instructions of one run of `command` (valgrind callgrind), or None without valgrind."""
    if shutil.which("valgrind") is None:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run(["valgrind", "--tool=callgrind",
                              f"--callgrind-out-file={tmp}/cg.out"] + command,
                             capture_output=True, text=True, check=True, cwd=tmp)
        m = re.search(r"Collected : (\d+)", out.stderr)
        return float(m.group(1))


def cpu_seconds(command, repeats):
    """Median CPU time (user + system, children) of `repeats` runs of `command`."""
    times = []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as tmp:
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run(command, capture_output=True, check=True, cwd=tmp)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
        times.append((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
    times.sort()
    return times[len(times) // 2]


def google_benchmark_cpu(binary, name_filter):
    """{benchmark name: CPU time [s]} from a Google Benchmark binary."""
    out = subprocess.run([str(binary), f"--benchmark_filter={name_filter}",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    result = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        result[b.get("run_name", b["name"])] = b["cpu_time"] * scale
    return result


def main():
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build/release").resolve()
    vbi = build / "vbi"
    recorded = recorded_figures()
    current = {}
    with tempfile.TemporaryDirectory() as tmp:
        run = [str(vbi)] + SEED_RUN + ["--out", f"{tmp}/out"]
        current["version_instructions"] = instructions([str(vbi), "--version"])
        shutil.rmtree(f"{tmp}/out", ignore_errors=True)
        current["seed_run_instructions"] = instructions(run)
        # The seed study's 12 crossings on one thread (the whole process: start, crossings, the
        # summary's power analysis).
        current["seed_ensemble_instructions"] = instructions(
            [str(vbi)] + SEED_ENSEMBLE + ["--out", f"{tmp}/ensemble"])
    current["version_cpu_ms"] = 1e3 * cpu_seconds([str(vbi), "--version"], 21)
    current["seed_run_cpu_ms"] = 1e3 * cpu_seconds(
        [str(vbi)] + SEED_RUN + ["--out", "out/run"], 11)
    crossing = google_benchmark_cpu(build / "crossing_benchmark", "seed_crossing_fast")
    current["seed_crossing_ms"] = 1e3 * next(iter(crossing.values()))
    modal = google_benchmark_cpu(build / "modal_benchmark",
                                 "lowest_10_modes/100$|single_span_10_modes/50000$")
    for name, seconds in modal.items():
        key = "modes_100_spans_s" if name.startswith("lowest") else "modes_single_span_1e5_s"
        current[key] = seconds

    # Peak memory of a 10⁶-DOF bridge's set-up and time steps (not noisy: deterministic to ~0.1 %),
    # and its step against the fused-loop estimate (40 steps: the first ones fault pages in).
    driver = subprocess.run([str(build / "large_bridge_driver"), "1000", "40"],
                            capture_output=True, text=True, check=True).stdout
    peak = re.search(r"peak RSS [0-9.]+ MiB = ([0-9.]+) B per DOF", driver)
    current["large_bridge_bytes_per_dof"] = float(peak.group(1)) if peak else None
    ratio = re.search(r"fused-loop estimate .*; ratio ([0-9.]+)", driver)
    current["large_bridge_step_ratio"] = float(ratio.group(1)) if ratio else None

    print(f"{'figure':32} {'recorded':>12} {'current':>12} {'ratio':>7}")
    for name, value in current.items():
        if value is None:
            print(f"{name:32} {'':>12} {'(no valgrind)':>12}")
            continue
        if name not in recorded:
            print(f"{name:32} {'(none)':>12} {value:12.4g}")
            continue
        ref, unit = recorded[name]
        ratio = value / ref
        limit = 1.25 if "instructions" in name else 1.1 if "bytes" in name else 1.5
        flag = "  <-- above the noise" if ratio > limit else ""
        print(f"{name:32} {ref:12.4g} {value:12.4g} {ratio:7.2f}{flag}   [{unit}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
