#!/usr/bin/env bash
# A study split every way a cluster splits it gives the same bytes as one process
# (docs/guide/scale_out.md; CTest `study_split_identity`, label `cluster`):
#   1 thread = 2 threads; parts 1/3 + 2/3 + 3/3 merged; a merge that lacks a part names the missing
#   indices and a rerun of just those (--indices) completes it; a part of another plan is refused;
#   kill -9 at three moments, then --resume: no finished sample is lost or run again; the spectra
#   store reads with h5py and pandas; the manifest names the build's git commit; kept histories
#   (HDF5 and CSV) survive parts, merges, kill -9 and --resume.
#   tests/cluster/study_identity.sh VBI
set -euo pipefail
vbi=$(realpath "$1")
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# 240 quarter-car crossings with sensor noise and a speed scatter (every random stream in play).
base=(--road.profile iso8608 --vehicle.model quarter_car --vehicle.start -5
      --ensemble.damping_ratios 0,0.05 --ensemble.speeds 15,20
      --ensemble.noise 0.01 --ensemble.speed_scatter 0.5)
plan=("${base[@]}" --ensemble.profiles 60)
outputs=(samples.csv spectra.csv power.csv summary.json)
same() {  # same A B: every output byte for byte
  for f in "${outputs[@]}"; do cmp -s "$1/$f" "$2/$f" || fail "$2/$f differs from $1/$f"; done
}

"$vbi" study "${plan[@]}" --threads 1 --out one 2>/dev/null
"$vbi" ensemble "${plan[@]}" --threads 2 --out two 2>/dev/null   # the old name
same one two
echo "ok: 1 thread = 2 threads (${#outputs[@]} files, $(($(wc -l < one/samples.csv) - 1)) samples)"
# Traffic: a second vehicle present or not (an axis), its headway drawn; 1 thread = 2 threads =
# two parts merged.
traffic=(--road.profile iso8608 --vehicle.model quarter_car --vehicle.start -5
         --ensemble.damping_ratios 0,0.05 --ensemble.profiles 10 --ensemble.noise 0.01
         --traffic.headway 30 --study.axis.traffic.count "0|1"
         --study.draw.traffic.headway "uniform(20, 40)")
"$vbi" study "${traffic[@]}" --threads 1 --out traffic_one 2>/dev/null
"$vbi" study "${traffic[@]}" --threads 2 --out traffic_two 2>/dev/null
same traffic_one traffic_two
for k in 1 2; do "$vbi" study "${traffic[@]}" --threads 2 --part $k/2 --out traffic_part$k 2>/dev/null; done
"$vbi" merge --out traffic_merged traffic_part1 traffic_part2 2>/dev/null
same traffic_one traffic_merged
grep -q '"n_failed": 0' traffic_one/manifest.json || fail "traffic study: $(grep n_failed traffic_one/manifest.json)"
echo "ok: traffic (traffic.count axis, traffic.headway draw): 1 thread = 2 threads = parts merged"
# The manifest names the commit vbi was built from (cmake/git_commit.cmake runs at every build).
if head=$(git -C "$source_dir" rev-parse --short=12 HEAD 2>/dev/null); then
  grep -Eq "\"git_commit\": \"$head(-dirty)?\"" one/manifest.json ||
    fail "manifest.json: $(grep git_commit one/manifest.json), but the source is at $head"
  echo "ok: manifest.json names the build's commit $head"
fi

for k in 1 2 3; do "$vbi" study "${plan[@]}" --threads 1 --part $k/3 --out part$k 2>/dev/null; done
[[ ! -e part1/samples.csv ]] || fail "a part wrote the study's outputs"
grep -q '"selection": "part 2/3"' part2/manifest.json || fail "part 2's manifest has no selection"
"$vbi" merge --out merged part1 part2 part3 2>/dev/null
same one merged
echo "ok: parts 1/3 + 2/3 + 3/3 merged = one process"

# Part 2 missing: no outputs, the indices named; rerunning only those completes the study.
status=0
"$vbi" merge --out incomplete part1 part3 2>err.txt || status=$?
[[ $status -eq 3 ]] || fail "a merge without part 2 exited $status, not 3"
grep -q "80 of 240 samples are in none of the folders" err.txt || fail "$(cat err.txt)"
[[ ! -e incomplete/samples.csv ]] || fail "an incomplete merge wrote samples.csv"
missing=$(cat incomplete/missing_indices.txt)
[[ "$missing" == 1,4,7,* ]] || fail "missing indices $missing"
"$vbi" study "${plan[@]}" --threads 2 --indices "$missing" --out rerun 2>/dev/null
"$vbi" merge --out completed part1 part3 rerun 2>/dev/null
same one completed
echo "ok: a merge names the missing samples; a rerun of just those (--indices) completes it"

# Another plan (another seed) or a damaged manifest is refused, naming the folder.
"$vbi" study "${plan[@]}" --ensemble.seed 9 --part 2/3 --out other 2>/dev/null
status=0
"$vbi" merge --out mixed part1 other part3 2>err.txt || status=$?
[[ $status -eq 2 ]] && grep -q "other" err.txt && grep -q "another plan" err.txt ||
  fail "a part of another plan: exit $status, $(cat err.txt)"
cp -r part2 stale && sed -i 's/"plan_hash": "[0-9a-f]*"/"plan_hash": "0123456789abcdef"/' stale/manifest.json
status=0
"$vbi" merge --out mixed part1 stale part3 2>err.txt || status=$?
[[ $status -eq 2 ]] && grep -q "plan hash 0123456789abcdef" err.txt ||
  fail "a part with another plan hash: exit $status, $(cat err.txt)"
echo "ok: parts of another plan or plan hash are refused"

# kill -9 at three moments of a longer study; --resume loses and repeats nothing.
big=("${base[@]}" --ensemble.profiles 400)
"$vbi" study "${big[@]}" --threads 2 --out big_ref 2>/dev/null
n=$(($(wc -l < big_ref/samples.csv) - 1))
"$vbi" study "${big[@]}" --threads 2 --out killed 2>/dev/null &
pid=$!
for wait_lines in 100 500 1000; do
  while [[ $(cat killed/journal.jsonl 2>/dev/null | wc -l) -lt $wait_lines ]]; do sleep 0.02; done
  kill -9 $pid
  wait $pid 2>/dev/null || true
  done_before=$(wc -l < killed/journal.jsonl)   # complete lines: the samples finished
  "$vbi" study "${big[@]}" --threads 2 --out killed --resume 2>err.txt &
  pid=$!
  for _ in $(seq 200); do grep -q "samples to run" err.txt && break; sleep 0.05; done
  if ! grep -q "$((n - done_before)) of $n samples to run (resumed)" err.txt; then
    kill -9 $pid 2>/dev/null || true
    fail "after kill -9 with $done_before journal lines: $(cat err.txt)"
  fi
done
wait $pid
same big_ref killed
echo "ok: kill -9 three times, --resume: every finished sample kept, the outputs identical ($n samples)"

# The spectra store as a user reads it.
/usr/bin/python3 - <<'PY'
import glob, h5py, numpy as np, pandas as pd
frames = []
for path in sorted(glob.glob("killed/spectra/*.h5")):
    with h5py.File(path, "r", swmr=True) as f:
        assert f["psd/axle1_acc"].compression is None and f["psd/axle1_acc"].chunks[0] == 64
        frames.append(pd.DataFrame(f["psd/axle1_acc"][:], index=f["index"][:],
                                   columns=f["frequency_hz"][:]))
psd = pd.concat(frames)
psd = psd[~psd.index.duplicated()].sort_index()   # a killed session's rows run again later
samples = pd.read_csv("big_ref/samples.csv")
assert len(psd) >= len(samples) and set(samples["index"]) <= set(psd.index)
print(f"ok: h5py + pandas read {len(psd)} spectra rows of {psd.shape[1]} bins")
PY

# ensemble.spectra_compression: the store shuffled and deflated, the same values and outputs.
"$vbi" study "${plan[@]}" --threads 2 --ensemble.spectra_compression 4 --out deflated 2>/dev/null
same one deflated
/usr/bin/python3 - <<'PY'
import glob, h5py, numpy as np
[plain] = glob.glob("one/spectra/*.h5")
[deflated] = glob.glob("deflated/spectra/*.h5")
with h5py.File(plain, "r") as p, h5py.File(deflated, "r") as d:
    assert d["psd/axle1_acc"].compression == "gzip" and d["psd/axle1_acc"].shuffle
    assert p["psd/axle1_acc"].compression is None
    order_p, order_d = np.argsort(p["index"][:]), np.argsort(d["index"][:])
    assert np.array_equal(p["psd/axle1_acc"][:][order_p], d["psd/axle1_acc"][:][order_d],
                          equal_nan=True)
print("ok: ensemble.spectra_compression 4: shuffle + gzip, the same spectra as the plain store")
PY

# Kept histories (ensemble.keep_histories): recorded by the parallel run, one HDF5 file a chunk;
# parts merged carry them; after kill -9 and --resume every finished sample has its history; they
# read with h5py + pandas and equal the CSV format's files value for value.
kept=("${base[@]}" --ensemble.profiles 30 --ensemble.keep_histories true)
"$vbi" study "${kept[@]}" --threads 2 --out kept 2>/dev/null
"$vbi" study "${kept[@]}" --threads 1 --ensemble.history_format csv --out kept_csv 2>/dev/null
same kept kept_csv
for k in 1 2; do "$vbi" study "${kept[@]}" --threads 1 --part $k/2 --out kept_part$k 2>/dev/null; done
"$vbi" merge --out kept_merged kept_part1 kept_part2 2>/dev/null
same kept kept_merged
"$vbi" study "${kept[@]}" --threads 2 --out kept_killed 2>/dev/null &
pid=$!
while [[ $(cat kept_killed/journal.jsonl 2>/dev/null | wc -l) -lt 40 ]]; do sleep 0.02; done
kill -9 $pid
wait $pid 2>/dev/null || true
"$vbi" study "${kept[@]}" --threads 2 --out kept_killed --resume 2>/dev/null
same kept kept_killed
/usr/bin/python3 - <<'PY'
import glob, h5py, numpy as np, pandas as pd
samples = pd.read_csv("kept/samples.csv")
ok = set(samples.loc[samples["status"] == "ok", "index"])
for folder in ["kept", "kept_merged", "kept_killed"]:
    assert not glob.glob(f"{folder}/histories/*.partial.*"), f"{folder}: a temporary left"
    seen = {}
    for path in sorted(glob.glob(f"{folder}/histories/*.h5")):
        with h5py.File(path, "r") as f:
            for name, d in f.items():
                i = int(d.attrs["index"])
                assert name == f"sample_{i}" and d.compression == "gzip"
                table = pd.DataFrame(d[:], columns=list(d.attrs["columns"]))
                if i in seen:   # run again after the kill: the same values
                    assert seen[i].equals(table), f"{folder}: sample {i} differs in two files"
                seen[i] = table
    assert set(seen) == ok, f"{folder}: histories of {len(seen)} samples, {len(ok)} ok"
    for i in sorted(ok)[::17]:
        csv = pd.read_csv(f"kept_csv/histories/sample_{i}.csv", float_precision="round_trip")
        assert list(csv.columns) == list(seen[i].columns)
        assert np.array_equal(csv.to_numpy(), seen[i].to_numpy()), f"{folder}: sample {i} != CSV"
print(f"ok: kept histories of {len(ok)} samples in HDF5 (one run, 2 parts merged, killed and "
      "resumed) = the CSV format's")
PY
