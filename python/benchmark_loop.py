#!/usr/bin/python3
"""Time per crossing of `vbi.run` called in a Python loop (what a user's own Monte Carlo loop
pays: keys to text, the crossing, the arrays, run.json parsed into a dict).

Usage:
    PYTHONPATH=build/release/python /usr/bin/python3 python/benchmark_loop.py [N]

Cases (N crossings each after one warm-up, the median of five rounds of N/5):
  seed quarter car   the seed study's quarter car on its 15 m bridge (smooth road, 20 m/s,
                     Wilson theta = 1.420815, dt = 1 ms), from the default start (front axle at
                     the left support): 846 steps
  + PSD              the same with output.psd = axle1_acc (the periodogram, 4096 points)
  + 100 m approach   the seed study's own run (fig 2b): 100 m of approach integrated first
                     (vehicle only, 5 000 more steps), then the crossing and the PSD
Prints one line per case: ms per crossing, and crossings per second. Target (the issue): < 2 ms
per seed quarter-car crossing.
"""
import os
import statistics
import sys
import time

# This file sits beside the source package python/vbi, which has no compiled extension: drop its
# own folder from the path so that `import vbi` finds the built package on PYTHONPATH.
_here = os.path.dirname(os.path.abspath(__file__))
sys.path = [p for p in sys.path if os.path.abspath(p or os.curdir) != _here]
import vbi  # noqa: E402

SEED = {"vehicle.model": "quarter_car", "road.profile": "smooth", "vehicle.speed": 20,
        "solver.integrator": "wilson", "solver.theta": 1.420815, "solver.dt": 0.001}
CASES = [
    ("seed quarter car", SEED),
    ("+ PSD (axle1_acc)", {**SEED, "output.psd": "axle1_acc", "psd.n_fft": 4096,
                           "psd.max_frequency": 30}),
    ("+ 100 m approach (fig 2b run)", {**SEED, "vehicle.start": -100, "output.psd": "axle1_acc",
                                       "psd.n_fft": 4096, "psd.max_frequency": 30}),
]


def time_per_crossing(keys, n):
    vbi.run(keys)  # warm-up
    rounds = []
    per_round = max(1, n // 5)
    for _ in range(5):
        start = time.perf_counter()
        for zeta in range(per_round):
            vbi.run({**keys, "bridge.damping_ratio": 0.01 * (zeta % 6)})
        rounds.append((time.perf_counter() - start) / per_round)
    return statistics.median(rounds)


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 500
    steps = vbi.run(SEED)["metadata"]["n_steps"]
    print(f"vbi {vbi.__version__}: {n} crossings per case, Python {sys.version.split()[0]}")
    for name, keys in CASES:
        t = time_per_crossing(keys, n)
        print(f"{name:32s} {t * 1e3:7.3f} ms per crossing  ({1 / t:6.0f} crossings/s)")
    print(f"(seed quarter car: {steps} steps per crossing)")


if __name__ == "__main__":
    main()
