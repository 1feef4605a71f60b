#!/bin/bash
# examples/slurm/sweep.sbatch: a glidesim sweep on a Slurm cluster, one slice
# of the case list per task of a job array, then a merge job that waits for
# the whole array and writes results.csv (and climate.json). See docs/sweeps.md.
#
# From a login node, both jobs at once (TASKS slices, default 4):
#     examples/slurm/sweep.sbatch submit SWEEP.yaml OUT_DIR [TASKS]
#   prints the array's and the merge job's ids; with WAIT=1 in the
#   environment it returns only when the merge job has finished.
# Or the array alone:
#     sbatch --array=0-15 --export=ALL,SWEEP=s.yaml,OUT=/shared/out examples/slurm/sweep.sbatch
#
# OUT_DIR must be on a file system every node sees. GLIDESIM names the
# program (default: glidesim on the PATH). Each task runs its slice on
# --cpus-per-task processes; a failed case makes its task exit 1, which is
# why the merge depends on afterany (it reports the failures itself).
#SBATCH --job-name=glidesim-sweep
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=glidesim-sweep-%A_%a.out
set -euo pipefail
GLIDESIM=${GLIDESIM:-glidesim}

if [ "${1:-}" = submit ]; then
  sweep=${2:?usage: sweep.sbatch submit SWEEP.yaml OUT_DIR [TASKS]}
  out=${3:?usage: sweep.sbatch submit SWEEP.yaml OUT_DIR [TASKS]}
  tasks=${4:-4}
  self=$(readlink -f "$0")
  sweep=$(readlink -f "$sweep")
  mkdir -p "$out"
  out=$(readlink -f "$out")
  # fail here, before queueing anything, when the sweep file is bad
  "$GLIDESIM" sweep "$sweep" --check
  array=$(sbatch --parsable --array=0-$((tasks - 1)) --chdir="$out" \
    --export=ALL,SWEEP="$sweep",OUT="$out",GLIDESIM="$GLIDESIM" "$self")
  wait_flag=()
  [ "${WAIT:-0}" = 1 ] && wait_flag=(--wait)
  rc=0
  merge=$(sbatch --parsable "${wait_flag[@]}" --job-name=glidesim-merge --dependency=afterany:"$array" \
    --chdir="$out" --output=glidesim-merge-%j.out --wrap "'$GLIDESIM' sweep merge '$out'") || rc=$?
  echo "array $array merge $merge"
  exit $rc # with WAIT=1: the merge's status (1 when some case failed)
fi

: "${SWEEP:?set SWEEP to the sweep file (or use: sweep.sbatch submit ...)}"
: "${OUT:?set OUT to the sweep folder}"
# the slice comes from SLURM_ARRAY_TASK_ID / _MIN / _COUNT
exec "$GLIDESIM" sweep "$SWEEP" -o "$OUT" -j "${SLURM_CPUS_PER_TASK:-1}" -q
