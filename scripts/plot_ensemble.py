#!/usr/bin/python3
"""Plots of a `vbi ensemble` folder: band-power distributions per damping level, AUC against the
damping change, and the PSD spread over the roads. Writes band_power.png, auc.png, psd_<signal>.png
into the folder and prints a Markdown table of the detectability summary.

Usage: scripts/plot_ensemble.py out/paper/ensemble
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

folder = sys.argv[1] if len(sys.argv) > 1 else "out/ensemble"
summary = json.load(open(os.path.join(folder, "summary.json")))
rows = list(csv.DictReader(open(os.path.join(folder, "samples.csv"))))

# Band power per (vehicle, signal, level), over roads.
series = {}
for r in rows:
    if r["status"] != "ok":
        continue
    for key, value in r.items():
        if key.endswith("_band_power") and value:
            signal = key[: -len("_band_power")]
            series.setdefault((r["vehicle"], signal), {}).setdefault(float(r["damping_ratio"]), []).append(float(value))

panels = sorted(series)
fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 4), squeeze=False)
for ax, (vehicle, signal) in zip(axes[0], panels):
    levels = sorted(series[(vehicle, signal)])
    ax.boxplot([series[(vehicle, signal)][z] for z in levels], labels=[f"{100 * z:.0f}" for z in levels])
    ax.set_yscale("log")
    ax.set_xlabel("bridge damping ratio [%]")
    ax.set_ylabel("band power f1 ± 1 Hz [(m/s²)²]")
    ax.set_title(f"{vehicle}: {signal}", fontsize=10)
    ax.grid(True, alpha=0.3)
plt.tight_layout()
plt.savefig(os.path.join(folder, "band_power.png"), dpi=110)
plt.close()

plt.figure(figsize=(6, 4))
table = ["| group | signal | " + " | ".join(f"AUC Δζ={100 * (l['damping_ratio']):.0f} %" for l in
                                           summary["groups"][0]["signals"][next(iter(summary["groups"][0]["signals"]))]["levels"][1:])
         + " | paired fraction (max Δζ) | smallest detectable Δζ |"]
table.append("|---|---|" + "---|" * (len(table[0].split("|")) - 4))
for group in summary["groups"]:
    for signal, data in group["signals"].items():
        levels = data["levels"][1:]
        dz = [100 * (l["damping_ratio"] - data["levels"][0]["damping_ratio"]) for l in levels]
        auc = [l["auc"] if l["auc"] is not None else math.nan for l in levels]
        plt.plot(dz, auc, "o-", label=f"{group['group']}: {signal}")
        smallest = data["smallest_detectable_change"]
        table.append(f"| {group['group']} | {signal} | " + " | ".join(f"{a:.3f}" for a in auc) +
                     f" | {levels[-1]['paired_fraction']:.2f} | " +
                     ("none" if smallest is None else f"{100 * smallest:.0f} %") + " |")
plt.axhline(0.9, color="k", ls="--", lw=0.8, label="AUC = 0.9")
plt.axhline(0.5, color="0.5", ls=":", lw=0.8)
plt.ylim(0.3, 1.02)
plt.xlabel("damping change from the reference level [% of critical]")
plt.ylabel("AUC across roads [-]")
plt.title("Detectability of a damping change (band power at f1)", fontsize=10)
plt.legend(fontsize=7)
plt.grid(True, alpha=0.3)
plt.tight_layout()
plt.savefig(os.path.join(folder, "auc.png"), dpi=110)
plt.close()

for name in sorted(os.listdir(folder)):
    if not (name.startswith("psd_") and name.endswith(".csv")):
        continue
    data = list(csv.DictReader(open(os.path.join(folder, name))))
    f = [float(d["frequency_hz"]) for d in data]
    prefixes = sorted({k[: -len("_mean")] for k in data[0] if k.endswith("_mean")})
    groups = sorted({p.split("_zeta_")[0] for p in prefixes})
    fig, axes = plt.subplots(1, len(groups), figsize=(5 * len(groups), 4), squeeze=False)
    for ax, g in zip(axes[0], groups):
        mine = sorted((p for p in prefixes if p.startswith(g + "_zeta_")), key=lambda p: float(p.split("_zeta_")[1]))
        for p in (mine[0], mine[-1]):
            mean = [float(d[p + "_mean"]) for d in data]
            lo = [float(d[p + "_p05"]) for d in data]
            hi = [float(d[p + "_p95"]) for d in data]
            line, = ax.semilogy(f, mean, label=f"ζ = {100 * float(p.split('_zeta_')[1]):.0f} %: mean")
            ax.fill_between(f, lo, hi, color=line.get_color(), alpha=0.2, label="5–95 %")
        f1 = summary["f1_hz"]
        ax.axvspan(f1 - 1, f1 + 1, color="0.9", zorder=0)
        ax.set_xlim(0, 30)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("PSD [(m/s²)²/Hz]")
        ax.set_title(f"{g}: {name[4:-4]}", fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(True, alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(folder, name[:-4] + ".png"), dpi=110)
    plt.close()

print("\n".join(table))
