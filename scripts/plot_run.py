#!/usr/bin/python3
"""Plot the outputs of one `vbi run` folder.

Usage
-----
    /usr/bin/python3 scripts/plot_run.py FOLDER [--out DIR]

FOLDER holds what `vbi run` writes: history.csv and run.json, and psd.csv when the run had
`--output.psd`. The figures go to DIR (default FOLDER), each as PNG (dpi 150) and PDF:

histories.{png,pdf}
    The time histories, one panel per kind, sharing the time axis: bridge accelerations, bridge
    displacements, vehicle accelerations, body pitch acceleration, vehicle displacements (with the
    road profile under each axle), contact forces -- the panels the run has. Units from the
    column names: *_acc m/s^2 (*_pitch_acc rad/s^2), *_disp and road* m, contact*_force N. The
    times the front axle enters and leaves the bridge (x_front = 0 and L) are marked and the time
    between shaded.
spectra.{png,pdf}
    psd.csv on a log axis, one panel per unit, with the bridge's f1 from run.json (dashed) and the
    band-power band (shaded). The title states the grid's frequency resolution 1/(n_fft dt) and
    the record's own resolution 1/T (T: the signal's window, while the axle concerned, or the
    vehicle, is on the bridge), which is the coarser one: the zero padding interpolates, it does
    not resolve.

Only Debian's python3 with matplotlib and numpy is needed. The files written are listed on stderr.
"""

import argparse
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 150
PANEL_HEIGHT_IN = 2.2
WIDTH_IN = 10.0
AXLE_COLUMN = re.compile(r"^(axle|contact|road)(\d+)")


def read_columns(path):
    """{column: numpy array} in the file's column order (empty fields as NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        sys.exit(f"plot_run: {path} has no data rows")
    header = rows[0]
    data = np.array([[float(x) if x != "" else np.nan for x in row] for row in rows[1:]])
    return {name: data[:, j] for j, name in enumerate(header)}


def unit_of(name):
    """The unit of a history.csv / psd.csv column, from its name."""
    if name == "t":
        return "s"
    if name.endswith("_pitch_acc"):
        return "rad/s²"
    if name.endswith("_acc") or name == "axle_difference":
        return "m/s²"
    if name.endswith("_disp") or name.startswith("road") or name == "x_front":
        return "m"
    if name.startswith("contact") and name.endswith("_force"):
        return "N"
    return ""


def bridge_length(manifest):
    spans = manifest["config"]["bridge.spans"]
    return sum(float(s) for s in spans.split(","))


def front_axle_times(history, length):
    """The times the front axle enters (x_front = 0) and leaves (x_front = L) the bridge; None where
    the history does not reach it."""
    t, x = history["t"], history["x_front"]
    times = []
    for target in (0.0, length):
        if x[0] <= target <= x[-1]:
            times.append(float(np.interp(target, x, t)))
        else:
            times.append(None)
    return times


def history_panels(history):
    """(title, unit, [columns]) for every kind of column the run has, in reading order."""
    names = [n for n in history if n not in ("t", "x_front")]
    groups = [
        ("bridge acceleration", [n for n in names if n.startswith("bridge_") and n.endswith("_acc")]),
        ("bridge displacement", [n for n in names if n.startswith("bridge_") and n.endswith("_disp")]),
        ("vehicle acceleration",
         [n for n in names if not n.startswith("bridge_") and n.endswith("_acc")
          and not n.endswith("_pitch_acc")]),
        ("body pitch acceleration", [n for n in names if n.endswith("_pitch_acc")]),
        ("vehicle displacement and road",
         [n for n in names if not n.startswith("bridge_")
          and (n.endswith("_disp") or n.startswith("road"))]),
        ("contact force (compression positive)",
         [n for n in names if n.startswith("contact") and n.endswith("_force")]),
    ]
    return [(title, unit_of(cols[0]), cols) for title, cols in groups if cols]


def mark_bridge(ax, enter, leave, label=False):
    if enter is not None:
        ax.axvline(enter, color="k", ls="--", lw=0.8,
                   label="front axle enters / leaves" if label else None)
    if leave is not None:
        ax.axvline(leave, color="k", ls="--", lw=0.8)
    if enter is not None and leave is not None:
        ax.axvspan(enter, leave, color="0.93", zorder=0)


def plot_histories(history, manifest, out_dir):
    length = bridge_length(manifest)
    enter, leave = front_axle_times(history, length)
    panels = history_panels(history)
    fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                             figsize=(WIDTH_IN, PANEL_HEIGHT_IN * len(panels) + 0.8))
    t = history["t"]
    for k, (ax, (title, unit, columns)) in enumerate(zip(axes[:, 0], panels)):
        for name in columns:
            style = {"ls": ":"} if name.startswith("road") else {}
            ax.plot(t, history[name], lw=0.9, label=name, **style)
        mark_bridge(ax, enter, leave, label=k == 0)
        ax.set_ylabel(f"[{unit}]")
        ax.set_title(title, fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left", ncol=4)
    axes[-1, 0].set_xlabel("time [s]")
    cfg = manifest["config"]
    when = []
    if enter is not None:
        when.append(f"enters at {enter:.4g} s")
    if leave is not None:
        when.append(f"leaves at {leave:.4g} s")
    fig.suptitle(f"{cfg['vehicle.model']} at {cfg['vehicle.speed']} m/s on a {length:g} m bridge "
                 f"(ζ = {cfg['bridge.damping_ratio']}, road {cfg['road.profile']}); front axle "
                 + ", ".join(when), fontsize=10)
    fig.tight_layout()
    return save(fig, out_dir, "histories")


def record_length(signal, manifest, length):
    """The signal's window T [s] (analysis/signal_catalogue: an axle's own signals and the axle
    difference while the (front) axle is on the bridge; the others from the front axle's entry to
    the last axle's exit); None when it cannot be told from run.json."""
    cfg = manifest["config"]
    speed = float(cfg["vehicle.speed"])
    if AXLE_COLUMN.match(signal) or signal == "axle_difference":
        return length / speed
    n_axles = max(1, len(manifest.get("static_axle_loads_n", [])))
    if n_axles == 1:
        return length / speed
    if cfg["solver.end"] == "exit":  # the run ends when the last axle leaves
        return manifest["end_time_s"] + float(cfg["vehicle.start"]) / speed
    return None


def plot_spectra(psd, manifest, out_dir):
    cfg = manifest["config"]
    length = bridge_length(manifest)
    n_fft, dt = int(cfg["psd.n_fft"]), float(cfg["solver.dt"])
    df = 1.0 / (n_fft * dt)
    f = psd["frequency_hz"]
    signals = [n for n in psd if n != "frequency_hz"]
    units = []
    for s in signals:
        if unit_of(s) not in units:
            units.append(unit_of(s))
    fig, axes = plt.subplots(len(units), 1, sharex=True, squeeze=False,
                             figsize=(WIDTH_IN, 3.2 * len(units) + 1.0))
    f1 = manifest["bridge"]["frequencies_hz"][0]
    band = manifest.get("psd_band_power")
    windows = {}
    for ax, unit in zip(axes[:, 0], units):
        for s in signals:
            if unit_of(s) != unit:
                continue
            T = record_length(s, manifest, length)
            windows.setdefault(None if T is None else round(T, 6), []).append(s)
            positive = np.where(psd[s] > 0, psd[s], np.nan)  # log axis
            ax.semilogy(f, positive, lw=1.0, label=s)
        ax.axvline(f1, color="k", ls="--", lw=0.9, label=f"f1 = {f1:.4g} Hz")
        if band:
            ax.axvspan(band["f_low_hz"], band["f_high_hz"], color="0.9", zorder=0,
                       label="band power band")
        squared = f"({unit})²" if "/" in unit else f"{unit}²"
        ax.set_ylabel(f"PSD [{squared}/Hz]" if unit else "PSD [1/Hz]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("frequency [Hz]")
    axes[-1, 0].set_xlim(0, f[-1])
    lines = [f"PSD ({cfg['psd.window']} window, n_fft = {n_fft}, Δt = {dt:g} s): grid resolution "
             f"1/(n_fft Δt) = {df:.3g} Hz; f1 = {f1:.4g} Hz"]
    for T, names in windows.items():
        lines.append(f"record 1/T = {1.0 / T:.3g} Hz (T = {T:.4g} s): {', '.join(names)}" if T else
                     f"record T unknown (solver.end is not exit): {', '.join(names)}")
    fig.suptitle("\n".join(lines), fontsize=9)
    fig.tight_layout()
    return save(fig, out_dir, "spectra")


def save(fig, out_dir, name):
    paths = []
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(path, dpi=DPI)
        paths.append(path)
    plt.close(fig)
    return paths


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", help="a `vbi run` output folder")
    parser.add_argument("--out", help="where the figures go (default: the folder)")
    args = parser.parse_args()
    folder = args.folder
    for needed in ("history.csv", "run.json"):
        if not os.path.isfile(os.path.join(folder, needed)):
            sys.exit(f"plot_run: {folder} has no {needed}: not a `vbi run` output folder")
    out_dir = args.out or folder
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(folder, "run.json")) as f:
        manifest = json.load(f)
    written = plot_histories(read_columns(os.path.join(folder, "history.csv")), manifest, out_dir)
    if os.path.isfile(os.path.join(folder, "psd.csv")):
        written += plot_spectra(read_columns(os.path.join(folder, "psd.csv")), manifest, out_dir)
    for path in written:
        print(path, file=sys.stderr)


if __name__ == "__main__":
    main()
