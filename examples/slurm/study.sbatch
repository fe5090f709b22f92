#!/usr/bin/env bash
# A vbi study as a Slurm job array and a dependent merge job (docs/guide/scale_out.md). One
# file, three roles:
#   bash examples/slurm/study.sbatch        submits the array (PARTS tasks) and the merge job
#   (Slurm, an array task)                  runs part SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT
#   (Slurm, VBI_STEP=merge)                 merges the parts into $OUT/merged (after all of them,
#                                           ok or not: a merge names any missing samples)
# Settings (environment): CONFIG (the study's INI file), OUT (a folder every node can reach),
# PARTS (default 4), VBI (the program, default: vbi on the PATH), THREADS (default: the task's
# CPUs). A task that is requeued or rerun continues its part (--resume) without recomputing.
#SBATCH --job-name=vbi-study
#SBATCH --cpus-per-task=2
#SBATCH --output=vbi-study-%A_%a.out
set -euo pipefail
config=${CONFIG:?set CONFIG to the study INI file}
out=${OUT:-study}
vbi=${VBI:-vbi}
parts=${PARTS:-4}

if [[ -z "${SLURM_JOB_ID:-}" ]]; then  # not inside Slurm: submit
  mkdir -p "$out"
  array=$(sbatch --parsable --array=1-"$parts" --output="$out/part-%a.out" \
                 --export=ALL,CONFIG="$config",OUT="$out",VBI="$vbi" "$0")
  merge=$(sbatch --parsable --dependency=afterany:"${array%%;*}" --output="$out/merge.out" \
                 --export=ALL,CONFIG="$config",OUT="$out",VBI="$vbi",VBI_STEP=merge "$0")
  echo "submitted the parts as job array $array and the merge as job $merge"
  exit 0
fi

if [[ ${VBI_STEP:-part} == merge ]]; then
  # Every part's folder; vbi merge refuses a folder of another plan or version, and names the
  # samples no folder holds (rerun them with --indices into a new folder and merge again).
  # A rerun of this step replaces an earlier merge (--overwrite): the parts beside it hold the
  # samples.
  exec "$vbi" merge --overwrite --out "$out/merged" "$out"/part[0-9]*
fi

k=${SLURM_ARRAY_TASK_ID:?not an array task}
n=${SLURM_ARRAY_TASK_COUNT:?not an array task}
folder="$out/part$k"
resume=()
[[ -f "$folder/plan.json" ]] && resume=(--resume)  # a requeued task continues its part
exec "$vbi" study --config "$config" --part "$k/$n" --threads "${THREADS:-${SLURM_CPUS_PER_TASK:-1}}" \
  --out "$folder" "${resume[@]}"
