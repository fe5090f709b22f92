#!/usr/bin/env bash
# The study figures (scripts/plot_study.py) from a small study: every figure written as PNG and
# PDF, non-empty, and one PNG read back with matplotlib; the crossings-needed table printed.
# Usage: tests/app/run_plot_study.sh path/to/vbi
set -euo pipefail
vbi=$1
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$vbi" ensemble --road.profile iso8608 --vehicle.start -10 --study.condition bridge.damage \
  --study.levels 'none|6.75:8.25:0.7' --study.replicates 8 --study.axis.vehicle.speed '15|20' \
  --study.signals axle1_acc,axle_difference,bridge_mid_acc --study.indicators band_power,rms \
  --study.noise.acc 0.01 --out "$work/study" 2> "$work/log.txt"
/usr/bin/python3 "$here/scripts/plot_study.py" "$work/study" > "$work/table.md" 2>> "$work/log.txt"
grep -q '| group | indicator | level |' "$work/table.md"
for f in auc_vs_change auc_vs_crossings indicator_distributions spectra_axle1_acc; do
  for ext in png pdf; do
    size=$(stat -c %s "$work/study/$f.$ext")
    if (( size < 10000 )); then echo "$f.$ext is only $size bytes"; exit 1; fi
  done
done
/usr/bin/python3 - "$work/study/auc_vs_change.png" <<'PY'
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as image
a = image.imread(sys.argv[1])
assert a.ndim == 3 and a.shape[0] > 200 and a.shape[1] > 200, a.shape
assert a.std() > 0.01, "a blank figure"
print("plot_study: figures written and read back", a.shape)
PY
