#!/usr/bin/env bash
# `mpirun -n N vbi study` writes the same bytes as one process (docs/guide/scale_out.md;
# CTest `study_mpi_identity`, label `mpi`): 3 ranks × 1 thread and 2 ranks × 2 threads,
# oversubscribed on the machine's cores, against 1 process × 1 thread; then a 3-rank study
# killed (SIGKILL to mpirun, which kills its ranks) and resumed on 2 ranks.
#   tests/cluster/mpi_identity.sh VBI MPIEXEC
set -euo pipefail
vbi=$(realpath "$1")
mpiexec=${2:-mpirun}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# As root (CI containers) Open MPI wants to be told that this is meant.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# No network probing or binding to cores: ranks share the 2 cores of a CI machine.
export OMPI_MCA_btl=self,vader OMPI_MCA_hwloc_base_binding_policy=none OMPI_MCA_rmaps_base_oversubscribe=1
mpi=("$mpiexec" --oversubscribe)
base=(--road.profile iso8608 --vehicle.model quarter_car --vehicle.start -5
      --ensemble.damping_ratios 0,0.05 --ensemble.speeds 15,20
      --ensemble.noise 0.01 --ensemble.speed_scatter 0.5)
plan=("${base[@]}" --ensemble.profiles 60)
outputs=(samples.csv spectra.csv power.csv summary.json)
same() {
  for f in "${outputs[@]}"; do cmp -s "$1/$f" "$2/$f" || fail "$2/$f differs from $1/$f"; done
}

"$vbi" study "${plan[@]}" --threads 1 --out one 2>/dev/null
"${mpi[@]}" -n 3 "$vbi" study "${plan[@]}" --threads 1 --out ranks3 2>ranks3.txt ||
  fail "mpirun -n 3: $(cat ranks3.txt)"
same one ranks3
grep -q '"ranks": 3' ranks3/manifest.json || fail "the manifest does not say 3 ranks"
busy=$(ls ranks3/journal*.jsonl | wc -l)
echo "ok: mpirun -n 3 = one process ($busy of 3 ranks ran samples)"
"${mpi[@]}" -n 2 "$vbi" study "${plan[@]}" --threads 2 --out ranks2 2>ranks2.txt ||
  fail "mpirun -n 2 --threads 2: $(cat ranks2.txt)"
same one ranks2
echo "ok: mpirun -n 2 with 2 threads each = one process"

# Killed mid-way on 3 ranks, resumed on 2: the same bytes again.
big=("${base[@]}" --ensemble.profiles 400)
"$vbi" study "${big[@]}" --threads 2 --out big_ref 2>/dev/null
"${mpi[@]}" -n 3 "$vbi" study "${big[@]}" --threads 1 --out killed 2>/dev/null &
pid=$!
while [[ $(cat killed/journal*.jsonl 2>/dev/null | wc -l) -lt 300 ]]; do sleep 0.05; done
ranks=$(pgrep -P $pid || true)   # mpirun's children: the ranks it started
kill -9 $pid $ranks 2>/dev/null || true
wait $pid 2>/dev/null || true
"${mpi[@]}" -n 2 "$vbi" study "${big[@]}" --threads 1 --out killed --resume 2>resume.txt ||
  fail "resume on 2 ranks: $(cat resume.txt)"
grep -q "(resumed) on 2 ranks" resume.txt || fail "$(cat resume.txt)"
same big_ref killed
echo "ok: killed on 3 ranks, resumed on 2: the outputs identical"

# vbi does not link MPI (app/mpi_module.h): it loads libvbi_mpi.so under a launcher, and a module
# that is not there is one line naming it and a non-zero exit on every rank.
! ldd "$vbi" | grep -q 'libmpi\.' || fail "vbi links libmpi: $(ldd "$vbi" | grep libmpi)"
if VBI_MPI_MODULE=/nonexistent/libvbi_mpi.so "${mpi[@]}" -x VBI_MPI_MODULE -n 2 "$vbi" study \
     "${plan[@]}" --out missing 2>missing.txt; then
  fail "a missing MPI module was not refused"
fi
grep -q "the MPI module was not found at /nonexistent/libvbi_mpi.so" missing.txt ||
  fail "missing module: $(cat missing.txt)"
echo "ok: MPI loaded only under a launcher; a missing module refused in one line"
