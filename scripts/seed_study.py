#!/usr/bin/python3
"""The seed study (Keenahan, McGetrick, OBrien & Gonzalez 2012) reproduced with `vbi run`.

Six bridge damping levels (0..5 %), the seed bridge at 20 m/s, a 100 m approach (the vehicle's
start-up transient decays there; all PSDs are taken while the axles are on the bridge):
  fig2a  bridge midspan acceleration PSD, quarter car, smooth road
  fig2b  quarter-car axle acceleration PSD, smooth road
  fig3   quarter-car axle acceleration PSD, ISO 8608 class A road (one profile for all six)
  fig5   half car with two identical axles, PSD of the time-shifted axle difference, class A
Writes out/paper/fig*.csv (frequency_hz, one column per damping level), a PNG and a PDF of each
(the damping levels in sequential colours, the spectrum's grid and record resolution stated) and
out/paper/README.md with the band power P (PSD integrated over f1 +- 1 Hz) per level and the
relative sensitivity S = 1 - P(5 %)/P(0 %).

Usage: scripts/seed_study.py [path/to/vbi] [out_dir]
"""
import csv
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

VBI = sys.argv[1] if len(sys.argv) > 1 else "build/release/vbi"
OUT = sys.argv[2] if len(sys.argv) > 2 else "out/paper"
DAMPING = [0.0, 0.01, 0.02, 0.03, 0.04, 0.05]
COMMON = {
    "vehicle.speed": "20",
    "vehicle.start": "-100",
    "solver.integrator": "wilson",
    "solver.theta": "1.420815",
    "solver.dt": "0.001",
    "psd.n_fft": "4096",
    "psd.max_frequency": "30",
}
FIGURES = [
    ("fig2a", "Bridge midspan acceleration, quarter car, smooth road", "bridge_mid_acc",
     {"vehicle.model": "quarter_car", "road.profile": "smooth"}, "(m/s$^2$)$^2$/Hz"),
    ("fig2b", "Quarter-car axle acceleration, smooth road", "axle1_acc",
     {"vehicle.model": "quarter_car", "road.profile": "smooth"}, "(m/s$^2$)$^2$/Hz"),
    ("fig3", "Quarter-car axle acceleration, ISO 8608 class A road", "axle1_acc",
     {"vehicle.model": "quarter_car", "road.profile": "iso8608", "road.class": "A",
      "road.seed": "1"}, "(m/s$^2$)$^2$/Hz"),
    ("fig5", "Half car, time-shifted axle difference, class A road", "axle_difference",
     {"vehicle.model": "half_car", "road.profile": "iso8608", "road.class": "A",
      "road.seed": "1"}, "(m/s$^2$)$^2$/Hz"),
]


def run(fig, zeta, signal, keys):
    folder = os.path.join(OUT, "runs", f"{fig}_zeta{zeta:.2f}")
    args = [VBI, "run", "--out", folder, "--bridge.damping_ratio", str(zeta), "--output.psd", signal]
    for k, v in {**COMMON, **keys}.items():
        args += [f"--{k}", v]
    subprocess.run(args, check=True, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "psd.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "run.json")) as f:
        manifest = json.load(f)
    freq = [float(r["frequency_hz"]) for r in rows]
    psd = [float(r[signal]) for r in rows]
    return freq, psd, manifest["psd_band_power"][signal], manifest


def main():
    os.makedirs(OUT, exist_ok=True)
    summary = []
    manifest = None
    for fig, title, signal, keys, unit in FIGURES:
        columns, powers = [], []
        for zeta in DAMPING:
            freq, psd, power, manifest = run(fig, zeta, signal, keys)
            columns.append(psd)
            powers.append(power)
        names = [f"zeta_{zeta:.2f}" for zeta in DAMPING]
        with open(os.path.join(OUT, f"{fig}_{signal}.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["frequency_hz"] + names)
            for i, fr in enumerate(freq):
                w.writerow([repr(fr)] + [repr(c[i]) for c in columns])
        plt.figure(figsize=(7, 4.5))
        # Ordered levels in sequential colours (viridis, light = more damping).
        colours = plt.cm.viridis([i / (len(DAMPING) - 1) * 0.9 for i in range(len(DAMPING))])
        for zeta, c, colour in zip(DAMPING, columns, colours):
            plt.semilogy(freq, c, color=colour, label=f"$\\zeta$ = {100 * zeta:.0f} %")
        f1 = manifest["bridge"]["frequencies_hz"][0]
        plt.axvspan(f1 - 1, f1 + 1, color="0.9", zorder=0, label="$f_1 \\pm$ 1 Hz")
        plt.xlim(0, 30)
        plt.xlabel("frequency [Hz]")
        plt.ylabel(f"PSD [{unit}]")
        # What the spectrum can resolve: the zero-padded grid 1/(n_fft dt) and the record's own 1/T
        # (T: the window, while the axle is on the bridge; for the bridge sensor, from the front
        # axle's arrival to the rear's exit).
        cfg = manifest["config"]
        dt, n_fft, v = float(cfg["solver.dt"]), int(cfg["psd.n_fft"]), float(cfg["vehicle.speed"])
        length = sum(float(x) for x in cfg["bridge.spans"].split(","))
        spacing = 5.5 if keys["vehicle.model"] == "half_car" else 0.0
        record = (length + (spacing if signal.startswith("bridge") else 0.0)) / v
        plt.title(f"Fig. {fig[3:]}: {title}\ngrid {1 / (n_fft * dt):.3f} Hz, record {record:.2f} s "
                  f"resolves ~{1 / record:.2f} Hz", fontsize=10)
        plt.grid(True, which="both", alpha=0.3)
        plt.legend(fontsize=8)
        plt.tight_layout()
        plt.savefig(os.path.join(OUT, f"{fig}_{signal}.png"), dpi=150)
        plt.savefig(os.path.join(OUT, f"{fig}_{signal}.pdf"))
        plt.close()
        summary.append((fig, title, signal, powers))

    f1 = manifest["bridge"]["frequencies_hz"][0]
    lines = ["# Seed study reproduction (vbi)", "",
             "Keenahan, McGetrick, OBrien & Gonzalez (2012), ICEM15 paper 2934, reproduced by `scripts/demo`.", "",
             "## Parameters", "",
             f"* bridge: 15 m simply supported, 20 Euler-Bernoulli elements, E = 3.5e10 Pa, J = 0.5273 m^4, "
             f"mu = 28125 kg/m; f1 = {f1:.5f} Hz; Rayleigh damping on modes 1 and 2, zeta = 0..5 %",
             "* quarter car: m_s 16200 kg, m_u 700 kg, k_s 4e5 N/m, c_s 1e4 N s/m, k_t 1.75e6 N/m (no tyre damping)",
             "* half car: m_s 16200 kg, I 93000 kg m^2, two identical axles 700 kg, 4e5 N/m, 1e4 N s/m, 1.75e6 N/m, "
             "spacing 5.5 m, centre of mass midway",
             "* speed 20 m/s; front axle starts 100 m before the bridge (start-up transient decays on the approach)",
             "* Wilson-theta, theta = 1.420815, dt = 1 ms",
             "* road: smooth, or ISO 8608 class A (G_d(n0) = 16e-6 m^3, geometric mean), 0.01-4 cycles/m, seed 1 "
             "(the same profile for every damping level)",
             "* PSD: Hann-windowed periodogram of the signal while the axle(s) concerned are on the bridge "
             "(0.75 s at 20 m/s), zero-padded to 4096 points (0.244 Hz grid); axle difference "
             "D(t) = a_rear(t + s/v) - a_front(t) over the front axle's time on the bridge",
             f"* band power P = PSD integrated over f1 +- 1 Hz = [{f1 - 1:.3f}, {f1 + 1:.3f}] Hz; "
             "S = 1 - P(5 %)/P(0 %)", "",
             "## Band power per damping level", "",
             "| figure | signal | " + " | ".join(f"P({100 * z:.0f} %)" for z in DAMPING) + " | S |",
             "|---|---|" + "---|" * (len(DAMPING) + 1)]
    for fig, title, signal, powers in summary:
        s = 1 - powers[-1] / powers[0]
        lines.append(f"| {fig} | {signal} | " + " | ".join(f"{p:.4g}" for p in powers) + f" | {s:.3f} |")
    lines += ["", "Units: (m/s^2)^2. Figures: " + ", ".join(f"`{fig}_{signal}.png`" for fig, _, signal, _ in summary), ""]
    with open(os.path.join(OUT, "README.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines[-(len(summary) + 5):]))


if __name__ == "__main__":
    main()
