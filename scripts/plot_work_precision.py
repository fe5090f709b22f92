#!/usr/bin/python3
"""Work-precision diagram of the time integrators from benchmarks/work_precision_driver's CSV.

Usage: scripts/plot_work_precision.py [CSV] [PNG]
  CSV  default out/benchmarks/work_precision.csv
  PNG  default: work_precision.png next to the CSV

Left: max relative error of the midspan deflection against Frýba's series (60 modes), which
includes the spatial error of the 20-element mesh. Right: the time-integration error alone
(against the same mesh integrated with an overkill step). Both against the median CPU time of
one crossing; one line per integrator and damping ratio; the Δt = 1 ms (the implicit fixed-step
schemes) and rtol = 1e-8 (IDA, the default) points are ringed.
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"wilson": "tab:blue", "newmark": "tab:orange", "ida": "tab:green",
           "generalized_alpha": "tab:red", "hht": "tab:purple", "bathe": "tab:brown",
           "central_difference": "tab:gray"}
LABELS = {"wilson": "Wilson-θ (θ = 1.420815)", "newmark": "Newmark (β = 1/4, γ = 1/2)",
          "ida": "IDA (BDF 1–5, atol = 1e-4 rtol)",
          "generalized_alpha": "generalized-α (ρ∞ = 0.8)", "hht": "HHT-α (α = −0.1)",
          "bathe": "Bathe (γ = 1/2)", "central_difference": "central difference (Δt ≤ 2/ω_max)"}
STYLES = {0.0: ("-", "o"), 0.03: ("--", "s")}


def read(path):
    series = defaultdict(list)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["integrator"], float(row["zeta"]))
            series[key].append(row)
    return series


def is_default(row):
    if row["integrator"] == "ida":
        return row["rtol"] and abs(float(row["rtol"]) - 1e-8) < 1e-20
    return abs(float(row["dt_s"]) - 1e-3) < 1e-12


def main():
    csv_path = Path(sys.argv[1] if len(sys.argv) > 1 else "out/benchmarks/work_precision.csv")
    png_path = Path(sys.argv[2]) if len(sys.argv) > 2 else csv_path.with_name("work_precision.png")
    series = read(csv_path)

    fig, axes = plt.subplots(1, 2, figsize=(12, 6), sharex=True)
    panels = [("error_rel", "max |w − w_Frýba| / max |w_Frýba| at midspan [-]",
               "against Frýba's series (time + 20-element mesh error)"),
              ("error_time_rel", "max |w − w_fine| / max |w_fine| at midspan [-]",
               "time-integration error alone (same mesh, overkill Δt)")]
    for ax, (column, ylabel, title) in zip(axes, panels):
        for (integrator, zeta), rows in sorted(series.items()):
            line, marker = STYLES.get(zeta, (":", "^"))
            cpu = [float(r["cpu_time_s"]) for r in rows]
            err = [float(r[column]) for r in rows]
            ax.loglog(cpu, err, line, marker=marker, markersize=4, color=COLOURS[integrator],
                      label=f"{LABELS[integrator]}, ζ = {zeta * 100:g} %")
            for r, c, e in zip(rows, cpu, err):
                if is_default(r):
                    ax.plot(c, e, marker="o", markersize=10, markerfacecolor="none",
                            markeredgecolor=COLOURS[integrator])
        ax.set_xlabel("CPU time of one crossing [s] (median of repeats)")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=7, frameon=False)
    fig.suptitle("Moving force 100 kN at 20 m/s, 15 m seed bridge (20 elements); "
                 "ringed: Δt = 1 ms / IDA rtol = 1e-8", fontsize=11)
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    fig.savefig(png_path, dpi=110)
    print(f"wrote {png_path}")


if __name__ == "__main__":
    main()
